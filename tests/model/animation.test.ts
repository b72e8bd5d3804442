/**
 * The keyframe animation model (src/model/animation/animation.ts): editing, frame counts, and the
 * in-betweens, checked against values computed here without the model's code: hand-computed
 * Catmull–Rom numbers, the tree's forward kinematics from tests/helpers/referenceTreeFK.ts (ml-matrix
 * products), three.js's Quaternion.slerp for the root's orientation, and a CSV reader written here.
 */
import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import { TREE_PRESETS, createChain, presets } from '../../src/solver/index.ts';
import { catmullRom, inbetweens, lerp } from '../../src/model/keyframes.ts';
import {
  type Animation,
  addKey,
  animationToCSV,
  createAnimation,
  deleteKey,
  duration,
  frameCount,
  frameTime,
  keyIndexAt,
  moveKey,
  sampleAnimation,
  setInterp,
} from '../../src/model/animation/index.ts';
import { referenceTreeFK } from '../helpers/referenceTreeFK.ts';
import { position } from '../helpers/referenceFK.ts';

const luxoPreset = TREE_PRESETS.luxo();
const luxo = createChain(luxoPreset.spec);
const lampPreset = presets.lamp();
const lamp = createChain(lampPreset.spec);
/** Two luxo poses: home, and hopped forward, turned (yaw 0.8), tipped, with the lamp re-posed. */
const A = luxoPreset.home;
const B = [0.5, 0.1, 0.3, 0.8, 0.1, -0.1, 0.5, -0.2, 1.2, 0.3];
const C = [-0.2, 0.3, 0.0, -0.5, -0.2, 0.3, -0.6, 0.4, 0.8, -0.6];

const row = (s: { thetas: Float64Array; n: number }, f: number) =>
  Array.from(s.thetas.subarray(f * s.n, (f + 1) * s.n));
/** The shade's and the foot's positions at θ, by the reference FK (not the solver's). */
const effectorsAt = (theta: ArrayLike<number>) =>
  referenceTreeFK(luxoPreset.spec, theta).effectors.map((e) => position(e.frame));
/** Distance from p to the line through a and b. */
function distanceToLine(p: number[], a: number[], b: number[]): number {
  const d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
    w = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
  const t = (w[0] * d[0] + w[1] * d[1] + w[2] * d[2]) / (d[0] ** 2 + d[1] ** 2 + d[2] ** 2);
  return Math.hypot(w[0] - t * d[0], w[1] - t * d[1], w[2] - t * d[2]);
}
/** Rz(ψ) Ry(ϑ) Rx(φ) as a three.js quaternion, from axis–angle products (not from any Euler code). */
function rootQuat(theta: ArrayLike<number>): Quaternion {
  const qz = new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), theta[3]);
  const qy = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), theta[4]);
  const qx = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), theta[5]);
  return qz.multiply(qy).multiply(qx);
}
/** 1 − |q₁ · q₂|: 0 for the same rotation (q and −q alike); ≈ angle²/8. */
const quatGap = (a: Quaternion, b: Quaternion) => 1 - Math.abs(a.dot(b));
/**
 * The rotation angle between two quaternions, rad: 2·atan2(‖a − s b‖, ‖a + s b‖), s = sign(a · b)
 * (accurate near 0, unlike 2·acos|a · b|, whose floor is 2√(2ε) ≈ 4e-8).
 */
function quatAngle(a: Quaternion, b: Quaternion): number {
  const s = a.dot(b) < 0 ? -1 : 1;
  const d = Math.hypot(a.x - s * b.x, a.y - s * b.y, a.z - s * b.z, a.w - s * b.w),
    p = Math.hypot(a.x + s * b.x, a.y + s * b.y, a.z + s * b.z, a.w + s * b.w);
  return 2 * Math.atan2(d, p);
}

