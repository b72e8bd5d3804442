/**
 * The JSON form of an animation (animationToJSON / parseAnimation): the round trip, and every
 * malformed field refused with a message naming it, the input left as it was.
 */
import { describe, expect, it } from 'vitest';
import { TREE_PRESETS, createChain, presets } from '../../src/solver/index.ts';
import {
  AnimationFormatError,
  MAX_KEYS,
  animationToJSON,
  createAnimation,
  parseAnimation,
} from '../../src/model/animation/index.ts';

const luxo = createChain(TREE_PRESETS.luxo().spec);
const lamp = createChain(presets.lamp().spec);
const A = TREE_PRESETS.luxo().home;
const B = [0.5, 0.1, 0.3, 0.8, 0.1, -0.1, 0.5, -0.2, 1.2, 0.3];
const anim = createAnimation(30, [
  { t: 0, theta: A, interp: 'goals' },
  { t: 0.4, theta: B.map((v) => v / 3), interp: 'spline' },
  { t: 1.3, theta: B, interp: 'linear' },
]);

/** A valid document, as plain data, for the malformed cases to break one field of. */
const doc = () => JSON.parse(animationToJSON(luxo, anim)) as Record<string, any>;

describe('animationToJSON ⇄ parseAnimation', () => {
  it('round-trips exactly: fps, times, interps, every joint value to the last bit', () => {
    const text = animationToJSON(luxo, anim);
    const back = parseAnimation(luxo, text);
    expect(back).toEqual(anim);
    back.keys.forEach((k, i) =>
      k.theta.forEach((v, j) => expect(Object.is(v, anim.keys[i].theta[j])).toBe(true)),
    );
    // from the parsed value too, and the text is the same the second time
    expect(parseAnimation(luxo, JSON.parse(text))).toEqual(anim);
    expect(animationToJSON(luxo, back)).toBe(text);
  });

  it('the versioned document: format, version, chain, fps, joints, one key per line', () => {
    const text = animationToJSON(luxo, anim);
    const d = JSON.parse(text);
    expect(Object.keys(d)).toEqual(['format', 'version', 'chain', 'fps', 'joints', 'keys']);
    expect([d.format, d.version, d.chain, d.fps]).toEqual(['ik-animation', 1, 'luxo', 30]);
    expect(d.joints).toEqual([...luxo.jointNames]);
    expect(d.keys[1]).toEqual({ t: 12 / 30, interp: 'spline', theta: B.map((v) => v / 3) });
    expect(text.split('\n').filter((l) => l.includes('"theta"'))).toHaveLength(3);
    expect(parseAnimation(luxo, animationToJSON(luxo, createAnimation(24)))).toEqual(
      createAnimation(24),
    );
  });

  it('decisions: interp may be absent (linear); joints may be absent; "about" is allowed; out-of-limit values are clamped', () => {
    const d = doc();
    delete d.joints;
    delete d.keys[0].interp;
    d.about = 'a hop';
    // the lamp's elbow (luxo's joint 8) has limits −10° … 160°
    d.keys[2].theta[8] = 5;
    d.keys[2].theta[7] = -3;
    const a = parseAnimation(luxo, d);
    expect(a.keys[0].interp).toBe('linear');
    expect(a.keys[2].theta[8]).toBe(luxo.upper[8]);
    expect(a.keys[2].theta[7]).toBe(luxo.lower[7]);
    expect(luxo.upper[8]).toBeCloseTo((160 * Math.PI) / 180, 15);
  });

  it('a time on the frame grid within 1e-6 frames is read as that frame, exactly', () => {
    const d = doc();
    d.keys[1].t = 0.4 + 1e-9;
    expect(parseAnimation(luxo, d).keys[1].t).toBe(12 / 30);
  });
});

