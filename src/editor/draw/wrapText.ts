/**
 * A title broken into at most `maxLines` lines of at most `maxWidth`, so a far card's label
 * shows whole above a narrow card instead of as "Rotate abo…": at spaces, and inside a word
 * too long for a line where a name breaks naturally ("turbulence(" / "position)"). Only
 * what does not fit in the last line is cut, with an ellipsis. `measure` is the drawn width.
 */
export function wrapText(text: string, maxWidth: number, maxLines: number, measure: (s: string) => number): string[] {
  const pieces = splitPieces(text);
  const lines: string[] = [];
  let i = 0;
  while (i < pieces.length && lines.length < maxLines - 1) {
    let line = pieces[i++].text;
    while (i < pieces.length && measure(join(line, pieces[i])) <= maxWidth) line = join(line, pieces[i++]);
    if (measure(line) > maxWidth) {
      // one piece wider than the line: the rest goes to the last line, cut there
      i--;
      break;
    }
    lines.push(line);
  }
  if (i < pieces.length)
    lines.push(
      cut(
        pieces.slice(i).reduce((s, p, k) => (k ? join(s, p) : p.text), ''),
        maxWidth,
        measure,
      ),
    );
  return lines.filter(Boolean);
}

interface Piece {
  readonly text: string;
  /** A space before it in the title. */
  readonly spaced: boolean;
}

const join = (line: string, p: Piece) => (p.spaced ? `${line} ${p.text}` : line + p.text);

/** The title's words, long names split after ( , _ / - and before (. */
function splitPieces(text: string): Piece[] {
  return text
    .split(/\s+/)
    .filter(Boolean)
    .flatMap((word) => word.split(/(?<=[(,_/-])|(?=\()/).map((part, k) => ({ text: part, spaced: k === 0 })));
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
