/**
 * The import rules of docs/architecture.md ("The layers"), checked by test/architecture/imports.test.ts:
 * graph <- nodes <- compiler <- render <- session <- editor <- app; cli and node/ never use
 * editor/app; mesh (a user's mesh as data) uses only graph and is used from render up;
 * only src/node, src/cli and src/node.ts use Node built-ins.
 */
const layer = (name, allowed) => ({
  name: `${name}-imports`,
  comment: `src/${name} may import only ${allowed.join(', ')}`,
  severity: 'error',
  from: { path: `^src/${name}/` },
  to: { path: '^src/', pathNot: `^src/(${[name, ...allowed].join('|')})/` },
});

module.exports = {
  forbidden: [
    layer('graph', []),
    layer('mesh', ['graph']),
    layer('nodes', ['graph']),
    layer('compiler', ['graph', 'nodes']),
    layer('render', ['graph', 'nodes', 'compiler', 'mesh']),
    layer('export', ['graph', 'nodes', 'compiler', 'render', 'mesh']),
    layer('bake', ['graph', 'nodes', 'compiler', 'render', 'export', 'mesh']),
    layer('session', ['graph', 'nodes', 'compiler', 'render', 'mesh']),
    layer('editor', ['graph', 'nodes', 'compiler', 'render', 'session', 'mesh']),
    layer('app', ['graph', 'nodes', 'compiler', 'render', 'session', 'editor', 'export', 'mesh', 'bake']),
    layer('embed', ['graph', 'nodes', 'compiler', 'render', 'session', 'editor', 'app', 'export', 'mesh', 'bake']),
    layer('node', ['graph', 'nodes', 'compiler', 'render', 'export', 'mesh', 'bake']),
    layer('three', ['export']),
    layer('cli', ['graph', 'nodes', 'compiler', 'render', 'node', 'export', 'mesh', 'bake']),
    {
      name: 'os-only-in-node',
      comment: 'only src/node, src/cli and src/node.ts touch the OS (Node built-ins)',
      severity: 'error',
      from: { path: '^src/', pathNot: '^src/(node/|cli/|node\\.ts$)' },
      to: { dependencyTypes: ['core'] },
    },
    {
      name: 'no-circular',
      severity: 'error',
      from: { path: '^src/' },
      to: { circular: true },
    },
  ],
  options: {
    doNotFollow: { path: 'node_modules' },
    tsPreCompilationDeps: true,
    tsConfig: { fileName: 'tsconfig.json' },
    exclude: { path: '\\.generated\\.ts$' },
  },
};
