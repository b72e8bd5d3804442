/**
 * Regression (issue 10, item 9): links that round-trip.
 * - "Copy link" of a custom chain of about 45 joints or more wrote a link past the reader's limit
 *   of 4,000 characters per parameter, and the link opened on the default preset with a notice.
 *   Copy link now writes the compact form z= (the plain query, deflate-raw, base64url), and a
 *   60-joint chain round-trips exactly: θ, goal, method, λ, safeguards, mode, compare, orient,
 *   maxstep and the chain spec;
 * - a z= value is untrusted: too long, not base64url, not deflate, a zip bomb, not UTF-8, or
 *   holding a parameter the reader does not know is refused whole with a notice naming “z”, and
 *   the page starts on the defaults; what it inflates to is checked field by field as a plain link;
 * - every plain form still opens;
 * - a state too large even compact is refused at copy time with a message saying so, and its
 *   JSON document holds the chain and every parameter.
 * Node 20 has CompressionStream and DecompressionStream as globals, as the page has.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  COMPACT_PARAM,
  MAX_INFLATED_BYTES,
  decodeCompact,
  deflateRaw,
  encodeCompact,
  fromBase64url,
  inflateRaw,
  readLink,
  stateDocument,
  toBase64url,
  writeLink,
} from '../../src/model/link.ts';
import {
  DEFAULT_STATE,
  MAX_CHAIN_VALUE_LENGTH,
  MAX_VALUE_LENGTH,
  type PlaygroundState,
  parseState,
  serializeState,
} from '../../src/model/urlState.ts';
import { chainJSON } from '../../src/model/customChain.ts';
import {
  createChain,
  forwardKinematics,
  toChainSpec,
  type ChainSpec,
} from '../../src/solver/index.ts';
import { mulberry32 } from '../../src/solver/random.ts';

/** A chain of n joints, axes cycling z, y, x, with origins of 3 decimals (a hand-written spec's precision). */
function longChain(n: number, seed = 10, digits = 3): ChainSpec {
  const rand = mulberry32(seed);
  const r = (s: number) => Number((s * rand()).toFixed(digits));
  const axes: [number, number, number][] = [
    [0, 0, 1],
    [0, 1, 0],
    [1, 0, 0],
  ];
  return {
    name: `a ${n}-joint arm`,
    joints: Array.from({ length: n }, (_, j) => ({
      name: `j${j + 1}`,
      axis: axes[j % 3],
      origin: {
        xyz:
          j === 0
            ? ([0, 0, 0] as [number, number, number])
            : ([r(0.08), r(0.02), r(0.02)] as [number, number, number]),
      },
      limits: [-2.5, 2.5] as [number, number],
    })),
    tool: { xyz: [0.05, 0, 0] },
  };
}

/** The state Copy link writes for a chain: its canonical text, a full-precision pose and goal, and every setting off its default. */
function stateFor(spec: ChainSpec): PlaygroundState {
  const chain = createChain(spec);
  const rand = mulberry32(3);
  const theta = Array.from({ length: chain.n }, () => 4 * rand() - 2);
  const e = forwardKinematics(chain, theta).position;
  return {
    ...DEFAULT_STATE,
    chain: JSON.stringify(JSON.parse(chainJSON(chain))),
    theta,
    goal: [e[0] + (0.1 * Math.PI) / 7, e[1] - (1 / 3) * 0.1, e[2] + Math.E / 100],
    method: 'sdls',
    lambda: 0.0123456789,
    mode: 'step',
    compare: 'pinv',
    orient: [0, 0, 0.6, 0.8],
    maxStep: 0.25,
    safeguards: ['trust-region', 'step-rejection'],
  };
}

