/**
 * The public API is what api/texgraph.api.md, api/texgraph-node.api.md and
 * api/texgraph-three.api.md say: declarations of src/index.ts, src/node.ts and src/three.ts are emitted to a temporary folder and API Extractor
 * compares them with the checked-in reports (as `npm run api:check` does in CI). A
 * change to the API fails here until `npm run build:types` rewrites the reports and they
 * are committed, so the change shows in review.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { Extractor, ExtractorConfig, type ExtractorMessage } from '@microsoft/api-extractor';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
let temp: string;

beforeAll(() => {
  temp = mkdtempSync(join(tmpdir(), 'texgraph-api-'));
  execFileSync(process.execPath, [join(ROOT, 'node_modules/typescript/bin/tsc'), '-p', join(ROOT, 'tsconfig.types.json'), '--outDir', join(temp, 'types')], { cwd: ROOT, stdio: 'pipe' });
}, 120_000);

afterAll(() => rmSync(temp, { recursive: true, force: true }));

describe('API reports', () => {
  it.each([
    ['texgraph', 'index.d.ts'],
    ['texgraph-node', 'node.d.ts'],
    ['texgraph-three', 'three.d.ts'],
  ])('api/%s.api.md matches the declarations of the public entry point', (name, entry) => {
    const configPath = join(ROOT, 'api', `${name}.api-extractor.json`);
    const configObject = ExtractorConfig.loadFile(configPath);
    configObject.mainEntryPointFilePath = join(temp, 'types', entry);
    configObject.apiReport = { ...configObject.apiReport, enabled: true, reportTempFolder: join(temp, 'report') };
    configObject.dtsRollup = { enabled: false };
    const config = ExtractorConfig.prepare({ configObject, configObjectFullPath: configPath, packageJsonFullPath: join(ROOT, 'package.json') });
    const messages: string[] = [];
    const result = Extractor.invoke(config, {
      localBuild: false,
      messageCallback: (m: ExtractorMessage) => {
        if (m.logLevel === 'error' || m.logLevel === 'warning') messages.push(m.text);
        m.handled = true;
      },
    });
    const expected = readFileSync(join(ROOT, 'api', `${name}.api.md`), 'utf8');
    const actual = readFileSync(join(temp, 'report', `${name}.api.md`), 'utf8');
    // On a difference, this shows it; the fix is `npm run build:types` and committing api/.
    expect(actual, `the public API changed: run \`npm run build:types\` and commit api/${name}.api.md`).toBe(expected);
    expect(result.apiReportChanged).toBe(false);
    expect(messages.filter((m) => !/API signature has changed|report file/.test(m))).toEqual([]);
  });
});