describe('lerp and catmullRom: the one place of the formulas', () => {
  it('hand-computed values', () => {
    expect(lerp(2, 6, 0.25)).toBe(3);
    // P = 0, 1, 3, 2 at u = ½: ½ [2 + 3·½ + (0 − 5 + 12 − 2)·¼ + (3 − 0 − 9 + 2)·⅛] = ½ (2 + 1.5 + 1.25 − 0.5) = 2.125
    expect(catmullRom(0, 1, 3, 2, 0.5)).toBe(2.125);
    expect(catmullRom(0, 1, 3, 2, 0)).toBe(1);
    // u = ¼: ½ [2 + 0.75 + 5/16 − 4/64] = ½ · 3 = 1.5
    expect(catmullRom(0, 1, 3, 2, 0.25)).toBe(1.5);
  });

  it('keyframes.ts inbetweens gives, bit for bit, what its formula gave before it called them', () => {
    // the loop body of inbetweens before the refactor, inline
    const old = (keys: number[][], interp: 'linear' | 'spline', F: number) => {
      const out: number[][] = [[...keys[0]]];
      for (let s = 0; s + 1 < keys.length; s++) {
        const p0 = keys[Math.max(0, s - 1)],
          p1 = keys[s],
          p2 = keys[s + 1],
          p3 = keys[Math.min(keys.length - 1, s + 2)];
        for (let f = 1; f <= F; f++) {
          const t = f / F,
            t2 = t * t,
            t3 = t2 * t;
          out.push(
            p1.map((_, j) =>
              interp === 'linear'
                ? (1 - t) * p1[j] + t * p2[j]
                : 0.5 *
                  (2 * p1[j] +
                    (p2[j] - p0[j]) * t +
                    (2 * p0[j] - 5 * p1[j] + 4 * p2[j] - p3[j]) * t2 +
                    (3 * p1[j] - p0[j] - 3 * p2[j] + p3[j]) * t3),
            ),
          );
        }
      }
      return out;
    };
    const keys = [
      [0.1, -1.3, 2],
      [0.7, 0.2, -0.4],
      [-1.1, 0.9, 0.33],
      [0.25, 1.7, -2.2],
      [3, 0, 1e-3],
    ];
    for (const interp of ['linear', 'spline'] as const)
      for (const F of [1, 3, 7, 24])
        expect(inbetweens(keys, interp, F)).toEqual(old(keys, interp, F));
  });
});

