/**
 * The layer rule of the linter (build/lint/layers.js, `local/layers` in eslint.config.js) on
 * imports written for the purpose, one file path and one import each: the cases of the layers of
 * docs/layout.md that must fail, beside their neighbours that must pass. ESLint's own Linter runs
 * the rule on the text, so every import form is parsed as in `npm run lint`.
 */
import { Linter } from 'eslint';
import tseslint from 'typescript-eslint';
import { describe, expect, it } from 'vitest';
import { join } from 'node:path';
import local, { LAYERS } from '../../build/lint/layers.js';
import { readdirSync } from 'node:fs';

const ROOT = join(import.meta.dirname, '../..');

/** The messages of local/layers on `code` as if it were the file at `path` (repository-relative). */
function lint(path: string, code: string): string[] {
  const linter = new Linter({ cwd: ROOT });
  const config = [
    {
      files: ['**/*.ts'],
      languageOptions: { parser: tseslint.parser as Linter.Parser },
      plugins: { local },
      rules: { 'local/layers': 'error' as const },
    },
  ];
  return linter.verify(code, config, { filename: join(ROOT, path) }).map((m) => m.message);
}

// [importing file, import statement, the message's words or null when it is allowed]
const CASES: [string, string, RegExp | null][] = [
  // the solver: nothing of src/ outside it, no package
  [
    'src/solver/ik/x.ts',
    "import { IKModel } from '../../model/ikModel.ts';",
    /src\/solver imports nothing outside/,
  ],
  ['src/solver/x.ts', "import { Vector3 } from 'three';", /src\/solver imports no package/],
  ['src/solver/x.ts', "export * from '../widgets/dom.ts';", /src\/solver imports nothing outside/],
  [
    'src/solver/x.ts',
    "const m = () => import('../model/ikModel.ts');",
    /src\/solver imports nothing outside/,
  ],
  [
    'src/solver/x.ts',
    "let t: import('../model/ikModel.ts').IKModel;",
    /src\/solver imports nothing outside/,
  ],
  ['src/solver/ik/x.ts', "import { svd } from '../svd/index.ts';", null],
  // the solver's entry
  [
    'src/model/x.ts',
    "import { createChain } from '../solver/chain.ts';",
    /through src\/solver\/index\.ts/,
  ],
  [
    'src/scene/x.ts',
    "import type { Vec3 } from '../solver/types.ts';",
    /through src\/solver\/index\.ts/,
  ],
  [
    'build/lessons/x.ts',
    "import { svd } from '../../src/solver/svd/index.ts';",
    /through src\/solver\/index\.ts/,
  ],
  ['src/model/x.ts', "import { createChain } from '../solver/index.ts';", null],
  // and its closed form, which the index does not re-export
  ['src/plots/x.ts', "import type { WristSolution } from '../solver/wristPartitioned.ts';", null],
  // each layer imports only those below it
  [
    'src/model/x.ts',
    "import { el } from '../widgets/dom.ts';",
    /src\/model may not import src\/widgets/,
  ],
  [
    'src/model/x.ts',
    "import { Stage } from '../scene/stage.ts';",
    /src\/model may not import src\/scene/,
  ],
  ['src/model/x.ts', "import { Vector3 } from 'three';", /src\/model imports no three\.js/],
  [
    'src/scene/x.ts',
    "import { plot } from '../plots/index.ts';",
    /src\/scene may not import src\/plots/,
  ],
  [
    'src/widgets/x.ts',
    "import '../pages/playground/app.ts';",
    /src\/widgets may not import src\/pages/,
  ],
  ['src/widgets/x.ts', "import { Stage } from '../scene/stage.ts';", null],
  ['src/plots/x.ts', "import { IKModel } from '../model/ikModel.ts';", null],
  // pages do not import each other; what every page shares sits in src/pages/
  [
    'src/pages/playground/x.ts',
    "import '../character/main.ts';",
    /a page does not import another page/,
  ],
  [
    'src/pages/serviceWorker.ts',
    "import './lesson/figure.ts';",
    /shared by every page do not import a page/,
  ],
  [
    'src/pages/playground/x.ts',
    "import { registerServiceWorker } from '../serviceWorker.ts';",
    null,
  ],
  ['src/pages/lesson/x.ts', "import { Figure } from './figure.ts';", null],
  // the build takes the model and the solver only
  [
    'build/lessons/x.ts',
    "import { el } from '../../src/widgets/dom.ts';",
    /build\/ imports only src\/model and src\/solver/,
  ],
  ['build/lessons/x.ts', "import { parseLesson } from '../../src/model/lesson/schema.ts';", null],
  // … and the URDF reader, for a lesson figure's robot= (build/lessons/robots.ts)
  ['build/lessons/x.ts', "import { chainFromURDF } from '../../src/robots/index.ts';", null],
  [
    'server/x.ts',
    "import { chainFromURDF } from '../src/robots/index.ts';",
    /server\/ imports only src\/model and src\/solver/,
  ],
  // src/ ships alone: nothing of the build, the tests or the bench
  [
    'src/model/x.ts',
    "import { compileLesson } from '../../build/lessons/compile.ts';",
    /src\/ imports nothing outside src\//,
  ],
  [
    'src/pages/lesson/x.ts',
    "import { mulberry32 } from '../../../tests/helpers/random.ts';",
    /src\/ imports nothing outside src\//,
  ],
  // a folder of src/ that the architecture does not know
  [
    'src/gadgets/x.ts',
    "import { createChain } from '../solver/index.ts';",
    /src\/gadgets is not a layer of docs\/layout\.md/,
  ],
  // tests and the bench may reach anything
  [
    'tests/solver/x.test.ts',
    "import { referenceSweeps } from '../../src/solver/svd/reference.ts';",
    null,
  ],
  ['bench/x.ts', "import { Stage } from '../src/scene/stage.ts';", null],
];

describe('local/layers: who may import whom (docs/layout.md)', () => {
  it.each(CASES)('%s: %s', (path, code, expected) => {
    const messages = lint(path, code);
    if (expected === null) expect(messages).toEqual([]);
    else {
      expect(messages).toHaveLength(1);
      expect(messages[0]).toMatch(expected);
    }
  });

  it('every folder of src/ is a layer the rule knows', () => {
    const folders = readdirSync(join(ROOT, 'src'), { withFileTypes: true })
      .filter((d) => d.isDirectory())
      .map((d) => d.name);
    for (const f of folders) expect(LAYERS, `src/${f}`).toContain(f);
  });
});
