import { describe, expect, it } from 'vitest';
import {
  Chain,
  ChainSpecError,
  MAX_JOINTS,
  createChain,
  parseChainJSON,
  toChainSpec,
} from '../../src/solver/chain.ts';
import { fromPlanarLengths } from '../../src/solver/dh.ts';
import { forwardKinematics } from '../../src/solver/kinematics.ts';
import { PRESET_NAMES, presets } from '../../src/solver/presets.ts';
import type { ChainSpec, Vec3 } from '../../src/solver/types.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';

/** Build, expecting a ChainSpecError; returns it. */
function specError(spec: unknown): ChainSpecError {
  try {
    createChain(spec);
  } catch (e) {
    expect(e).toBeInstanceOf(ChainSpecError);
    return e as ChainSpecError;
  }
  throw new Error('createChain accepted the spec');
}

const z: Vec3 = [0, 0, 1];
const ok = { axis: z };
/** A valid spec with joint `j` of three replaced. */
const withJoint = (j: number, joint: unknown) => ({
  joints: [ok, ok, ok, ok].map((x, i) => (i === j ? joint : x)),
});

const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: ArrayLike<number>, b: ArrayLike<number>) => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];

describe('createChain: every bad field throws a ChainSpecError whose message starts with the field path', () => {
  // [what, spec, path, message (after the path)]
  const bad: [string, unknown, string, RegExp][] = [
    [
      'zero axis',
      withJoint(3, { axis: [0, 0, 0] }),
      'joints[3].axis',
      /^must be a non-zero, finite 3-vector$/,
    ],
    ['−0 axis', withJoint(0, { axis: [-0, 0, -0] }), 'joints[0].axis', /non-zero, finite 3-vector/],
    [
      'NaN in axis',
      withJoint(1, { axis: [NaN, 0, 1] }),
      'joints[1].axis',
      /non-zero, finite 3-vector/,
    ],
    [
      'Infinity in axis',
      withJoint(2, { axis: [0, -Infinity, 1] }),
      'joints[2].axis',
      /non-zero, finite 3-vector/,
    ],
    ['axis of length 2', withJoint(0, { axis: [0, 1] }), 'joints[0].axis', /3-vector/],
    ['axis of length 4', withJoint(0, { axis: [0, 0, 1, 0] }), 'joints[0].axis', /3-vector/],
    ['axis of strings', withJoint(0, { axis: ['0', '0', '1'] }), 'joints[0].axis', /3-vector/],
    [
      'axis not an array',
      withJoint(0, { axis: { x: 0, y: 0, z: 1 } }),
      'joints[0].axis',
      /3-vector/,
    ],
    ['axis missing', withJoint(2, { type: 'revolute' }), 'joints[2].axis', /^is required/],
    [
      'Infinity in origin.xyz',
      withJoint(1, { axis: z, origin: { xyz: [0, Infinity, 0] } }),
      'joints[1].origin.xyz',
      /^must be a finite 3-vector$/,
    ],
    [
      'NaN in origin.rpy',
      withJoint(0, { axis: z, origin: { rpy: [0, NaN, 0] } }),
      'joints[0].origin.rpy',
      /finite 3-vector/,
    ],
    [
      'origin.xyz of length 2',
      withJoint(0, { axis: z, origin: { xyz: [1, 2] } }),
      'joints[0].origin.xyz',
      /3-vector/,
    ],
    [
      'origin.rpy of length 4',
      withJoint(3, { axis: z, origin: { rpy: [0, 0, 0, 0] } }),
      'joints[3].origin.rpy',
      /3-vector/,
    ],
    [
      'origin not an object',
      withJoint(0, { axis: z, origin: [0, 0, 0] }),
      'joints[0].origin',
      /must be an object/,
    ],
    [
      'unknown joint type',
      withJoint(2, { axis: z, type: 'slider' }),
      'joints[2].type',
      /^must be 'revolute' or 'prismatic' \(got "slider"\)$/,
    ],
    [
      'joint type null',
      withJoint(0, { axis: z, type: null }),
      'joints[0].type',
      /'revolute' or 'prismatic'/,
    ],
    ['joints not an array (object)', { joints: { 0: ok } }, 'joints', /^must be an array/],
    [
      'joints not an array (string)',
      { joints: '[{"axis":[0,0,1]}]' },
      'joints',
      /^must be an array/,
    ],
    ['joints missing', { name: 'x' }, 'joints', /^must be an array/],
    ['empty joints', { joints: [] }, 'joints', /^must hold at least one joint$/],
    ['joint is null', { joints: [ok, null] }, 'joints[1]', /^must be an object/],
    ['joint is an array', { joints: [[0, 0, 1]] }, 'joints[0]', /^must be an object/],
    [
      'limits lo > hi',
      withJoint(1, { axis: z, limits: [1, -1] }),
      'joints[1].limits',
      /^must have lo ≤ hi \(got \[1, -1\]\)$/,
    ],
    [
      'limits with Infinity',
      withJoint(0, { axis: z, limits: [0, Infinity] }),
      'joints[0].limits',
      /^must be \[lo, hi\], two finite numbers$/,
    ],
    [
      'limits with NaN',
      withJoint(0, { axis: z, limits: [NaN, 1] }),
      'joints[0].limits',
      /two finite numbers/,
    ],
    [
      'limits of length 1',
      withJoint(0, { axis: z, limits: [1] }),
      'joints[0].limits',
      /two finite numbers/,
    ],
    [
      'limits not an array',
      withJoint(0, { axis: z, limits: '0,1' }),
      'joints[0].limits',
      /two finite numbers/,
    ],
    [
      'unknown top-level field (typo "joint")',
      { joints: [ok], joint: [ok] },
      'joint',
      /^is not a known field \(known: name, base, joints, tool\)$/,
    ],
    [
      'unknown joint field (typo "axes")',
      withJoint(3, { axes: z }),
      'joints[3].axes',
      /^is not a known field \(known: name, type, axis, origin, limits, mimic\)$/,
    ],
    [
      'unknown joint field (typo "limit")',
      withJoint(0, { axis: z, limit: [0, 1] }),
      'joints[0].limit',
      /is not a known field/,
    ],
    [
      'unknown pose field',
      withJoint(1, { axis: z, origin: { pos: [0, 0, 1] } }),
      'joints[1].origin.pos',
      /^is not a known field \(known: xyz, rpy\)$/,
    ],
    [
      'unknown base field',
      { joints: [ok], base: { rotation: [0, 0, 0] } },
      'base.rotation',
      /is not a known field/,
    ],
    [
      'duplicate joint names',
      { joints: [{ name: 'elbow', axis: z }, ok, { name: 'elbow', axis: z }] },
      'joints[2].name',
      /^"elbow" is used by an earlier joint; names must be unique$/,
    ],
    [
      'too many joints',
      { joints: new Array(MAX_JOINTS + 1).fill(ok) },
      'joints',
      new RegExp(`^has ${MAX_JOINTS + 1} entries; at most ${MAX_JOINTS} are supported$`),
    ],
    ['chain name not a string', { name: 42, joints: [ok] }, 'name', /^must be a string/],
    [
      'joint name not a string',
      withJoint(1, { axis: z, name: { first: 'a' } }),
      'joints[1].name',
      /^must be a string/,
    ],
    ['name too long', { name: 'x'.repeat(201), joints: [ok] }, 'name', /at most 200 characters/],
    [
      'base.xyz with NaN',
      { joints: [ok], base: { xyz: [NaN, 0, 0] } },
      'base.xyz',
      /^must be a finite 3-vector$/,
    ],
    [
      'base.rpy with NaN',
      { joints: [ok], base: { rpy: [0, 0, NaN] } },
      'base.rpy',
      /finite 3-vector/,
    ],
    [
      'tool.xyz with NaN',
      { joints: [ok], tool: { xyz: [0, NaN, 0] } },
      'tool.xyz',
      /finite 3-vector/,
    ],
    ['tool not an object', { joints: [ok], tool: 'flange' }, 'tool', /must be an object/],
  ];

  it.each(bad)('%s', (_what, spec, path, message) => {
    const e = specError(spec);
    expect(e.name).toBe('ChainSpecError');
    expect(e.path).toBe(path);
    expect(e.message.startsWith(`${path} `)).toBe(true);
    expect(e.message.slice(path.length + 1)).toMatch(message);
  });

  it('the brief’s example message, verbatim', () => {
    expect(() => createChain(withJoint(3, { axis: [0, 0, 0] }))).toThrow(
      'joints[3].axis must be a non-zero, finite 3-vector',
    );
  });

  it.each([
    ['null', null],
    ['a string', '{"joints":[{"axis":[0,0,1]}]}'],
    ['an array', [ok]],
    ['a number', 3],
    ['undefined', undefined],
  ])('a spec that is not an object (%s) is refused with an empty path', (_what, spec) => {
    const e = specError(spec);
    expect(e.path).toBe('');
    expect(e.message).toMatch(/^the chain spec must be an object/);
  });

  it('MAX_JOINTS joints are accepted (the limit is inclusive)', () => {
    expect(createChain({ joints: new Array(MAX_JOINTS).fill(ok) }).n).toBe(MAX_JOINTS);
  });

  // A sparse array passes Array.prototype.every/map checks, which skip holes.
  /* eslint-disable no-sparse-arrays */
  it.each([
    ['a hole in joints', { joints: [, ok] }, 'joints[0]'],
    [
      'a hole in origin.xyz',
      { joints: [{ axis: z, origin: { xyz: [, 0, 0] } }] },
      'joints[0].origin.xyz',
    ],
    ['a hole in limits', { joints: [{ axis: z, limits: [, 1] }] }, 'joints[0].limits'],
  ])(
    '%s (possible from JavaScript, not from JSON) is refused, not read as undefined',
    (_what, spec, path) => {
      expect(specError(spec).path).toBe(path);
    },
  );
  /* eslint-enable no-sparse-arrays */

  it.each([
    ['a BigInt', 10n],
    [
      'a cyclic object',
      (() => {
        const o: Record<string, unknown> = {};
        o.self = o;
        return o;
      })(),
    ],
  ])(
    'a joint type JSON cannot express (%s) still gives a ChainSpecError naming joints[0].type',
    (_what, type) => {
      expect(specError(withJoint(0, { axis: z, type })).path).toBe('joints[0].type');
    },
  );
});