describe('editing: new animations, RangeErrors naming the field, the old one unchanged', () => {
  const base = createAnimation(24, [
    { t: 0, theta: [0, 0, 0, 0] },
    { t: 1, theta: [1, 1, 1, 1], interp: 'spline' },
  ]);

  it('addKey rounds to the nearest frame and replaces a key within half a frame', () => {
    const a = addKey(base, 13.4 / 24, [0.5, 0.5, 0.5, 0.5]);
    expect(a.keys.map((k) => k.t)).toEqual([0, 13 / 24, 1]);
    expect(a.keys[1].interp).toBe('linear'); // the previous key's
    const b = addKey(a, 13 / 24 + 0.49 / 24, [9, 9, 9, 9]);
    expect(b.keys).toHaveLength(3);
    expect(b.keys[1].theta).toEqual([9, 9, 9, 9]);
    const c = addKey(a, 13 / 24 + 0.51 / 24, [9, 9, 9, 9]);
    expect(c.keys.map((k) => k.t)).toEqual([0, 13 / 24, 14 / 24, 1]);
    // replacing keeps the replaced key's interp unless one is given
    expect(addKey(base, 1, [2, 2, 2, 2]).keys[1].interp).toBe('spline');
    expect(addKey(base, 1, [2, 2, 2, 2], 'goals').keys[1].interp).toBe('goals');
    // after the last key: the last key's interp; before the first: the default
    expect(addKey(base, 2, [2, 2, 2, 2]).keys[2].interp).toBe('spline');
    expect(createAnimation(30).keys).toEqual([]);
    expect(addKey(createAnimation(30), 0.1, [1]).keys[0]).toEqual({
      t: 3 / 30,
      theta: [1],
      interp: 'linear',
    });
  });

  it('moveKey, deleteKey, setInterp, keyIndexAt', () => {
    const a = moveKey(base, 0, 2);
    expect(a.keys.map((k) => [k.t, k.theta[0], k.interp])).toEqual([
      [1, 1, 'spline'],
      [2, 0, 'linear'],
    ]);
    expect(keyIndexAt(a, 2.01)).toBe(1);
    expect(keyIndexAt(a, 1.5)).toBe(-1);
    expect(deleteKey(base, 0).keys.map((k) => k.t)).toEqual([1]);
    expect(setInterp(base, 0, 'goals').keys[0].interp).toBe('goals');
  });

  it('every bad argument is a RangeError naming its field, and leaves the animation as it was', () => {
    const before = JSON.stringify(base);
    const cases: [() => unknown, RegExp][] = [
      [() => addKey(base, -1, [0, 0, 0, 0]), /^t must be ≥ 0 \(got -1\)/],
      [
        () => addKey(base, Number.NaN, [0, 0, 0, 0]),
        /^t must be a finite number of seconds \(got NaN\)/,
      ],
      [() => addKey(base, 601, [0, 0, 0, 0]), /^t must be at most 600 s/],
      [() => addKey(base, 0.5, [0, 0, 0]), /^theta has 3 values; the other keys have 4/],
      [
        () => addKey(base, 0.5, [0, 0, Infinity, 0]),
        /^theta\[2\] must be a finite number \(got Infinity\)/,
      ],
      [
        () => addKey(base, 0.5, [0, 0, '1' as unknown as number, 0]),
        /^theta\[2\] must be a finite number \(got "1"\)/,
      ],
      [
        () => addKey(base, 0.5, [0, 0, 0, 0], 'cubic' as 'linear'),
        /^interp must be one of 'linear', 'spline', 'goals' \(got "cubic"\)/,
      ],
      [() => moveKey(base, 1, -0.5), /^keys\[1\]\.t must be ≥ 0 \(got -0.5\)/],
      [
        () => moveKey(base, 1, 0.01),
        /^keys\[1\]\.t cannot move to 0.01 s: that is frame 0 at 24 fps, where keys\[0\] is/,
      ],
      [() => moveKey(base, 2, 0.5), /^moveKey: index must be a whole number from 0 to 1 \(got 2\)/],
      [() => deleteKey(base, -1), /^deleteKey: index must be/],
      [() => setInterp(base, 1, 'bezier' as 'linear'), /^keys\[1\]\.interp must be one of/],
      [() => createAnimation(25 as 24), /^fps must be 24 or 30 \(got 25\)/],
      [
        () =>
          createAnimation(24, [
            { t: 1, theta: [0] },
            { t: 0.5, theta: [0] },
          ]),
        /^keys\[1\]\.t must be later than keys\[0\]\.t \(1 s\)/,
      ],
      [
        () =>
          createAnimation(24, [
            { t: 1, theta: [0] },
            { t: 1.01, theta: [0] },
          ]),
        /^keys\[1\]\.t is frame 24 at 24 fps, the frame of keys\[0\]/,
      ],
    ];
    for (const [f, message] of cases) {
      expect(f).toThrow(RangeError);
      expect(f).toThrow(message);
    }
    expect(JSON.stringify(base)).toBe(before);
    expect(
      Object.isFrozen(base) &&
        Object.isFrozen(base.keys) &&
        Object.isFrozen(base.keys[0]) &&
        Object.isFrozen(base.keys[0].theta),
    ).toBe(true);
  });
});

