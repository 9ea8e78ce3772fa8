/** Opening files from the page: the browser's file chooser (a document read as text, or a mesh's files). */

/** Shows the file chooser for `accept` (an <input accept> list) and hands the chosen file's text and name to `then`. */
export function pickTextFile(accept: string, then: (text: string, name: string) => void): void {
  const input = document.createElement('input');
  input.type = 'file';
  input.accept = accept;
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    if (file) void file.text().then((text) => then(text, file.name));
  });
  input.click();
}

/** Shows the file chooser for `accept`, several files at once, and hands the chosen files to `then`. */
export function pickFiles(accept: string, then: (files: readonly File[]) => void): void {
  const input = document.createElement('input');
  input.type = 'file';
  input.accept = accept;
  input.multiple = true;
  input.addEventListener('change', () => {
    const files = [...(input.files ?? [])];
    if (files.length) then(files);
  });
  input.click();
}
