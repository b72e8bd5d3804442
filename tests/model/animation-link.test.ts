/**
 * The URL form of an animation (src/model/animation/link.ts): the round trip within the
 * quantisation, the size, "does not fit", and every damaged or foreign link refused by name.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { TREE_PRESETS, createChain, presets } from '../../src/solver/index.ts';
import {
  ANGLE_QUANTUM,
  ANIMATION_PARAM,
  type Animation,
  KEY_INTERPOLATIONS,
  MAX_ANIMATION_LINK_LENGTH,
  createAnimation,
  decodeAnimation,
  encodeAnimation,
  lengthQuantum,
} from '../../src/model/animation/index.ts';
import { LinkError } from '../../src/model/link.ts';
import { MAX_VALUE_LENGTH } from '../../src/model/urlState.ts';

const luxo = createChain(TREE_PRESETS.luxo().spec);
const humanoid = createChain(TREE_PRESETS.humanoid().spec);
const lamp = createChain(presets.lamp().spec);
const A = TREE_PRESETS.luxo().home;
const B = [0.5, 0.1, 0.3, 0.8, 0.1, -0.1, 0.5, -0.2, 1.2, 0.3];
const anim = createAnimation(24, [
  { t: 0, theta: A, interp: 'goals' },
  { t: 0.5, theta: B, interp: 'spline' },
  { t: 2, theta: A.map((v, j) => (j === 3 ? -2.9 : v)), interp: 'linear' },
]);

/** The largest |θ − θ′| in quanta of each joint (prismatic: lengthQuantum, revolute: ANGLE_QUANTUM). */
function worstInQuanta(chain: typeof luxo, a: Animation, b: Animation): number {
  let worst = 0;
  a.keys.forEach((k, i) =>
    k.theta.forEach((v, j) => {
      const q = chain.types[j] === 1 ? lengthQuantum(chain) : ANGLE_QUANTUM;
      worst = Math.max(worst, Math.abs(v - b.keys[i].theta[j]) / q);
    }),
  );
  return worst;
}

describe('encodeAnimation ⇄ decodeAnimation', () => {
  it('round trip: times and interps exact, values within half a quantum, on the decimal grid; encoding again gives the same text', () => {
    const z = encodeAnimation(luxo, anim)!;
    expect(z).toMatch(/^[A-Za-z0-9_-]+$/);
    const back = decodeAnimation(luxo, z);
    expect(back.fps).toBe(24);
    expect(back.keys.map((k) => [k.t, k.interp])).toEqual(anim.keys.map((k) => [k.t, k.interp]));
    expect(worstInQuanta(luxo, anim, back)).toBeLessThanOrEqual(0.5 + 1e-9);
    // B's values are whole quanta: they come back as the same doubles (q / 10⁴, not q · 10⁻⁴)
    expect(back.keys[1].theta).toEqual(B);
    expect(encodeAnimation(luxo, back)).toBe(z);
    console.log(`luxo, 3 keys: ${z.length} characters (${z})`);
  });

  it('the quanta: 1e-4 rad for angles, 10^(⌊log₁₀ s⌋ − 4) for lengths', () => {
    expect(ANGLE_QUANTUM).toBe(1e-4);
    expect(luxo.scale).toBeGreaterThan(1);
    expect(luxo.scale).toBeLessThan(10);
    expect(lengthQuantum(luxo)).toBe(1e-4);
    const tiny = createChain({
      root: 'floating',
      joints: [{ axis: [0, 0, 1], origin: { xyz: [0, 0, 0.003] } }],
      tool: { xyz: [0.002, 0, 0] },
    });
    expect(lengthQuantum(tiny)).toBeCloseTo(1e-7, 20);
    const t = createAnimation(30, [{ t: 0, theta: [1.234567e-3, 0, 0, 0, 0, 0, 0.5] }]);
    expect(decodeAnimation(tiny, encodeAnimation(tiny, t)!).keys[0].theta[0]).toBe(0.0012346);
  });

  it("a link per chain: the humanoid's 33 joints, and the empty animation", () => {
    const h = TREE_PRESETS.humanoid().home;
    const a = createAnimation(30, [
      { t: 0, theta: h },
      { t: 1, theta: h.map((v, j) => (j === 3 ? v + 0.5 : v)) },
    ]);
    const z = encodeAnimation(humanoid, a)!;
    expect(decodeAnimation(humanoid, z).keys[1].theta[3]).toBeCloseTo(0.7, 15);
    const empty = encodeAnimation(luxo, createAnimation(30))!;
    expect(decodeAnimation(luxo, empty)).toEqual(createAnimation(30));
  });

  it("does not fit: null past MAX_ANIMATION_LINK_LENGTH (the reader's limit); how many keys fit (measured)", () => {
    expect(MAX_ANIMATION_LINK_LENGTH).toBe(MAX_VALUE_LENGTH);
    let a = createAnimation(30);
    let last = '';
    let i = 0;
    // keys of varied poses (not compressible), one every 5 frames
    for (; ; i++) {
      a = createAnimation(30, [
        ...a.keys,
        { t: i / 6, theta: A.map((v, j) => v + 0.3 * Math.sin(1.7 * i + 2.3 * j)) },
      ]);
      const z = encodeAnimation(luxo, a);
      if (z === null) break;
      expect(z.length).toBeLessThanOrEqual(MAX_ANIMATION_LINK_LENGTH);
      last = z;
    }
    console.log(
      `luxo: ${i} varied keys fit in a link (${last.length} characters), ${(last.length / i).toFixed(1)} characters a key`,
    );
    expect(i).toBeGreaterThan(50);
    expect(decodeAnimation(luxo, last).keys).toHaveLength(i);
  });

  it('a value too large to quantise does not fit; a key outside the limits is refused by name', () => {
    expect(
      encodeAnimation(
        luxo,
        createAnimation(24, [{ t: 0, theta: A.map((v, j) => (j === 3 ? 1e20 : v)) }]),
      ),
    ).toBeNull();
    expect(() =>
      encodeAnimation(
        luxo,
        createAnimation(24, [{ t: 0, theta: A.map((v, j) => (j === 8 ? 4 : v)) }]),
      ),
    ).toThrow(/^keys\[0\]\.theta\[8\] \(joint "elbow"\) is 4, outside its limits/);
    expect(() => encodeAnimation(luxo, createAnimation(24, [{ t: 0, theta: [0] }]))).toThrow(
      /^keys\[0\]\.theta has 1 values; the chain "luxo" has 10 joints/,
    );
  });

  it("a value at a joint's limit, quantised past it, is clamped back into it", () => {
    // the elbow's upper limit, 160° = 2.79252…, rounds up to 2.7925 (inside) — the head's lower, −90° = −1.57080 (rounded past: −1.5708 < −1.5707963)
    const a = createAnimation(24, [
      { t: 0, theta: A.map((v, j) => (j === 9 ? luxo.lower[9] : j === 8 ? luxo.upper[8] : v)) },
    ]);
    const back = decodeAnimation(luxo, encodeAnimation(luxo, a)!);
    expect(back.keys[0].theta[9]).toBe(luxo.lower[9]);
    expect(back.keys[0].theta[8]).toBe(2.7925);
  });
});