describe('frames at 24 and 30 fps', () => {
  it('frameCount = (t_last − t_first)·fps + 1, frameTime, duration', () => {
    for (const fps of [24, 30] as const) {
      const anim = createAnimation(fps, [
        { t: 0.5, theta: [0] },
        { t: 1, theta: [1] },
        { t: 2.5, theta: [0] },
      ]);
      expect(frameCount(anim)).toBe(2 * fps + 1);
      expect(duration(anim)).toBe(2);
      expect(frameTime(anim, 0)).toBe(0.5);
      expect(frameTime(anim, 2 * fps)).toBe(2.5);
      expect(frameTime(anim, 1)).toBe((fps / 2 + 1) / fps);
      expect(() => frameTime(anim, 2 * fps + 1)).toThrow(
        /frameTime: f must be a whole number from 0 to/,
      );
      const s = sampleAnimation(createChain({ joints: [{ axis: [0, 0, 1] }] }), anim);
      expect(s.times).toHaveLength(2 * fps + 1);
      expect(Array.from(s.keyFrames)).toEqual([0, fps / 2, 2 * fps]);
    }
    expect(
      frameCount(
        createAnimation(24, [
          { t: 0, theta: [0] },
          { t: 10, theta: [1] },
        ]),
      ),
    ).toBe(241);
    expect(
      frameCount(
        createAnimation(30, [
          { t: 0, theta: [0] },
          { t: 10, theta: [1] },
        ]),
      ),
    ).toBe(301);
    expect(frameCount(createAnimation(30, [{ t: 3, theta: [0] }]))).toBe(1);
    expect(frameCount(createAnimation(30))).toBe(0);
    expect(duration(createAnimation(30, [{ t: 3, theta: [0] }]))).toBe(0);
  });
});

describe('linear and spline in-betweens (the lamp: a fixed root)', () => {
  // keys of the turntable (limits ±π) 0, 0.1, 0.3, 0.2 at 0, 1, 2, 3 s; the other joints at home
  const pose = (v: number) => [v, ...lampPreset.home.slice(1)];
  const keysOf = (interp: 'linear' | 'spline') =>
    createAnimation(
      24,
      [0, 0.1, 0.3, 0.2].map((v, i) => ({ t: i, theta: pose(v), interp })),
    );

  it('the frames at the keys are the keys, exactly; linear in between is the hand-computed lerp', () => {
    for (const interp of ['linear', 'spline'] as const) {
      const anim = keysOf(interp),
        s = sampleAnimation(lamp, anim);
      anim.keys.forEach((k, i) => expect(row(s, s.keyFrames[i])).toEqual([...k.theta]));
    }
    const s = sampleAnimation(lamp, keysOf('linear'));
    // t = 1.25 s is frame 30, a quarter of the way from 0.1 to 0.3
    expect(s.thetas[30 * 4]).toBeCloseTo(0.15, 15);
    expect(row(s, 30).slice(1)).toEqual(lampPreset.home.slice(1));
  });

  it('spline: the hand-computed Catmull–Rom value, and the end keys repeated', () => {
    const s = sampleAnimation(lamp, keysOf('spline'));
    // the middle of segment 1 (t = 1.5 s, frame 36): P = 0, 0.1, 0.3, 0.2 at u = ½ → 0.2125 (2.125 / 10 above)
    expect(s.thetas[36 * 4]).toBeCloseTo(0.2125, 15);
    // segment 0, u = ½ (frame 12), the first key repeated: P = 0, 0, 0.1, 0.3:
    // ½ [2·0 + (0.1 − 0)·½ + (0 − 0 + 0.4 − 0.3)·¼ + (0 − 0 − 0.3 + 0.3)·⅛] = ½ [0.05 + 0.025] = 0.0375
    expect(s.thetas[12 * 4]).toBeCloseTo(0.0375, 15);
    // the last segment, u = ½ (frame 60), the last key repeated: P = 0.1, 0.3, 0.2, 0.2:
    // ½ [0.6 + (0.2 − 0.1)·½ + (0.2 − 1.5 + 0.8 − 0.2)·¼ + (0.9 − 0.1 − 0.6 + 0.2)·⅛] = ½ [0.6 + 0.05 − 0.175 + 0.05] = 0.2625
    expect(s.thetas[60 * 4]).toBeCloseTo(0.2625, 15);
  });

  it('spline: an overshoot past a joint limit is clamped at the limit', () => {
    // the elbow (limits −10° … 160°) keyed 0.2, 2.7, 2.79, 0.2: the spline overshoots 160° = 2.7925 between keys 1 and 2
    const hi = lamp.upper[2];
    const anim = createAnimation(
      24,
      [0.2, 2.7, 2.79, 0.2].map((v, i) => ({
        t: i,
        theta: [0, 0.35, v, -0.4],
        interp: 'spline' as const,
      })),
    );
    const s = sampleAnimation(lamp, anim);
    const elbow = Array.from({ length: s.times.length }, (_, f) => s.thetas[f * 4 + 2]);
    expect(Math.max(...elbow)).toBe(hi);
    const unclamped = catmullRom(0.2, 2.7, 2.79, 0.2, 0.5);
    expect(unclamped).toBeGreaterThan(hi);
    expect(elbow[36]).toBe(hi);
  });

  it('keys outside the limits, or of the wrong length, are refused by name', () => {
    expect(() =>
      sampleAnimation(lamp, createAnimation(24, [{ t: 0, theta: [0, 0, 3, 0] }])),
    ).toThrow(/^keys\[0\]\.theta\[2\] \(joint "elbow"\) is 3, outside its limits/);
    expect(() => sampleAnimation(lamp, createAnimation(24, [{ t: 0, theta: [0, 0, 0] }]))).toThrow(
      /^keys\[0\]\.theta has 3 entries; the chain "lamp" has 4 joints/,
    );
  });
});