describe('createChain: normalization and defaults', () => {
  it('axes are normalized to unit length, keeping their direction', () => {
    const axes: Vec3[] = [
      [0, 0, 2],
      [3, 4, 0],
      [1, 1, 1],
      [-1e-200, 0, 1e-200],
      [1e200, -2e200, 3e200],
      [5e-324, 0, 0],
    ];
    const c = createChain({ joints: axes.map((axis) => ({ axis })) });
    axes.forEach((a, j) => {
      const u = c.spec.joints[j].axis;
      expect(Math.hypot(u[0], u[1], u[2])).toBeCloseTo(1, 15);
      // parallel and same sense: u · â = 1
      const scale = Math.max(...a.map(Math.abs));
      const ah = a.map((x) => x / scale);
      expect(dot(u, ah) / Math.hypot(ah[0], ah[1], ah[2])).toBeCloseTo(1, 15);
      expect(Array.from(c.axes.subarray(3 * j, 3 * j + 3))).toEqual(u);
    });
    expect(c.spec.joints[1].axis).toEqual([0.6, 0.8, 0]);
  });

  it('an axis of finite but huge magnitude (|a| overflows to ∞) is normalized, not refused', () => {
    const c = createChain({ joints: [{ axis: [1.5e308, 1.5e308, 0] }] });
    expect(c.spec.joints[0].axis[0]).toBeCloseTo(Math.SQRT1_2, 15);
  });

  it('defaults are filled in: type revolute, names j1…, zero poses, no limits, name "chain"', () => {
    const c = createChain({
      joints: [
        { axis: z },
        { axis: [1, 0, 0], type: 'prismatic' },
        { axis: z, name: 'wrist', limits: [-1, 1] },
      ],
    });
    expect(c.name).toBe('chain');
    expect(c.n).toBe(3);
    expect(c.jointNames).toEqual(['j1', 'j2', 'wrist']);
    expect(c.spec.joints.map((j) => j.type)).toEqual(['revolute', 'prismatic', 'revolute']);
    expect(Array.from(c.types)).toEqual([0, 1, 0]);
    for (const j of c.spec.joints) expect(j.origin).toEqual({ xyz: [0, 0, 0], rpy: [0, 0, 0] });
    expect(c.spec.base).toEqual({ xyz: [0, 0, 0], rpy: [0, 0, 0] });
    expect(c.spec.tool).toEqual({ xyz: [0, 0, 0], rpy: [0, 0, 0] });
    expect(c.spec.joints.map((j) => j.limits)).toEqual([null, null, [-1, 1]]);
    expect(Array.from(c.lower)).toEqual([-Infinity, -Infinity, -1]);
    expect(Array.from(c.upper)).toEqual([Infinity, Infinity, 1]);
    expect(c.hasLimits).toBe(true);
    expect(Object.isFrozen(c)).toBe(true);
  });

  it('does not modify the spec it was given', () => {
    const spec = { joints: [{ axis: [0, 0, 5] as Vec3 }] };
    const copy = JSON.parse(JSON.stringify(spec));
    createChain(spec);
    expect(spec).toEqual(copy);
  });
});

