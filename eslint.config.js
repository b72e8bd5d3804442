// @ts-check
/**
 * ESLint: the project's rules as code. `npm run lint` runs it (and `.ci/run`, before the tests).
 * - local/layers: who may import whom (build/lint/layers.js, the layers of docs/layout.md);
 * - no unused code, no floating promises (type-aware, through the TypeScript project);
 * - warnings, not errors, for functions over 80 lines and files over 600, so that growth is seen.
 * Formatting is Prettier's (`npm run format`), not ESLint's.
 */
import js from '@eslint/js';
import { defineConfig } from 'eslint/config';
import tseslint from 'typescript-eslint';
import local from './build/lint/layers.js';

export default defineConfig(
  {
    ignores: ['node_modules/', 'dist/', 'coverage/', 'screenshots/', 'test-results/', '.scratch/'],
  },
  js.configs.recommended,
  tseslint.configs.recommended,
  {
    files: ['**/*.ts'],
    languageOptions: {
      parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname },
    },
    plugins: { local },
    rules: {
      'local/layers': 'error',
      '@typescript-eslint/no-floating-promises': 'error',
      '@typescript-eslint/no-unused-vars': [
        'error',
        {
          argsIgnorePattern: '^_',
          varsIgnorePattern: '^_',
          caughtErrors: 'none',
          ignoreRestSiblings: true,
        },
      ],
      'max-lines-per-function': [
        'warn',
        { max: 80, skipBlankLines: true, skipComments: true, IIFEs: true },
      ],
      'max-lines': ['warn', { max: 600, skipBlankLines: true, skipComments: true }],
    },
  },
  {
    // Tests: a describe() block is as long as its cases, and malformed inputs are built as `any`
    // on purpose (a field of the wrong type is the case under test).
    files: ['tests/**/*.ts'],
    rules: {
      'max-lines-per-function': 'off',
      '@typescript-eslint/no-explicit-any': 'off',
    },
  },
  {
    // the lint rule and this file: plain ES modules for Node
    files: ['**/*.js'],
    languageOptions: { globals: { URL: 'readonly' } },
  },
);
