// @ts-check
/**
 * The project's layers as an ESLint rule (`local/layers`), as docs/layout.md describes them (after
 * the architecture's plan): each layer of src/ imports only the layers below it and nothing
 * outside src/, the solver is reached through its one entry, pages do not import each other, and
 * the build takes only the model, the solver and the URDF reader (src/robots), the server only the
 * model and the solver. One rule, one table: change
 * LAYERS (and docs/layout.md) when the house changes.
 *
 * Every import form is checked: `import`, `export … from`, `import()` with a literal, and the
 * type position `import('…')`. A relative specifier is resolved against the importing file; a
 * bare one is a package.
 */
import { dirname, join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The repository's root, where this file is build/lint/layers.js. */
const ROOT = fileURLToPath(new URL('../..', import.meta.url));

/** src/'s layers, lowest first: a file may import its own layer and those before it. */
export const LAYERS = [
  'solver',
  'model',
  'theme',
  'class',
  'robots',
  'scene',
  'plots',
  'widgets',
  'pages',
];

/** The folders outside src/ that ship or run code, and the src/ layers each may import. */
const OUTSIDE = {
  // the build also reads the bundled robots' URDF files (a lesson figure's robot=) with src/robots
  build: ['model', 'solver', 'robots'],
  server: ['model', 'solver'],
};

const SOLVER_ENTRY = 'src/solver/index.ts';
/**
 * The solver's second entry: the Puma's closed form, which the index does not re-export (only a
 * lesson's solutions table loads it; re-exported, the bundler put it into every page's first
 * load: vite.config.ts).
 */
const SOLVER_CLOSED_FORM = 'src/solver/wristPartitioned.ts';

/**
 * Where a repository-relative path sits: its top folder, its src/ layer, and for src/pages the
 * page (the folder under src/pages/; '' for the files shared by every page).
 * @param {string} path
 */
export function place(path) {
  const parts = path.split('/');
  if (parts[0] === 'src' && parts.length > 2) {
    const layer = parts[1];
    const page = layer === 'pages' ? (parts.length > 3 ? parts[2] : '') : undefined;
    return { top: 'src', layer, page };
  }
  return { top: parts[0], layer: undefined, page: undefined };
}

/**
 * The rule's verdict on one import, or null when it is allowed.
 * @param {string} from repository-relative path of the importing file
 * @param {string} spec the import's specifier as written
 * @param {string | null} target repository-relative path it resolves to (null: a package)
 * @returns {string | null}
 */
export function verdict(from, spec, target) {
  const f = place(from);
  if (f.top !== 'src' && !(f.top in OUTSIDE)) return null; // tests, bench, config: free
  if (target === null) {
    if (f.layer === 'solver') {
      return `src/solver imports no package ('${spec}'): the solver is plain TypeScript numerics that runs in Node, a page or a worker`;
    }
    if (f.layer === 'model' && /^three(\/|$)/.test(spec)) {
      return `src/model imports no three.js ('${spec}'): the model has no DOM and no scene`;
    }
    return null;
  }
  const t = place(target);
  if (f.layer === 'solver') {
    return t.layer === 'solver'
      ? null
      : `src/solver imports nothing outside src/solver ('${spec}')`;
  }
  if (t.layer === 'solver' && target !== SOLVER_ENTRY && target !== SOLVER_CLOSED_FORM) {
    return `import the solver through ${SOLVER_ENTRY} (or its closed form, ${SOLVER_CLOSED_FORM}), not '${spec}'`;
  }
  if (f.top === 'src' && t.top !== 'src') {
    return `src/ imports nothing outside src/ but packages ('${spec}'): the site ships src/ alone`;
  }
  if (t.top !== 'src') return null;
  if (f.top in OUTSIDE) {
    const allowed = OUTSIDE[/** @type {keyof typeof OUTSIDE} */ (f.top)];
    return t.layer && allowed.includes(t.layer)
      ? null
      : `${f.top}/ imports only ${allowed.map((l) => `src/${l}`).join(' and ')} ('${spec}')`;
  }
  const fr = LAYERS.indexOf(f.layer ?? ''),
    tr = LAYERS.indexOf(t.layer ?? '');
  if (fr < 0)
    return `src/${f.layer} is not a layer of docs/layout.md (add it to LAYERS in build/lint/layers.js, and to docs/layout.md)`;
  if (tr < 0)
    return `src/${t.layer} is not a layer of docs/layout.md (add it to LAYERS in build/lint/layers.js, and to docs/layout.md)`;
  if (tr > fr) {
    return `src/${f.layer} may not import src/${t.layer} ('${spec}'): a layer imports only the layers below it (${LAYERS.slice(0, fr + 1).join(' < ')})`;
  }
  if (f.layer === 'pages' && t.page && t.page !== f.page) {
    return f.page
      ? `a page does not import another page: src/pages/${f.page} imports src/pages/${t.page} ('${spec}'); move what both need into a lower layer`
      : `the files shared by every page do not import a page ('${spec}')`;
  }
  return null;
}

/** @type {import('eslint').Rule.RuleModule} */
export const layersRule = {
  meta: {
    type: 'problem',
    docs: { description: 'the layers of docs/layout.md: who may import whom' },
    schema: [],
  },
  create(context) {
    const file = relative(ROOT, context.filename).split(sep).join('/');
    if (file.startsWith('..')) return {};
    /** @param {import('estree').Node} node @param {unknown} spec */
    const check = (node, spec) => {
      if (typeof spec !== 'string') return;
      const target = spec.startsWith('.')
        ? relative(ROOT, join(dirname(context.filename), spec))
            .split(sep)
            .join('/')
        : null;
      const message = verdict(file, spec, target);
      if (message) context.report({ node, message });
    };
    return {
      ImportDeclaration: (n) => check(n.source, n.source.value),
      ExportNamedDeclaration: (n) => n.source && check(n.source, n.source.value),
      ExportAllDeclaration: (n) => check(n.source, n.source.value),
      ImportExpression: (n) => n.source.type === 'Literal' && check(n.source, n.source.value),
      /** @param {any} n a TSImportType: `import('…')` in a type (its literal was `argument`) */
      TSImportType: (n) => {
        const arg = n.source ?? n.argument?.literal;
        if (arg?.type === 'Literal') check(arg, arg.value);
      },
    };
  },
};

export default { rules: { layers: layersRule } };