describe('parseChainJSON', () => {
  it.each([
    '{"joints": [',
    '',
    'undefined',
    "{'joints': []}",
    '{"joints":[{"axis":[0,0,1]}]} trailing',
  ])('invalid JSON %j: a ChainSpecError that says so', (text) => {
    let err: unknown;
    try {
      parseChainJSON(text);
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(ChainSpecError);
    expect((err as ChainSpecError).path).toBe('');
    expect((err as Error).message).toMatch(/^the chain is not valid JSON \(.+\)$/);
  });

  it('valid JSON with a bad field: the field path, as from createChain', () => {
    expect(() => parseChainJSON('{"joints":[{"axis":[0,0,1]},{"axis":[0,0,0]}]}')).toThrow(
      /^joints\[1\]\.axis must be a non-zero, finite 3-vector$/,
    );
    expect(() => parseChainJSON('{"joints":[{"axis":[0,0,1],"typ":"prismatic"}]}')).toThrow(
      /^joints\[0\]\.typ is not a known field/,
    );
    expect(() => parseChainJSON('{"joints":[{"axis":[0,0,null]}]}')).toThrow(/^joints\[0\]\.axis /);
    expect(() => parseChainJSON('null')).toThrow(/^the chain spec must be an object/);
  });

  it('valid JSON builds the same chain as the object', () => {
    const spec = fromPlanarLengths([1, 0.7]);
    const a = parseChainJSON(JSON.stringify(spec)),
      b = createChain(spec);
    expect(a.spec).toEqual(b.spec);
  });
});

describe('a spec is data, never code', () => {
  const payloads = [
    '<script>alert(1)</script>',
    '"); globalThis.__ikPwned = true; ("',
    '${globalThis.__ikPwned = true}',
    "'; globalThis.__ikPwned = true; //",
    '{{constructor.constructor("globalThis.__ikPwned = true")()}}',
  ];

  it.each(payloads)('name %j is kept verbatim as a string, and nothing runs', (payload) => {
    const g = globalThis as Record<string, unknown>;
    delete g.__ikPwned;
    const spec = {
      name: payload,
      joints: [
        { name: payload, axis: z },
        { name: `${payload}2`, axis: z },
      ],
    };
    const viaObject = createChain(spec);
    const viaJSON = parseChainJSON(JSON.stringify(spec));
    for (const c of [viaObject, viaJSON]) {
      expect(c.name).toBe(payload);
      expect(c.jointNames[0]).toBe(payload);
      expect(typeof c.jointNames[1]).toBe('string');
      expect(toChainSpec(c.spec).name).toBe(payload);
    }
    // the names reach error messages as plain text too
    expect(() => viaObject.checkTheta([0, NaN])).toThrow(`joint "${payload}2"`);
    expect(g.__ikPwned).toBeUndefined();
  });

  it('"__proto__" and "constructor" keys in JSON are refused as unknown fields, and nothing is polluted', () => {
    const e1 = (() => {
      try {
        parseChainJSON('{"joints":[{"axis":[0,0,1]}],"__proto__":{"polluted":1}}');
      } catch (e) {
        return e;
      }
    })();
    expect(e1).toBeInstanceOf(ChainSpecError);
    expect((e1 as ChainSpecError).path).toBe('__proto__');
    expect(() => parseChainJSON('{"joints":[{"axis":[0,0,1],"constructor":{}}]}')).toThrow(
      /^joints\[0\]\.constructor is not a known field/,
    );
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });
});

describe('toChainSpec', () => {
  const custom: ChainSpec = {
    name: 'custom',
    base: { xyz: [0.1, -0.2, 0.3], rpy: [0.2, -0.4, 1.0] },
    joints: [
      { axis: [0, 0, 3], origin: { xyz: [0, 0, 0.2] }, limits: [-2, 2] },
      {
        type: 'prismatic',
        axis: [1, 1, 0],
        origin: { xyz: [0.3, 0, 0], rpy: [0.5, 0, 0] },
        limits: [-0.1, 0.4],
      },
      { name: 'wrist', axis: [0, 1, 0], origin: { xyz: [0, 0.25, 0], rpy: [0, 1.2, -0.7] } },
    ],
    tool: { xyz: [0, 0, 0.1], rpy: [0, 0, 0.3] },
  };
  const cases: [string, ChainSpec][] = [
    ...PRESET_NAMES.map((p): [string, ChainSpec] => [p, presets[p]().spec]),
    ['custom', custom],
  ];

  it.each(cases)(
    '%s: round trip through JSON gives an equivalent chain (same FK at random poses, seed 7)',
    (_name, spec) => {
      const a = createChain(spec);
      const b = createChain(JSON.parse(JSON.stringify(toChainSpec(a.spec))));
      expect(b.name).toBe(a.name);
      expect(b.jointNames).toEqual(a.jointNames);
      expect(Array.from(b.types)).toEqual(Array.from(a.types));
      expect(Array.from(b.lower)).toEqual(Array.from(a.lower));
      expect(Array.from(b.upper)).toEqual(Array.from(a.upper));
      const rand = mulberry32(7);
      for (let t = 0; t < 10; t++) {
        const theta = randomTheta(rand, a.lower, a.upper);
        const fa = forwardKinematics(a, theta).endFrame,
          fb = forwardKinematics(b, theta).endFrame;
        for (let i = 0; i < 16; i++) expect(Math.abs(fa[i] - fb[i])).toBeLessThan(1e-14);
      }
    },
  );

  it('the plain spec is a copy: changing it does not change the chain', () => {
    const a = createChain(custom);
    const s = toChainSpec(a.spec);
    s.joints[0].axis[0] = 99;
    s.base!.xyz![0] = 99;
    expect(a.spec.joints[0].axis[0]).toBe(0);
    expect(a.spec.base.xyz[0]).toBe(0.1);
  });
});

describe('planar detection', () => {
  function checkPlanar(c: Chain, normalAxis: Vec3) {
    const p = c.planar;
    expect(p).not.toBeNull();
    const { normal, e1, e2, origin } = p!;
    expect(Math.abs(dot(normal, normalAxis))).toBeCloseTo(1, 12); // ±normalAxis
    for (const v of [normal, e1, e2]) expect(Math.hypot(v[0], v[1], v[2])).toBeCloseTo(1, 14);
    expect(Math.abs(dot(e1, e2))).toBeLessThan(1e-14);
    expect(Math.abs(dot(e1, normal))).toBeLessThan(1e-14);
    expect(Math.abs(dot(e2, normal))).toBeLessThan(1e-14);
    const c12 = cross(e1, e2);
    for (let i = 0; i < 3; i++) expect(c12[i]).toBeCloseTo(normal[i], 14);
    // and the chain really stays in that plane: every joint and the end effector, at random poses
    const rand = mulberry32(11);
    for (let t = 0; t < 20; t++) {
      const fk = forwardKinematics(c, randomTheta(rand, c.lower, c.upper));
      for (const f of [...fk.frames, fk.endFrame]) {
        expect(
          Math.abs(dot([f[12] - origin[0], f[13] - origin[1], f[14] - origin[2]], normal)),
        ).toBeLessThan(1e-12);
        // the hinge axis (local z for these chains) stays along the normal
        expect(Math.abs(dot([f[8], f[9], f[10]], normal))).toBeCloseTo(1, 12);
      }
    }
  }

  it('planar2 and planar3 are planar, normal ±z, e1 and e2 an orthonormal in-plane basis (in-plane check at random poses, seed 11)', () => {
    checkPlanar(createChain(presets.planar2().spec), [0, 0, 1]);
    checkPlanar(createChain(presets.planar3().spec), [0, 0, 1]);
  });

  it('a planar chain on a base rotated so its plane is the xz-plane: planar, normal ±y (random poses, seed 11)', () => {
    const spec = fromPlanarLengths([1, 0.7, 0.4], {
      base: { xyz: [0.5, 0, 0.2], rpy: [Math.PI / 2, 0, 0] },
    });
    const c = createChain(spec);
    checkPlanar(c, [0, 1, 0]);
    expect(Math.abs(c.planar!.origin[1])).toBeLessThan(1e-15);
  });

  it.each([
    ['arm7', presets.arm7().spec],
    ['lamp', presets.lamp().spec],
    ['puma6', presets.puma6().spec],
    ['snake(10)', presets.snake(10).spec],
  ])('%s is not planar', (_name, spec) => {
    expect(createChain(spec).planar).toBeNull();
  });

  it('parallel hinges whose links leave the plane are not planar', () => {
    // all axes ∥ z, but the second joint sits 0.3 above the first: the arm sweeps two planes
    const c = createChain({
      joints: [{ axis: z }, { axis: z, origin: { xyz: [1, 0, 0.3] } }],
      tool: { xyz: [0.5, 0, 0] },
    });
    expect(c.planar).toBeNull();
  });
});

describe('reach and checkTheta', () => {
  it('reach of fromPlanarLengths([1, 0.7]) is 1.7; of planar3 [1, 0.8, 0.5] is 2.3', () => {
    expect(createChain(fromPlanarLengths([1, 0.7])).reach).toBeCloseTo(1.7, 15);
    expect(createChain(presets.planar3().spec).reach).toBeCloseTo(2.3, 15);
  });

  it('reach bounds |E − P₁| at random poses of every preset (seed 13); unlimited prismatic travel gives ∞', () => {
    const rand = mulberry32(13);
    for (const name of PRESET_NAMES) {
      const c = createChain(presets[name]().spec);
      expect(Number.isFinite(c.reach)).toBe(true);
      for (let t = 0; t < 50; t++) {
        const fk = forwardKinematics(c, randomTheta(rand, c.lower, c.upper));
        const p1 = fk.frames[0],
          e = fk.position;
        expect(Math.hypot(e[0] - p1[12], e[1] - p1[13], e[2] - p1[14])).toBeLessThanOrEqual(
          c.reach + 1e-12,
        );
      }
    }
    expect(
      createChain({ joints: [{ axis: z }, { type: 'prismatic', axis: [1, 0, 0] }] }).reach,
    ).toBe(Infinity);
  });

  it('checkTheta throws a RangeError naming the index (and joint) for NaN, ±∞ and non-numbers', () => {
    const c = createChain(presets.planar3().spec);
    expect(() => c.checkTheta([0, NaN, 0])).toThrow(RangeError);
    expect(() => c.checkTheta([0, NaN, 0])).toThrow(/^θ\[1\] \(joint "θ2"\) is NaN/);
    expect(() => c.checkTheta([0, 0, Infinity])).toThrow(/^θ\[2\] .* is Infinity/);
    expect(() => c.checkTheta(['0', 0, 0] as unknown as number[])).toThrow(/^θ\[0\] /);
    expect(() => c.checkTheta(new Float64Array([0, 0, -Infinity]))).toThrow(/^θ\[2\] /);
    expect(() => c.checkTheta([0, 0, 0])).not.toThrow();
  });

  it('checkTheta throws a RangeError giving both lengths for a wrong length', () => {
    const c = createChain(presets.planar2().spec);
    expect(() => c.checkTheta([0, 0, 0])).toThrow(RangeError);
    expect(() => c.checkTheta([0, 0, 0])).toThrow(
      /θ has 3 entries; the chain "planar2" has 2 joints/,
    );
    expect(() => c.checkTheta([0])).toThrow(/has 1 entries/);
    expect(() => c.checkTheta(null as unknown as number[])).toThrow(RangeError);
    expect(() => c.checkTheta([0, 0], 'q0')).not.toThrow();
    expect(() => c.checkTheta([0], 'q0')).toThrow(/^q0 has 1 entries/);
  });
});