describe('parseAnimation: every malformed field is named, and the input is left as it was', () => {
  type Case = [string, (d: Record<string, any>) => unknown, RegExp];
  const cases: Case[] = [
    [
      'unknown top-level field',
      (d) => {
        d.keyz = [];
      },
      /^keyz is not a known field \(known: format, version, chain, fps, joints, keys, about\)/,
    ],
    [
      'format',
      (d) => {
        d.format = 'ik-playground-state';
      },
      /^format must be "ik-animation" \(got "ik-playground-state"\)/,
    ],
    [
      'version newer',
      (d) => {
        d.version = 2;
      },
      /^version is 2, newer than this reader \(version 1\)/,
    ],
    [
      'version type',
      (d) => {
        d.version = '1';
      },
      /^version must be 1 \(got "1"\)/,
    ],
    [
      'chain',
      (d) => {
        d.chain = 'lamp';
      },
      /^chain must be "luxo", the chain it is loaded on \(got "lamp"\)/,
    ],
    [
      'fps',
      (d) => {
        d.fps = 25;
      },
      /^fps must be 24 or 30 \(got 25\)/,
    ],
    [
      'fps absent',
      (d) => {
        delete d.fps;
      },
      /^fps must be 24 or 30 \(got undefined\)/,
    ],
    [
      'about',
      (d) => {
        d.about = 3;
      },
      /^about must be a string \(got 3\)/,
    ],
    [
      'joints length',
      (d) => {
        d.joints.pop();
      },
      /^joints has 9 names; the chain "luxo" has 10 joints/,
    ],
    [
      'joints name',
      (d) => {
        d.joints[8] = 'knee';
      },
      /^joints\[8\] must be "elbow" \(got "knee"\)/,
    ],
    [
      'keys',
      (d) => {
        d.keys = {};
      },
      /^keys must be an array of keys \{ t, theta, interp \} \(got an object\)/,
    ],
    [
      'too many keys',
      (d) => {
        d.keys = Array.from({ length: MAX_KEYS + 1 }, (_, i) => ({ t: i / 30, theta: A }));
      },
      /^keys has 1001 keys; at most 1000 are allowed/,
    ],
    [
      'key type',
      (d) => {
        d.keys[1] = [0, A];
      },
      /^keys\[1\] must be an object \{ t, theta, interp \} \(got an array\)/,
    ],
    [
      'unknown key field',
      (d) => {
        d.keys[1].interpolation = 'spline';
      },
      /^keys\[1\]\.interpolation is not a known field \(known: t, interp, theta\)/,
    ],
    [
      't type',
      (d) => {
        d.keys[1].t = '0.4';
      },
      /^keys\[1\]\.t must be a finite number of seconds \(got "0.4"\)/,
    ],
    [
      't absent',
      (d) => {
        delete d.keys[1].t;
      },
      /^keys\[1\]\.t must be a finite number of seconds \(got undefined\)/,
    ],
    [
      't negative',
      (d) => {
        d.keys[0].t = -0.1;
      },
      /^keys\[0\]\.t must be ≥ 0 \(got -0.1\)/,
    ],
    [
      't too late',
      (d) => {
        d.keys[2].t = 1e6;
      },
      /^keys\[2\]\.t must be at most 600 s \(got 1000000\)/,
    ],
    [
      't off the grid',
      (d) => {
        d.keys[1].t = 0.41;
      },
      /^keys\[1\]\.t must be a whole frame at 30 fps, k\/30 s \(got 0.41 s, frame 12.3\)/,
    ],
    [
      't unsorted',
      (d) => {
        d.keys[2].t = 0.2;
      },
      /^keys\[2\]\.t must be later than keys\[1\]\.t \(0.4 s\)/,
    ],
    [
      't repeated',
      (d) => {
        d.keys[2].t = 0.4;
      },
      /^keys\[2\]\.t is frame 12 at 30 fps, the frame of keys\[1\]; keys must be at distinct frames/,
    ],
    [
      'theta type',
      (d) => {
        d.keys[1].theta = 'A';
      },
      /^keys\[1\]\.theta must be an array of joint values \(got "A"\)/,
    ],
    [
      'theta length',
      (d) => {
        d.keys[0].theta.push(0);
      },
      /^keys\[0\]\.theta has 11 values; the chain has 10/,
    ],
    [
      'theta length, later key',
      (d) => {
        d.keys[2].theta.pop();
      },
      /^keys\[2\]\.theta has 9 values; keys\[0\] has 10/,
    ],
    [
      'theta entry',
      (d) => {
        d.keys[1].theta[4] = 'x';
      },
      /^keys\[1\]\.theta\[4\] must be a finite number \(got "x"\)/,
    ],
    [
      'theta null',
      (d) => {
        d.keys[1].theta[4] = null;
      },
      /^keys\[1\]\.theta\[4\] must be a finite number \(got null\)/,
    ],
    [
      'theta NaN (a value, not text)',
      (d) => {
        d.keys[1].theta[4] = Number.NaN;
      },
      /^keys\[1\]\.theta\[4\] must be a finite number \(got NaN\)/,
    ],
    [
      'theta nested',
      (d) => {
        d.keys[1].theta[4] = [1];
      },
      /^keys\[1\]\.theta\[4\] must be a finite number \(got an array\)/,
    ],
    [
      'prismatic beyond the supported range',
      (d) => {
        d.keys[1].theta[0] = 1e9;
      },
      /^keys\[1\]\.theta\[0\] \(joint "root x"\) is 1000000000; a prismatic joint's value must lie within/,
    ],
    [
      'interp',
      (d) => {
        d.keys[2].interp = 'cubic';
      },
      /^keys\[2\]\.interp must be one of 'linear', 'spline', 'goals' \(got "cubic"\)/,
    ],
    [
      'interp type',
      (d) => {
        d.keys[2].interp = 2;
      },
      /^keys\[2\]\.interp must be one of 'linear', 'spline', 'goals' \(got 2\)/,
    ],
  ];
  for (const [name, breakIt, message] of cases) {
    it(`${name}: ${message.source.slice(1, 40)}…`, () => {
      const d = doc();
      breakIt(d);
      const before = structuredClone(d);
      let error: unknown;
      try {
        parseAnimation(luxo, d);
      } catch (e) {
        error = e;
      }
      expect(error).toBeInstanceOf(AnimationFormatError);
      expect((error as Error).message).toMatch(message);
      expect((error as AnimationFormatError).path).toBe((error as Error).message.split(' ')[0]);
      expect(d).toEqual(before);
      // and as text, where the value survives JSON (NaN does not)
      if (!Number.isNaN(d.keys?.[1]?.theta?.[4]))
        expect(() => parseAnimation(luxo, JSON.stringify(d))).toThrow(message);
    });
  }

  it('not JSON, not an object, too long', () => {
    expect(() => parseAnimation(luxo, '{"format": ')).toThrow(
      /^the animation is not valid JSON \(/,
    );
    expect(() => parseAnimation(luxo, '[1, 2]')).toThrow(
      /^the animation must be a JSON object \{ format, version, chain, fps, keys \} \(got an array\)/,
    );
    expect(() => parseAnimation(luxo, null)).toThrow(/must be a JSON object .* \(got null\)/);
    expect(() => parseAnimation(luxo, ' '.repeat(16 * 1024 * 1024 + 1))).toThrow(
      /at most 16777216 are read/,
    );
  });

  it('nothing is evaluated: a __proto__ key is an unknown field, and a getter-free plain parse', () => {
    expect(() =>
      parseAnimation(luxo, '{"__proto__": {"polluted": 1}, "format": "ik-animation"}'),
    ).toThrow(/^__proto__ is not a known field/);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('a document for another chain', () => {
    const text = animationToJSON(lamp, createAnimation(24, [{ t: 0, theta: presets.lamp().home }]));
    expect(() => parseAnimation(luxo, text)).toThrow(/^chain must be "luxo"/);
    expect(parseAnimation(lamp, text).keys[0].theta).toEqual(presets.lamp().home);
  });
});