describe('luxo (a floating root): the goals mode moves the effectors on straight lines', () => {
  it("goals: every frame's shade and foot lie on the segment between the keys' (reference FK), within 1e-6; linear strays (measured)", () => {
    const report: string[] = [];
    for (const [X, Y] of [
      [A, B],
      [B, C],
    ]) {
      const [shadeA, footA] = effectorsAt(X),
        [shadeB, footB] = effectorsAt(Y);
      const goals = sampleAnimation(
        luxo,
        createAnimation(30, [
          { t: 0, theta: X, interp: 'goals' },
          { t: 1, theta: Y },
        ]),
      );
      expect(row(goals, 0)).toEqual(X);
      expect(row(goals, 30)).toEqual(Y);
      let worst = 0,
        along = 0;
      for (let f = 0; f <= 30; f++) {
        const [shade, foot] = effectorsAt(row(goals, f));
        worst = Math.max(
          worst,
          distanceToLine(shade, shadeA, shadeB),
          distanceToLine(foot, footA, footB),
        );
        // and at the right place along it: G(u) = (1 − u) E_a + u E_b
        for (let c = 0; c < 3; c++)
          along = Math.max(
            along,
            Math.abs(shade[c] - ((1 - f / 30) * shadeA[c] + (f / 30) * shadeB[c])),
          );
        expect(goals.ikError[f]).toBeLessThan(1e-6);
      }
      expect(worst).toBeLessThan(1e-6);
      expect(along).toBeLessThan(1e-6);
      const linear = sampleAnimation(
        luxo,
        createAnimation(30, [
          { t: 0, theta: X },
          { t: 1, theta: Y },
        ]),
      );
      const [shadeMid] = effectorsAt(row(linear, 15));
      const off = distanceToLine(shadeMid, shadeA, shadeB);
      report.push(
        `goals: worst distance ${worst.toExponential(2)}, off G(u) ${along.toExponential(2)}; linear: the midpoint's shade ${off.toFixed(4)} from the line`,
      );
      expect(off).toBeGreaterThan(0.01);
    }
    console.log(`luxo, 1 s at 30 fps:\n  A→B ${report[0]}\n  B→C ${report[1]}`);
  });

  it('goals: continuous, deterministic, and no pop into the next key (the default start); the previous-frame start measured', () => {
    const anim = createAnimation(30, [
      { t: 0, theta: A, interp: 'goals' },
      { t: 1, theta: B, interp: 'goals' },
      { t: 2, theta: C },
    ]);
    const steps = (s: ReturnType<typeof sampleAnimation>) =>
      Array.from({ length: s.times.length - 1 }, (_, f) =>
        Math.max(...row(s, f + 1).map((v, j) => Math.abs(v - row(s, f)[j]))),
      );
    const s = sampleAnimation(luxo, anim);
    expect(Array.from(sampleAnimation(luxo, anim).thetas)).toEqual(Array.from(s.thetas));
    const d = steps(s),
      prev = steps(sampleAnimation(luxo, anim, { goalsStart: 'previous' }));
    console.log(
      `luxo goals A→B→C, the largest joint step per frame: inbetween start max ${Math.max(...d).toFixed(4)} (into key 1: ${d[29].toFixed(4)}, into key 2: ${d[59].toFixed(4)}); ` +
        `previous-frame start max ${Math.max(...prev).toFixed(4)} (into key 1: ${prev[29].toFixed(4)}, into key 2: ${prev[59].toFixed(4)})`,
    );
    expect(Math.max(...d)).toBeLessThan(0.1);
  });

  it("goals on a serial chain (the lamp's one effector, the tool): the tool on a straight line", () => {
    const X = [0, 0.35, 1.6, -0.4],
      Y = [0.6, -0.3, 1.1, 0.5];
    const s = sampleAnimation(
      lamp,
      createAnimation(24, [
        { t: 0, theta: X, interp: 'goals' },
        { t: 0.5, theta: Y },
      ]),
    );
    const end = (th: number[]) => position(referenceTreeFK(lampPreset.spec, th).effectors[0].frame);
    for (let f = 0; f <= 12; f++)
      expect(distanceToLine(end(row(s, f)), end(X), end(Y))).toBeLessThan(1e-6);
  });
});