describe('decodeAnimation: a damaged or foreign link is a LinkError naming "anim" and saying why', () => {
  const z = encodeAnimation(luxo, anim)!;
  const expectError = (f: () => unknown, message: RegExp) => {
    let error: unknown;
    try {
      f();
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(LinkError);
    expect((error as LinkError).param).toBe(ANIMATION_PARAM);
    expect((error as Error).message).toMatch(message);
  };
  /** The bytes of a link, and a link of bytes (base64url via Node's Buffer, not the code under test). */
  const bytesOf = (s: string) => [...Buffer.from(s, 'base64url')];
  const linkOf = (b: number[]) => Buffer.from(b).toString('base64url');
  /** FNV-1a 32, low 16 bits, written here. */
  const fnv16 = (b: number[]) => {
    let h = 0x811c9dc5;
    for (const x of b) h = Math.imul(h ^ x, 0x01000193) >>> 0;
    return h & 0xffff;
  };
  const resum = (b: number[]) => {
    const body = b.slice(0, -2),
      s = fnv16(body);
    return linkOf([...body, s >> 8, s & 0xff]);
  };

  it("our base64url is RFC 4648 §5 (Node's Buffer reads it back)", () => {
    expect(linkOf(bytesOf(z))).toBe(z);
    expect(bytesOf(z)[0]).toBe(1);
  });

  it('too long, empty, not base64url', () => {
    expectError(
      () => decodeAnimation(luxo, 'A'.repeat(MAX_ANIMATION_LINK_LENGTH + 1)),
      /^it has 4001 characters; at most 4000 are read/,
    );
    expectError(() => decodeAnimation(luxo, ''), /^it is empty/);
    expectError(
      () => decodeAnimation(luxo, z.slice(0, 5) + '+' + z.slice(6)),
      /^it is not base64url text/,
    );
    expectError(
      () => decodeAnimation(luxo, z.slice(0, 5) + '=' + z.slice(6)),
      /^it is not base64url text/,
    );
    expectError(() => decodeAnimation(luxo, 'AAAAA'), /^it is not base64url text/);
  });

  it('damaged: a changed character, a cut-off link, an extra byte', () => {
    const i = Math.floor(z.length / 2),
      c = z[i] === 'A' ? 'B' : 'A';
    expectError(
      () => decodeAnimation(luxo, z.slice(0, i) + c + z.slice(i + 1)),
      /^its checksum does not match: the link is damaged/,
    );
    expectError(() => decodeAnimation(luxo, z.slice(0, -4)), /^its checksum does not match/);
    expectError(() => decodeAnimation(luxo, 'AQID'), /too short to be an animation/);
    // a valid checksum over bytes that end early, or carry one too many
    const b = bytesOf(z);
    expectError(
      () => decodeAnimation(luxo, resum([...b.slice(0, 20), 0, 0])),
      /^it ends early, in keys\[\d\]\.theta\[\d\]: the link is cut off or damaged/,
    );
    expectError(
      () => decodeAnimation(luxo, resum([...b.slice(0, -2), 7, 0, 0])),
      /^it has 1 bytes after the last key: the link is damaged/,
    );
  });

  it('another version, another chain', () => {
    const b = bytesOf(z);
    expectError(
      () => decodeAnimation(luxo, resum([2, ...b.slice(1)])),
      /^it is version 2, newer than this page \(version 1\)/,
    );
    expectError(
      () => decodeAnimation(luxo, resum([0, ...b.slice(1)])),
      /^it is not an animation link \(version byte 0\)/,
    );
    expectError(() => decodeAnimation(lamp, z), /^it was written for another chain than "lamp"/);
    expectError(
      () => decodeAnimation(humanoid, z),
      /^it was written for another chain than "humanoid"/,
    );
  });

  it('fields out of range are named: fps, the joint count, keys[i].t, keys[i].interp', () => {
    const b = bytesOf(z);
    // the layout: version, fingerprint (2), fps, n, K, then key 0: frame, interp, …
    expect(b.slice(3, 6)).toEqual([24, 10, 3]);
    expectError(
      () => decodeAnimation(luxo, resum([...b.slice(0, 3), 25, ...b.slice(4)])),
      /^fps must be 24 or 30 \(got 25\)/,
    );
    expectError(
      () => decodeAnimation(luxo, resum([...b.slice(0, 4), 9, ...b.slice(5)])),
      /^it is for a chain of 9 joints; "luxo" has 10/,
    );
    expectError(
      () => decodeAnimation(luxo, resum([...b.slice(0, 7), 3, ...b.slice(8)])),
      /^keys\[0\]\.interp must be 0 \(linear\), 1 \(spline\) or 2 \(goals\) \(got 3\)/,
    );
    // key 0 at frame 0x7f·… beyond 600 s: frame 127 + 128·127 = 16383 > 14400
    expectError(
      () => decodeAnimation(luxo, resum([...b.slice(0, 6), 0xff, 0x7f, ...b.slice(7)])),
      /^keys\[0\]\.t must be at most 600 s \(got frame 16383 at 24 fps\)/,
    );
    // K = 1001
    expectError(
      () => decodeAnimation(luxo, resum([...b.slice(0, 5), 0xe9, 0x07, ...b.slice(6)])),
      /^keys: it has 1001 keys; at most 1000 are allowed/,
    );
  });
});

describe('property: the round trip on random animations', () => {
  const keyArb = (chain: typeof luxo) =>
    fc.record({
      step: fc.integer({ min: 1, max: 90 }),
      interp: fc.constantFrom(...KEY_INTERPOLATIONS),
      theta: fc.tuple(
        ...Array.from({ length: chain.n }, (_, j) =>
          fc.double({
            min: Number.isFinite(chain.lower[j]) ? chain.lower[j] : -20,
            max: Number.isFinite(chain.upper[j]) ? chain.upper[j] : 20,
            noNaN: true,
          }),
        ),
      ),
    });
  for (const [chain, name] of [
    [luxo, 'luxo'],
    [humanoid, 'humanoid'],
  ] as const) {
    it(`${name}: decode(encode(a)) keeps times and interps, values within half a quantum and the limits; encode is idempotent (seed 42)`, () => {
      fc.assert(
        fc.property(
          fc.constantFrom(24 as const, 30 as const),
          fc.integer({ min: 0, max: 50 }),
          fc.array(keyArb(chain), { minLength: 0, maxLength: 12 }),
          (fps, first, ks) => {
            let frame = first - ks[0]?.step;
            const a = createAnimation(
              fps,
              ks.map((k) => ({ t: (frame += k.step) / fps, theta: k.theta, interp: k.interp })),
            );
            const z = encodeAnimation(chain, a);
            if (z === null) return true;
            const back = decodeAnimation(chain, z);
            expect(back.keys.map((k) => [k.t, k.interp])).toEqual(
              a.keys.map((k) => [k.t, k.interp]),
            );
            expect(worstInQuanta(chain, a, back)).toBeLessThanOrEqual(0.5 + 1e-6);
            back.keys.forEach((k) =>
              k.theta.forEach((v, j) => {
                expect(v).toBeGreaterThanOrEqual(chain.lower[j]);
                expect(v).toBeLessThanOrEqual(chain.upper[j]);
              }),
            );
            expect(encodeAnimation(chain, back)).toBe(z);
            return true;
          },
        ),
        { seed: 42, numRuns: 150 },
      );
    });
  }
});