describe('regression: compact links (issue 10, item 9)', () => {
  it('a 60-joint custom chain round-trips exactly through z=, and through its plain link', async () => {
    const s = stateFor(longChain(60));
    // the plain form failed before: its chain= alone is past the 4,000 characters of the other
    // parameters, and the page's own plain links (ik.stateURL(), the projector toggle's reload)
    // were refused (issue 20); chain= is now read up to MAX_CHAIN_VALUE_LENGTH
    expect(s.chain!.length).toBeGreaterThan(MAX_VALUE_LENGTH);
    const plain = parseState(serializeState(s));
    expect(plain.notices).toEqual([]);
    expect(plain.state).toEqual(s);
    const tooLong = parseState(
      `chain=${encodeURIComponent(' '.repeat(MAX_CHAIN_VALUE_LENGTH + 1))}`,
    ).notices.join(' ');
    expect(tooLong).toContain('“chain”');
    expect(tooLong).toContain(`at most ${MAX_CHAIN_VALUE_LENGTH} characters`);

    const w = await writeLink(s);
    if (!w.ok) throw new Error(w.message);
    expect(w.query.startsWith(`${COMPACT_PARAM}=`)).toBe(true);
    expect(w.query.length).toBeLessThanOrEqual(MAX_VALUE_LENGTH + 2);
    expect(w.plain).toBe(serializeState(s));
    console.log(`60 joints: plain ${w.plain.length} characters, compact ${w.query.length}`);

    const r = await readLink(`?${w.query}`);
    expect(r.notices).toEqual([]);
    expect(r.compact).toBe(true);
    expect(r.state).toEqual(s);
    // the chain itself, spec for spec (the page's chainJSON of it is what it was)
    expect(r.custom).not.toBeNull();
    expect(chainJSON(r.custom!)).toBe(chainJSON(createChain(longChain(60))));
    expect(toChainSpec(r.custom!.spec)).toEqual(toChainSpec(createChain(longChain(60)).spec));
  });

  it('45 joints (where plain links began to fail) up to 120 joints of such a spec fit a compact link', async () => {
    for (const n of [45, 60, 90, 120]) {
      const w = await writeLink(stateFor(longChain(n)));
      expect(w.ok, `${n} joints`).toBe(true);
    }
  });

  it('property: any text survives encodeCompact → decodeCompact (fast-check, seed 9)', async () => {
    await fc.assert(
      fc.asyncProperty(fc.string({ unit: 'grapheme', maxLength: 300 }), async (text) => {
        expect(await decodeCompact(await encodeCompact(text))).toBe(text);
      }),
      { seed: 9, numRuns: 100 },
    );
  });

  it('base64url: bytes round-trip without padding; other characters and impossible lengths are refused naming z', () => {
    fc.assert(
      fc.property(fc.uint8Array({ maxLength: 200 }), (bytes) => {
        const t = toBase64url(bytes);
        expect(t).toMatch(/^[A-Za-z0-9_-]*$/);
        expect(Array.from(fromBase64url(t))).toEqual(Array.from(bytes));
      }),
      { seed: 5, numRuns: 200 },
    );
    for (const bad of ['ab+c', 'ab/c', 'abc=', 'a b', 'abcde', '<script>']) {
      expect(() => fromBase64url(bad), bad).toThrow(/base64url/);
    }
  });

  it('a zip bomb is refused with a notice naming “z”: inflating stops at the cap', async () => {
    const huge = new TextEncoder().encode(`preset=${'a'.repeat(3_000_000)}`);
    const z = toBase64url(await deflateRaw(huge));
    expect(z.length).toBeLessThanOrEqual(MAX_VALUE_LENGTH);
    await expect(inflateRaw(fromBase64url(z))).rejects.toThrow(
      `more than ${MAX_INFLATED_BYTES} bytes`,
    );
    const r = await readLink(`?z=${z}`);
    expect(r.notices).toHaveLength(1);
    expect(r.notices[0]).toContain('“z”');
    expect(r.notices[0]).toContain('inflates to more than');
    expect(r.state).toEqual(DEFAULT_STATE);
  });

  it('a z= longer than the reader’s limit is refused before it is decoded', async () => {
    const r = await readLink(`?z=${'A'.repeat(MAX_VALUE_LENGTH + 1)}`);
    expect(r.notices[0]).toContain('“z”');
    expect(r.notices[0]).toContain(`at most ${MAX_VALUE_LENGTH}`);
    expect(r.state).toEqual(DEFAULT_STATE);
  });

  const compactOf = async (text: string | Uint8Array) =>
    toBase64url(await deflateRaw(typeof text === 'string' ? new TextEncoder().encode(text) : text));

  it('damaged content is refused whole, naming “z”: not deflate, truncated, not UTF-8, unknown or repeated parameters, a z inside', async () => {
    const good = (await writeLink(stateFor(longChain(8)))) as { ok: true; query: string };
    const z = good.query.slice(2);
    const cases: [string, string][] = [
      ['empty', ''],
      ['not deflate', toBase64url(new Uint8Array([0xff, 0xff, 0xff, 0xff]))],
      ['truncated', z.slice(0, z.length - 8)],
      ['not UTF-8', await compactOf(new Uint8Array([0x70, 0x3d, 0xc3, 0x28]))],
      ['an unknown parameter', await compactOf('preset=arm7&evil=1')],
      ['a parameter twice', await compactOf('preset=arm7&preset=puma6')],
      ['a z inside', await compactOf(`preset=arm7&z=${z}`)],
    ];
    for (const [what, value] of cases) {
      const r = await readLink(`?z=${value}`);
      expect(r.notices.length, what).toBe(1);
      expect(r.notices[0], what).toMatch(
        /^Ignored the URL parameter “z” \(the compact link\): .+\. Using the defaults\.$/,
      );
      expect(r.state, what).toEqual(DEFAULT_STATE);
    }
  });

  it('property: a tampered compact link never throws and never yields a value the plain reader would refuse (fast-check, seed 21)', async () => {
    const good = (await writeLink(stateFor(longChain(12)))) as { ok: true; query: string };
    const z = good.query.slice(2);
    const alphabet = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
    await fc.assert(
      fc.asyncProperty(fc.nat(z.length - 1), fc.nat(63), async (at, c) => {
        const t = z.slice(0, at) + alphabet[c] + z.slice(at + 1);
        const r = await readLink(`?z=${t}`);
        for (const n of r.notices) expect(n).toMatch(/^Ignored the URL parameter “[a-z]+”/);
        // whatever survived is a state the plain reader takes as it is
        const again = parseState(serializeState(r.state), { maxValueLength: MAX_INFLATED_BYTES });
        expect(again.notices).toEqual([]);
      }),
      { seed: 21, numRuns: 150 },
    );
  });

  it('inside z= each field is checked as in a plain link, named, and falls back alone', async () => {
    const z = await compactOf('preset=arm7&method=sdls&maxstep=1e-320&lambda=-1');
    const r = await readLink(`?z=${z}`);
    expect(r.state.preset).toBe('arm7');
    expect(r.state.method).toBe('sdls');
    expect(r.state.maxStep).toBeNull();
    expect(r.state.lambda).toBeNull();
    expect(r.notices).toHaveLength(2);
    expect(r.notices[0]).toContain('“lambda” in the compact link “z”');
    expect(r.notices[1]).toContain('“maxstep” in the compact link “z”');
  });

  it('plain parameters beside z= override it (say &projector added for a lecture room), at the plain reader’s limit', async () => {
    const w = (await writeLink({ ...DEFAULT_STATE, preset: 'arm7', method: 'pinv' })) as {
      ok: true;
      query: string;
    };
    const r = await readLink(`?${w.query}&projector&method=dls`);
    expect(r.notices).toEqual([]);
    expect(r.state).toMatchObject({ preset: 'arm7', method: 'dls', projector: true });
    const long = await readLink(`?${w.query}&goal=${'1'.repeat(MAX_VALUE_LENGTH + 1)}`);
    expect(long.notices).toHaveLength(1);
    expect(long.notices[0]).toMatch(/^Ignored the URL parameter “goal”: it has 4001 characters/);
    const bad = await readLink(`?${w.query}&method=evil`);
    expect(bad.notices[0]).toMatch(
      /^Ignored the URL parameter “method” \("evil"\): .*Using the value in the compact link\.$/,
    );
    expect(bad.state.method).toBe('pinv');
  });

  it('every plain form still opens as before', async () => {
    const small = JSON.stringify({
      name: 'my arm',
      joints: [{ axis: [0, 0, 1] }, { axis: [0, 1, 0], origin: { xyz: [0, 0, 0.5] } }],
      tool: { xyz: [0.4, 0, 0] },
    });
    const links: [string, Partial<PlaygroundState>][] = [
      [
        '?preset=planar2&theta=0.1,0.2&goal=1,0.5,0&method=pinv&lambda=0.1&mode=step',
        {
          preset: 'planar2',
          theta: [0.1, 0.2],
          goal: [1, 0.5, 0],
          method: 'pinv',
          lambda: 0.1,
          mode: 'step',
        },
      ],
      ['?preset=snake&links=12', { preset: 'snake-12' }],
      [
        '?preset=arm7&compare&safeguards=restarts,trust-region&orient=0,0,0,1&maxstep=0.5&projector',
        {
          preset: 'arm7',
          compare: 'auto',
          safeguards: ['trust-region', 'restarts'],
          orient: [0, 0, 0, 1],
          maxStep: 0.5,
          projector: true,
        },
      ],
      [`?chain=${encodeURIComponent(small)}&theta=0.1,0.2`, { chain: small, theta: [0.1, 0.2] }],
    ];
    for (const [search, want] of links) {
      const r = await readLink(search);
      expect(r.notices, search).toEqual([]);
      expect(r.compact).toBe(false);
      expect(r.state, search).toMatchObject(want);
    }
    expect((await readLink(`?chain=${encodeURIComponent(small)}`)).custom?.name).toBe('my arm');
  });

  it('a state too large even compact is refused at copy time, saying so; its JSON document holds the chain and every parameter', async () => {
    // 17-digit origins compress poorly: 200 joints are about 12,000 characters compact
    const s = stateFor(longChain(200, 4, 17));
    const w = await writeLink(s);
    expect(w.ok).toBe(false);
    if (w.ok) return;
    expect(w.reason).toBe('too-large');
    expect(w.message).toMatch(
      /^This state is too large for a link: compressed it is \d+ characters/,
    );
    expect(w.message).toContain(`read up to ${MAX_VALUE_LENGTH} characters`);
    expect(w.message).toContain('Download it as JSON');
    const doc = JSON.parse(stateDocument(s)) as {
      format: string;
      version: number;
      state: Record<string, unknown>;
      chain: ChainSpec;
      query: string;
    };
    expect(doc.format).toBe('ik-playground-state');
    expect(doc.version).toBe(1);
    expect(createChain(doc.chain).n).toBe(200);
    expect(JSON.stringify(doc.chain)).toBe(s.chain);
    expect(doc.state).toMatchObject({
      theta: s.theta,
      goal: s.goal,
      method: 'sdls',
      lambda: s.lambda,
      mode: 'step',
      safeguards: s.safeguards,
    });
    const back = parseState(doc.query, { maxValueLength: MAX_INFLATED_BYTES });
    expect(back.notices).toEqual([]);
    expect(back.state).toEqual(s);
  });

  it('a state the reader would not take back is refused at copy time, naming the parameter', async () => {
    // the model takes a subnormal λ (from the console); a link must not carry it
    const w = await writeLink({ ...DEFAULT_STATE, preset: 'arm7', lambda: 1e-320 });
    expect(w.ok).toBe(false);
    if (w.ok) return;
    expect(w.reason).toBe('unreadable');
    expect(w.message).toContain('“lambda”');
    expect(w.message).toMatch(
      /^This state cannot be written as a link, because the page would not read it back: Ignored the URL parameter “lambda” .*from 1e-12 to 1e8\. Using the default\. Download it as JSON instead\.$/,
    );
  });
});
