/**
 * The path from the root graph to the group the view is in ("Marble › Turbulence ›
 * Octave"), over the canvas' top-left corner. Each crumb takes the view back out to that
 * level with the same animated zoom as Tab.
 */
import type { GraphDocument } from '../../graph/types';
import { pathTitles, type ScopePath } from './scopePath';

export class Breadcrumb {
  readonly element: HTMLElement;
  private key = '';

  constructor(
    parent: HTMLElement,
    private readonly go: (path: ScopePath) => void,
  ) {
    this.element = document.createElement('nav');
    this.element.className = 'tg-breadcrumb';
    this.element.setAttribute('aria-label', 'Where the view is: the graph and the groups it is inside');
    this.element.addEventListener('pointerdown', (e) => e.stopPropagation());
    parent.appendChild(this.element);
  }

  /** Shows the path of the view (only redrawn when it changes). */
  show(doc: GraphDocument, path: ScopePath): void {
    const titles = pathTitles(doc, path);
    const key = JSON.stringify([titles, path]);
    if (key === this.key) return;
    this.key = key;
    this.element.replaceChildren();
    this.element.classList.toggle('inside', path.length > 0);
    titles.forEach((title, i) => {
      if (i > 0) {
        const sep = document.createElement('span');
        sep.className = 'tg-crumb-sep';
        sep.textContent = '›';
        this.element.appendChild(sep);
      }
      const crumb = document.createElement('button');
      crumb.className = 'tg-crumb' + (i === titles.length - 1 ? ' current' : '');
      crumb.textContent = i > 0 ? `▣ ${title}` : title;
      crumb.dataset.depth = String(i);
      crumb.title =
        i === titles.length - 1
          ? i === 0
            ? 'The root graph'
            : 'The group the view is in (Tab leaves it)'
          : 'Zoom out to here';
      const target = path.slice(0, i);
      crumb.addEventListener('click', () => this.go(target));
      this.element.appendChild(crumb);
    });
  }
}
