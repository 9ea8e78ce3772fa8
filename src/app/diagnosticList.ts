/** Diagnostics as the app lists them: the JSON path (or "(document)") and the message, as text nodes only. */
import type { Diagnostic } from '../graph/diagnostic';

/** A diagnostic's JSON path as people write it: nodes[0].params.scale. */
export function jsonPathText(d: Diagnostic): string {
  const path = d.jsonPath ?? [];
  return path.length
    ? path
        .map((p) => (typeof p === 'number' ? `[${p}]` : `.${p}`))
        .join('')
        .replace(/^\./, '')
    : '(document)';
}

/** The message without the path it starts with (graph messages name their path first). */
function messageText(d: Diagnostic): string {
  const path = jsonPathText(d);
  return d.message.startsWith(`${path}: `) ? d.message.slice(path.length + 2) : d.message;
}

/** One line per diagnostic: "path: message". */
export function diagnosticLines(diagnostics: readonly Diagnostic[]): string[] {
  return diagnostics.map((d) => `${jsonPathText(d)}: ${messageText(d)}`);
}

/** A <ul class="tg-diagnostics"> of at most `max` diagnostics (and how many more there are). */
export function diagnosticList(diagnostics: readonly Diagnostic[], max = 40): HTMLUListElement {
  const ul = document.createElement('ul');
  ul.className = 'tg-diagnostics';
  for (const d of diagnostics.slice(0, max)) ul.appendChild(row(jsonPathText(d), messageText(d)));
  if (diagnostics.length > max) ul.appendChild(row('', `and ${diagnostics.length - max} more`));
  return ul;
}

/** The same list from "path: message" lines kept as text (a record set aside stores its problems so). */
export function problemList(lines: readonly string[], max = 40): HTMLUListElement {
  const ul = document.createElement('ul');
  ul.className = 'tg-diagnostics';
  for (const line of lines.slice(0, max)) {
    const at = line.indexOf(': ');
    ul.appendChild(at > 0 ? row(line.slice(0, at), line.slice(at + 2)) : row('', line));
  }
  if (lines.length > max) ul.appendChild(row('', `and ${lines.length - max} more`));
  return ul;
}

function row(path: string, message: string): HTMLLIElement {
  const li = document.createElement('li');
  const code = document.createElement('code');
  code.textContent = path;
  const span = document.createElement('span');
  span.textContent = message;
  li.append(code, span);
  return li;
}
