/** Modal dialogs: messages (e.g. why a file did not open) and small forms (export size). */

/** Shows a modal with a title and body; resolves when closed. */
export function showDialog(
  parent: HTMLElement,
  title: string,
  body: HTMLElement | string,
  buttons: readonly { label: string; primary?: boolean; value: string }[] = [
    { label: 'Close', primary: true, value: 'close' },
  ],
): Promise<string> {
  return new Promise((resolve) => {
    const backdrop = document.createElement('div');
    backdrop.className = 'tg-modal-backdrop';
    const box = document.createElement('div');
    box.className = 'tg-modal tg-dialog';
    box.setAttribute('role', 'dialog');
    const h = document.createElement('h2');
    h.textContent = title;
    box.appendChild(h);
    const content = document.createElement('div');
    content.className = 'tg-dialog-body';
    if (typeof body === 'string') content.textContent = body;
    else content.appendChild(body);
    box.appendChild(content);
    const row = document.createElement('div');
    row.className = 'tg-dialog-buttons';
    const close = (v: string) => {
      backdrop.remove();
      resolve(v);
    };
    for (const b of buttons) {
      const btn = document.createElement('button');
      btn.textContent = b.label;
      btn.className = b.primary ? 'primary' : '';
      btn.addEventListener('click', () => close(b.value));
      row.appendChild(btn);
    }
    box.appendChild(row);
    backdrop.appendChild(box);
    backdrop.addEventListener('keydown', (e) => {
      e.stopPropagation();
      if (e.key === 'Escape') close('cancel');
      if (e.key === 'Enter' && !(e.target instanceof HTMLTextAreaElement))
        close(buttons.find((b) => b.primary)?.value ?? 'close');
    });
    parent.appendChild(backdrop);
    (box.querySelector('input, button.primary') as HTMLElement | null)?.focus();
  });
}