describe("the floating root's orientation: slerp of the keys' quaternions", () => {
  const check = (anim: Animation, tol = 1e-9) => {
    const s = sampleAnimation(luxo, anim);
    let worst = 0;
    for (let i = 0; i + 1 < anim.keys.length; i++) {
      const qa = rootQuat(anim.keys[i].theta),
        qb = rootQuat(anim.keys[i + 1].theta);
      const fa = s.keyFrames[i],
        fb = s.keyFrames[i + 1];
      for (let f = fa; f <= fb; f++) {
        const expected = qa.clone().slerp(qb, (f - fa) / (fb - fa));
        worst = Math.max(worst, quatAngle(rootQuat(row(s, f)), expected));
      }
    }
    expect(worst).toBeLessThan(tol);
    return s;
  };

  it("linear and spline: every frame's root rotation is three.js's slerp, within 1e-9 rad", () => {
    for (const interp of ['linear', 'spline'] as const) {
      check(
        createAnimation(
          24,
          [A, B, C, A].map((theta, i) => ({ t: 0.5 * i, theta, interp })),
        ),
      );
    }
  });

  it('not the Euler lerp: a half turn about z from tipped keys differs from lerping the angles', () => {
    const X = [0, 0, 0, 0, 0.6, 0, 0, 0.35, 1.6, -0.4],
      Y = [0, 0, 0, 2.5, -0.6, 0.4, 0, 0.35, 1.6, -0.4];
    const s = check(
      createAnimation(24, [
        { t: 0, theta: X },
        { t: 1, theta: Y },
      ]),
    );
    const eulerLerp = X.map((x, j) => (x + Y[j]) / 2);
    const gap = quatAngle(rootQuat(row(s, 12)), rootQuat(eulerLerp));
    console.log(
      `slerp against the lerp of yaw/pitch/roll at the midpoint: ${((gap * 180) / Math.PI).toFixed(2)}° apart`,
    );
    expect(gap).toBeGreaterThan(0.05);
  });

  it('the shortest arc, and continuous angles across ±π (the branch nearest the previous frame)', () => {
    // yaw 3.0 → −3.0: the short way is 0.28 rad through π, not 6 rad back through 0
    const X = [0, 0, 0, 3.0, 0.2, 0.1, 0, 0.35, 1.6, -0.4],
      Y = [0, 0, 0, -3.0, 0.2, 0.1, 0, 0.35, 1.6, -0.4];
    const s = check(
      createAnimation(30, [
        { t: 0, theta: X },
        { t: 1, theta: Y },
      ]),
    );
    const yaw = Array.from({ length: 31 }, (_, f) => s.thetas[f * 10 + 3]);
    for (let f = 1; f < 30; f++) expect(Math.abs(yaw[f] - yaw[f - 1])).toBeLessThan(0.02);
    expect(yaw[29]).toBeCloseTo(2 * Math.PI - 3.0 - (2 * Math.PI - 6) / 30, 9);
    // the key's own numbers at its frame: −3.0, the same orientation as 2π − 3.0
    expect(yaw[30]).toBe(-3.0);
    expect(
      quatGap(rootQuat(row(s, 30)), rootQuat([0, 0, 0, 2 * Math.PI - 3.0, 0.2, 0.1])),
    ).toBeLessThan(1e-15);
  });

  it("through gimbal lock (pitch ±π/2) and past it, the rotation stays three.js's slerp", () => {
    check(
      createAnimation(24, [
        { t: 0, theta: [0, 0, 0, 0.3, 1.2, -0.2, ...A.slice(6)] },
        { t: 1, theta: [0, 0, 0, 0.3, 1.9, -0.2, ...A.slice(6)] },
      ]),
    );
    check(
      createAnimation(24, [
        { t: 0, theta: [0, 0, 0, 0, Math.PI / 2, 0, ...A.slice(6)] },
        { t: 1, theta: [0, 0, 0, 1, Math.PI / 2, -0.5, ...A.slice(6)] },
      ]),
    );
  });

  it("goals mode: the slerp is the IK's start; the IK then moves the root's orientation this far (measured)", () => {
    const anim = createAnimation(30, [
      { t: 0, theta: A, interp: 'goals' },
      { t: 1, theta: B },
    ]);
    const s = sampleAnimation(luxo, anim);
    const qa = rootQuat(A),
      qb = rootQuat(B);
    let worst = 0;
    for (let f = 0; f <= 30; f++)
      worst = Math.max(worst, quatAngle(rootQuat(row(s, f)), qa.clone().slerp(qb, f / 30)));
    console.log(
      `luxo goals A→B: the root's orientation is at most ${((worst * 180) / Math.PI).toFixed(3)}° from the slerp`,
    );
    expect(worst).toBeLessThan(0.5);
  });
});

