/**
 * A title broken into at most `maxLines` lines of at most `maxWidth`, at spaces, so a far
 * card's label shows whole above a narrow card instead of as "Rotate abo…"; only what does
 * not fit in the last line is cut (with an ellipsis). `measure` is the text's drawn width.
 */
export function wrapText(text: string, maxWidth: number, maxLines: number, measure: (s: string) => number): string[] {
  const words = text.split(/\s+/).filter(Boolean);
  const lines: string[] = [];
  let i = 0;
  while (i < words.length && lines.length < maxLines - 1) {
    let line = words[i++];
    while (i < words.length && measure(`${line} ${words[i]}`) <= maxWidth) line += ` ${words[i++]}`;
    if (measure(line) > maxWidth) {
      // one word wider than the line: the rest goes to the last line, cut there
      i--;
      break;
    }
    lines.push(line);
  }
  if (i < words.length) lines.push(cut(words.slice(i).join(' '), maxWidth, measure));
  return lines.filter(Boolean);
}

/** `text` shortened with an ellipsis until it fits `maxWidth`. */
function cut(text: string, maxWidth: number, measure: (s: string) => number): string {
  if (measure(text) <= maxWidth) return text;
  let lo = 0;
  let hi = text.length;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (measure(`${text.slice(0, mid).trimEnd()}…`) <= maxWidth) lo = mid;
    else hi = mid - 1;
  }
  return lo > 0 ? `${text.slice(0, lo).trimEnd()}…` : '';
}
