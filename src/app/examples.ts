/**
 * The examples menu: public/examples.json when present, else the known example names. The
 * index sits beside the folder, not in it, so public/examples/*.json is every example graph
 * and nothing else (`texgraph validate public/examples/*.json`).
 */

/** One example graph file. */
export interface ExampleEntry {
  readonly file: string;
  readonly title: string;
}

const KNOWN = ['marble', 'noise', 'fractal-sum', 'turbulence', 'wood', 'displaced-sphere'];

function titleOf(file: string): string {
  const base = file.replace(/\.json$/, '').replace(/[-_]+/g, ' ');
  return base.charAt(0).toUpperCase() + base.slice(1);
}

/** Reads the examples index; tolerant of its shape (names, or objects with file/title). */
export async function listExamples(base = 'examples/'): Promise<ExampleEntry[]> {
  try {
    const res = await fetch(`${base.replace(/\/$/, '')}.json`);
    if (res.ok) {
      const data = (await res.json()) as unknown;
      const list = Array.isArray(data)
        ? data
        : data && typeof data === 'object' && Array.isArray((data as { examples?: unknown }).examples)
          ? (data as { examples: unknown[] }).examples
          : [];
      const out = list.flatMap((e): ExampleEntry[] => {
        if (typeof e === 'string') return [{ file: e.endsWith('.json') ? e : `${e}.json`, title: titleOf(e) }];
        if (e && typeof e === 'object') {
          const o = e as Record<string, unknown>;
          const file = String(o.file ?? o.path ?? o.name ?? '');
          if (!file) return [];
          return [
            { file: file.endsWith('.json') ? file : `${file}.json`, title: String(o.title ?? o.name ?? titleOf(file)) },
          ];
        }
        return [];
      });
      if (out.length) return out;
    }
  } catch {
    // no index: fall back to the names the project ships
  }
  return KNOWN.map((k) => ({ file: `${k}.json`, title: titleOf(k) }));
}

/** Fetches an example's JSON text, or null when it is missing. */
export async function fetchExample(file: string, base = 'examples/'): Promise<string | null> {
  try {
    const res = await fetch(base + file.replace(/^\/+/, '').replace(/^examples\//, ''));
    return res.ok ? await res.text() : null;
  } catch {
    return null;
  }
}