describe('animationToCSV', () => {
  /** An RFC 4180 reader, written here. */
  function parseCSV(text: string): string[][] {
    const rows: string[][] = [];
    let cell = '',
      rowCells: string[] = [],
      quoted = false;
    for (let i = 0; i < text.length; i++) {
      const ch = text[i];
      if (quoted) {
        if (ch === '"' && text[i + 1] === '"') {
          cell += '"';
          i++;
        } else if (ch === '"') quoted = false;
        else cell += ch;
      } else if (ch === '"') quoted = true;
      else if (ch === ',') {
        rowCells.push(cell);
        cell = '';
      } else if (ch === '\n') {
        rowCells.push(cell);
        rows.push(rowCells);
        rowCells = [];
        cell = '';
      } else cell += ch;
    }
    return rows;
  }

  it('the header quotes names with commas and quotes; the numbers read back exactly', () => {
    const chain = createChain({
      name: 'odd',
      joints: [
        { name: 'a,b', axis: [0, 0, 1] },
        { name: 'say "hi"', axis: [0, 1, 0], origin: { xyz: [0, 0, 1] } },
        { name: 'plain', axis: [1, 0, 0] },
      ],
    });
    const anim = createAnimation(24, [
      { t: 0, theta: [0.1, 1 / 3, -2e-17], interp: 'spline' },
      { t: 0.25, theta: [Math.PI, -1 / 7, 5] },
      { t: 0.5, theta: [0, 0, 0] },
    ]);
    const s = sampleAnimation(chain, anim);
    const text = animationToCSV(chain, s);
    expect(text.split('\n')[0]).toBe('t,"a,b","say ""hi""",plain');
    const rows = parseCSV(text);
    expect(rows[0]).toEqual(['t', 'a,b', 'say "hi"', 'plain']);
    expect(rows).toHaveLength(1 + 13);
    for (let f = 0; f < 13; f++) {
      expect(Number(rows[f + 1][0])).toBe(s.times[f]);
      for (let j = 0; j < 3; j++) expect(Number(rows[f + 1][j + 1])).toBe(s.thetas[f * 3 + j]);
    }
    expect(rows[7].slice(1).map(Number)).toEqual([Math.PI, -1 / 7, 5]);
    expect(text.endsWith('\n')).toBe(true);
  });
});
