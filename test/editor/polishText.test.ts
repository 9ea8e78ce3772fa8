/**
 * No text is drawn below a readable size: every node of every example graph, with an error,
 * hot widgets and conversion wires, is drawn at zooms from far to close into a context that
 * records each fillText with its font size times the current scale (screen px) and its
 * opacity. Code is drawn as text only from 9 px; below, a labelled placeholder.
 */
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { parseDocument } from '../../src/graph/parseDocument';
import type { GraphDocument } from '../../src/graph/types';
import { editorPortResolver } from '../../src/session/EditorStore';
import { layoutGraph } from '../../src/editor/layout';
import { drawNode } from '../../src/editor/draw/drawNode';
import { drawWires } from '../../src/editor/draw/drawWires';
import { MIN_TEXT_PX } from '../../src/editor/semanticZoom';

interface DrawnText {
  readonly text: string;
  readonly px: number;
  readonly alpha: number;
  readonly font: string;
}

/** A 2D context that keeps only what text drawing needs: transform scale, font, opacity. */
function recordingContext(texts: DrawnText[]): CanvasRenderingContext2D {
  const state = { scale: 1, font: '10px sans-serif', globalAlpha: 1 };
  const stack: (typeof state)[] = [];
  const px = () => Number(/(\d+(?:\.\d+)?)px/.exec(state.font)?.[1] ?? NaN);
  const methods: Record<string, (...a: never[]) => unknown> = {
    save: () => stack.push({ ...state }),
    restore: () => Object.assign(state, stack.pop() ?? state),
    setTransform: (a: number) => (state.scale = a),
    scale: (a: number) => (state.scale *= a),
    fillText: (text: string) =>
      texts.push({ text, px: px() * state.scale, alpha: state.globalAlpha, font: state.font }),
    strokeText: (text: string) =>
      texts.push({ text, px: px() * state.scale, alpha: state.globalAlpha, font: state.font }),
    measureText: (text: string) => ({ width: text.length * px() * 0.56 }),
    createLinearGradient: () => ({ addColorStop() {} }),
    createPattern: () => ({}),
    getTransform: () => ({ a: state.scale, d: state.scale }),
  };
  return new Proxy({} as Record<string | symbol, unknown>, {
    get: (_t, k) =>
      k in methods
        ? methods[k as string]
        : k === 'font'
          ? state.font
          : k === 'globalAlpha'
            ? state.globalAlpha
            : typeof k === 'string' && /^[a-z]+[A-Z]?/.test(k)
              ? () => undefined
              : undefined,
    set: (_t, k, v) => {
      if (k === 'font') state.font = v;
      else if (k === 'globalAlpha') state.globalAlpha = v;
      return true;
    },
  }) as unknown as CanvasRenderingContext2D;
}

const DIR = join(__dirname, '../../public/examples');
const docs: GraphDocument[] = [];

beforeAll(() => {
  (globalThis as { Path2D?: unknown }).Path2D ??= class {
    moveTo() {}
    bezierCurveTo() {}
    lineTo() {}
    rect() {}
  };
  for (const file of readdirSync(DIR).filter((f) => f.endsWith('.json'))) {
    const parsed = parseDocument(readFileSync(join(DIR, file), 'utf8'), { resolvePorts: editorPortResolver });
    if (parsed.ok) docs.push(parsed.doc);
  }
});

const ZOOMS = [
  0.08, 0.15, 0.25, 0.34, 0.4, 0.45, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.2, 1.5, 1.8, 2.2, 2.8, 3.5, 4.5, 6, 8, 12, 16,
];

function drawAll(doc: GraphDocument, zoom: number, texts: DrawnText[]): void {
  const ctx = recordingContext(texts);
  ctx.setTransform(zoom, 0, 0, zoom, 0, 0);
  const layouts = layoutGraph(doc, doc.nodes, doc.edges);
  drawWires(ctx, layouts, doc.edges, zoom, new Set(), null);
  let first = true;
  for (const l of layouts.values()) {
    const errors = first
      ? [
          {
            severity: 'error' as const,
            code: 'glsl',
            message: 'undeclared identifier "x" at its line',
            node: l.node.id,
            line: 2,
          },
        ]
      : [];
    drawNode(ctx, l, zoom, {
      selected: first,
      active: first,
      preview: null,
      errors,
      codeMounted: false,
      hotWidget: l.widgets[0]?.param ?? null,
    });
    first = false;
  }
}

describe('text size', () => {
  it('has examples to draw', () => expect(docs.length).toBeGreaterThan(5));

  it('draws no text below a readable size at any zoom', () => {
    const tooSmall: string[] = [];
    let drawn = 0;
    for (const doc of docs) {
      for (const zoom of ZOOMS) {
        const texts: DrawnText[] = [];
        drawAll(doc, zoom, texts);
        for (const t of texts) {
          if (t.alpha <= 0.01 || t.text.trim() === '') continue;
          drawn++;
          if (!(t.px >= MIN_TEXT_PX))
            tooSmall.push(
              `${doc.name} at zoom ${zoom}: "${t.text.slice(0, 30)}" at ${t.px.toFixed(1)} px (opacity ${t.alpha.toFixed(2)})`,
            );
        }
      }
    }
    expect(drawn).toBeGreaterThan(1000);
    expect([...new Set(tooSmall)].slice(0, 25)).toEqual([]);
  });

  it('draws code as text only from 9 px on screen, and a placeholder saying what is there below that', () => {
    const doc = docs.find((d) => d.name === 'Marble')!;
    for (const zoom of ZOOMS) {
      const texts: DrawnText[] = [];
      drawAll(doc, zoom, texts);
      const code = texts.filter((t) => t.alpha > 0.02 && t.font.includes('Mono'));
      for (const t of code) expect(t.px, `zoom ${zoom}: "${t.text}"`).toBeGreaterThanOrEqual(9);
      if (zoom === 1) {
        expect(code).toEqual([]); // 1:1, library code fonts are about 4 to 6 px: not readable yet
        expect(texts.some((t) => /GLSL · \d+ lines/.test(t.text) && t.alpha > 0.3)).toBe(true);
      }
      if (zoom === 4.5) expect(code.length).toBeGreaterThan(20);
    }
  });
});

describe('card titles', () => {
  it('draws each card title once and whole at every zoom: above the card (wrapped) or in its header, never both', () => {
    const problems: string[] = [];
    let checked = 0;
    for (const doc of docs) {
      for (const zoom of ZOOMS) {
        const layouts = layoutGraph(doc, doc.nodes, doc.edges);
        for (const l of layouts.values()) {
          if (l.rect.w * zoom < 56) continue; // a plain card: its label fades with its size
          const texts: DrawnText[] = [];
          const ctx = recordingContext(texts);
          ctx.setTransform(zoom, 0, 0, zoom, 0, 0);
          drawNode(ctx, l, zoom, {
            selected: false,
            active: false,
            preview: null,
            errors: [],
            codeMounted: false,
            hotWidget: null,
          });
          // titles are the semi-bold text; the lines of a wrapped label join back into it
          const title = texts
            .filter((t) => t.alpha > 0.01 && t.font.startsWith('600'))
            .map((t) => t.text)
            .join(' ');
          checked++;
          const bare = (s: string) => s.replace(/\s+/g, '');
          if (bare(title) !== bare(l.title))
            problems.push(`${doc.name} at zoom ${zoom}: "${l.title}" drawn as "${title}"`);
        }
      }
    }
    expect(checked).toBeGreaterThan(500);
    expect(problems.slice(0, 20)).toEqual([]);
  });
});
