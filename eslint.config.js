// The linter, configured once: typescript-eslint's recommended rules over the TypeScript
// sources and tests (`npm run lint`, part of `npm test`). Formatting is Prettier's.
import js from '@eslint/js';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  {
    ignores: ['dist/', 'build/', 'node_modules/', 'test-results/', 'examples/', 'api/', '**/*.generated.ts', 'native/'],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    files: ['**/*.ts'],
    rules: {
      // tests and page hooks reach into the app through window.__texgraph
      '@typescript-eslint/no-explicit-any': 'off',
      '@typescript-eslint/no-unused-vars': [
        'error',
        { argsIgnorePattern: '^_', varsIgnorePattern: '^_', caughtErrors: 'none' },
      ],
      // the terminal-safety escapes and the fuzzers match control characters on purpose
      'no-control-regex': 'off',
      // a rethrown error's message already carries the cause's text, which is what the user sees
      'preserve-caught-error': 'off',
    },
  },
  {
    files: ['**/*.{js,mjs,cjs}'],
    languageOptions: {
      globals: {
        process: 'readonly',
        console: 'readonly',
        require: 'readonly',
        module: 'writable',
        __dirname: 'readonly',
        URL: 'readonly',
      },
    },
  },
);
