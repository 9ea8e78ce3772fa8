/** A one-line progress bar for long renders, redrawn in place on a terminal. */
import type { Writable } from 'node:stream';

/** Returns a progress callback drawing on `stream`, and a function that clears the line. */
export function progressBar(
  stream: Writable & { columns?: number },
  label: string,
): { update: (done: number, total: number) => void; finish: () => void } {
  const start = Date.now();
  let last = -1;
  return {
    update(done, total) {
      const now = Date.now();
      if (done < total && now - last < 100) return;
      last = now;
      const fraction = total ? done / total : 1;
      const seconds = (now - start) / 1000;
      const rate = seconds > 0 ? done / seconds / 1e6 : 0;
      const eta = fraction > 0 && fraction < 1 ? ` ETA ${Math.ceil((seconds / fraction) * (1 - fraction))}s` : '';
      const text = ` ${(fraction * 100).toFixed(0).padStart(3)}% ${rate.toFixed(1)} Mpx/s${eta}`;
      const width = Math.max(10, Math.min(40, (stream.columns ?? 80) - label.length - text.length - 4));
      const filled = Math.round(fraction * width);
      stream.write(`\r${label} [${'#'.repeat(filled)}${'.'.repeat(width - filled)}]${text}\u001b[K`);
    },
    finish() {
      stream.write('\r\u001b[K');
    },
  };
}
