/**
 * Keyframes in a lesson figure (src/model/lesson/keys.ts; lesson 12): the three in-betweens on the
 * same keys, Set key (controls=setkey) and its task check=keys-set, and the quoted numbers of the
 * keys (keys-max-offline, keys-path-length, keys-velocity-jump, with interp=). Golden values: the
 * stiff lamp swaying on its base hinge moves its shade on a circle of radius r = √(0.9² + 0.18²)
 * about the hinge, so the middle in-between is r(1 − cos ½Δ) from the chord, and the arc is rΔ.
 */
import { describe, expect, it } from 'vitest';
import { compileLesson } from '../../build/lessons/compile.ts';
import { ClaimError, evaluateClaim, parseClaim } from '../../src/model/lesson/claims.ts';
import { runCheck } from '../../src/model/lesson/checks.ts';
import {
  Figure,
  FigureOptionError,
  figureSettingsText,
  readFigureOptions,
} from '../../src/model/lesson/figure.ts';
import { distanceToSegment, keysApart, tipOf } from '../../src/model/lesson/keys.ts';
import { keyInbetweens, keyStats } from '../../src/model/lesson/inbetweens.ts';
import { inbetweens } from '../../src/model/keyframes.ts';

const options = (s: string) =>
  new Map(
    s.split(' ').map((kv) => {
      const [k, v] = kv.split('=');
      return [k, v ?? 'true'] as [string, string];
    }),
  );
const SWAY = readFigureOptions(
  options('id=sway preset=lamp solve=off theta=0,-0.5,0,0 keys=0,0.5,0,0'),
);
const R = Math.hypot(0.9, 0.18);
const chain = SWAY.chain;

describe('keyInbetweens: linear and Catmull–Rom angles, or goals with IK every frame', () => {
  const keys = [
    [0, 0.35, 1.6, -0.4],
    [0, -0.3, 0.6, -0.6],
    [0, 0.7, 1.5, 0.3],
  ];

  it('the angle in-betweens are keyframes.ts’s, unchanged', () => {
    expect(keyInbetweens(chain, keys, 'linear', 24)).toEqual(inbetweens(keys, 'linear', 24));
    expect(keyInbetweens(chain, keys, 'spline', 12)).toEqual(inbetweens(keys, 'spline', 12));
  });

  it('goals: every key’s frame is the key exactly, and every in-between puts the tip on the line between the keys’ tips, within the IK tolerance', () => {
    const frames = keyInbetweens(chain, keys, 'goals', 24);
    expect(frames.length).toBe(1 + 2 * 24);
    for (let k = 0; k < 3; k++) expect(frames[24 * k]).toEqual(keys[k]);
    const tips = keys.map((k) => tipOf(chain, k));
    for (let f = 0; f < frames.length; f++) {
      const seg = Math.min(1, Math.floor(f / 24));
      const u = (f - 24 * seg) / 24,
        a = tips[seg],
        b = tips[seg + 1];
      const g = a.map((v, c) => (1 - u) * v + u * b[c]);
      const e = tipOf(chain, frames[f]);
      expect(Math.hypot(...e.map((v, c) => v - g[c])), `frame ${f}`).toBeLessThan(1e-6);
    }
  });

  it('the stiff sway: angles move the tip on the hinge’s circle, r(1 − cos ½Δ) off the chord and rΔ long; goals keep it on the chord', () => {
    const lin = keyStats(chain, SWAY.keys!.poses, 'linear', 24),
      ik = keyStats(chain, SWAY.keys!.poses, 'goals', 24);
    expect(lin.maxOffline).toBeCloseTo(R * (1 - Math.cos(0.5)), 12);
    // the polygon of 24 chords of the arc: r·24·2 sin(1/48)
    expect(lin.pathLength).toBeCloseTo(R * 48 * Math.sin(1 / 48), 12);
    const chord = 2 * R * Math.sin(0.5);
    expect(ik.maxOffline).toBeLessThan(1e-6);
    expect(ik.pathLength).toBeCloseTo(chord, 6);
    expect(ik.pathLength).toBeLessThan(lin.pathLength);
  });

  it('the velocity jump: linear angles kink at the middle key, Catmull–Rom does not', () => {
    const lin = keyStats(chain, keys, 'linear', 24),
      cr = keyStats(chain, keys, 'spline', 24);
    // linear: the jump is the change of slope at the key, (Θ_C − Θ_B)/24 − (Θ_B − Θ_A)/24, per frame × 24
    const kink =
      Math.hypot(...keys[1].map((b, j) => (keys[2][j] - b) / 24 - (b - keys[0][j]) / 24)) * 24;
    expect(lin.velocityJump).toBeCloseTo(kink, 12);
    expect(cr.velocityJump).toBeLessThan(lin.velocityJump / 5);
  });

  it('distanceToSegment: to the nearest point of the segment, ends included', () => {
    expect(distanceToSegment([0.5, 1, 0], [0, 0, 0], [1, 0, 0])).toBeCloseTo(1, 15);
    expect(distanceToSegment([2, 1, 0], [0, 0, 0], [1, 0, 0])).toBeCloseTo(Math.SQRT2, 15);
    expect(distanceToSegment([3, 4, 0], [0, 0, 0], [0, 0, 0])).toBe(5);
  });
});

describe('Set key and check=keys-set', () => {
  const POSE = readFigureOptions(
    options('id=pose preset=lamp theta=0,0.35,1.6,-0.4 controls=setkey,interp,play,reset'),
  );
  const check = (fig: Figure) =>
    runCheck(
      'keys-set',
      new Map([
        ['value', '3'],
        ['apart', '0.2'],
      ]),
      fig,
      fig.state().status,
    );

  it('a setkey figure needs no keys=, takes interp= and frames=, and starts with no keys', () => {
    const o = readFigureOptions(
      options('id=p preset=lamp controls=setkey,play interp=goals frames=12'),
    );
    expect(o.keys).toBeNull();
    expect(o.interp).toBe('goals');
    expect(o.frames).toBe(12);
    expect(new Figure(o).allKeys()).toEqual([]);
    expect(() => readFigureOptions(options('id=p preset=lamp interp=goals'))).toThrow(
      FigureOptionError,
    );
    expect(figureSettingsText(new Figure(o).model.state(), o)).toMatch(
      /Set key keeps the pose shown as a key; Play shows the in-betweens of the keys set: 12 frames .* with IK \(damped least squares\) solving every frame/,
    );
  });

  it('Set key appends the pose shown, tells the subscribers, and Reset’s clearKeys forgets them', () => {
    const fig = new Figure(POSE);
    let told = 0;
    const off = fig.subscribe(() => told++);
    fig.setKey();
    expect(told).toBe(1);
    expect(fig.keysSet()).toEqual([Array.from(POSE.theta0)]);
    fig.model.setTheta([0, -0.3, 0.6, -0.6]);
    fig.setKey();
    expect(fig.allKeys()).toEqual([Array.from(POSE.theta0), [0, -0.3, 0.6, -0.6]]);
    fig.clearKeys();
    expect(fig.keysSet()).toEqual([]);
    off();
    fig.setKey();
    expect(told).toBe(4); // two keys, one clear, and the setTheta; nothing after unsubscribing
  });

  it('pressing Set key three times without posing counts once, and the check is not met', () => {
    const fig = new Figure(POSE);
    for (let i = 0; i < 3; i++) fig.setKey();
    expect(fig.keysApart(0.2)).toEqual([0]);
    const r = check(fig);
    expect(r.met).toBe(false);
    expect(r.detail).toMatch(/You have set 3 keys, and 1 count .*more than 0\.2 .*asks for 3/);
    expect(check(new Figure(POSE)).detail).toMatch(/^No keys set yet/);
  });

  it('a nudge of less than apart does not count; posing by dragging the goal (IK) three times does', () => {
    const fig = new Figure(POSE);
    fig.setKey();
    const e0 = tipOf(chain, POSE.theta0);
    // a nudge of 0.1 m, solved by the figure's IK
    const solveTo = (g: number[]) => {
      fig.model.setGoal(g);
      for (let i = 0; i < 50 && fig.state().status === 'running'; i++) fig.model.step(20);
    };
    solveTo([e0[0] - 0.1, e0[1], e0[2]]);
    fig.setKey();
    expect(check(fig).met).toBe(false);
    // two real poses: the shade up and back, and up in front
    solveTo([0.2, 0, 0.9]);
    fig.setKey();
    expect(check(fig).met).toBe(false);
    solveTo([0.6, 0, 0.6]);
    fig.setKey();
    expect(fig.keysApart(0.2)).toEqual([0, 2, 3]);
    const r = check(fig);
    expect(r.met).toBe(true);
    expect(r.detail).toMatch(/You have set 4 keys, and 3 count/);
  });

  it('keysApart: in the order set, each counted tip more than apart from every counted one', () => {
    const a = [0, 0.35, 1.6, -0.4],
      b = [0, -0.3, 0.6, -0.6],
      c = [0, 0.7, 1.5, 0.3];
    // C's tip is 0.127 m from A's: with apart = 0.2 it does not count after A
    expect(Math.hypot(...tipOf(chain, a).map((v, i) => v - tipOf(chain, c)[i]))).toBeLessThan(0.2);
    expect(keysApart(chain, [a, b, c], 0.2)).toEqual([0, 1]);
    expect(keysApart(chain, [a, b, c], 0.1)).toEqual([0, 1, 2]);
    expect(keysApart(chain, [], 0.1)).toEqual([]);
  });
});

describe('quoted numbers of keys', () => {
  const value = (s: string, o = SWAY) => evaluateClaim(parseClaim(s), o).value;

  it('keys-max-offline and keys-path-length by the figure’s interp or interp=', () => {
    expect(value('0.1124 keys-max-offline figure=sway')).toBeCloseTo(R * (1 - Math.cos(0.5)), 12);
    expect(value('0 keys-max-offline figure=sway interp=goals')).toBeLessThan(1e-6);
    expect(value('0.880 keys-path-length figure=sway interp=goals')).toBeCloseTo(
      2 * R * Math.sin(0.5),
      6,
    );
    expect(() => value('0 keys-max-offline figure=sway interp=bezier')).toThrow(ClaimError);
    const noKeys = readFigureOptions(options('id=p preset=lamp controls=setkey'));
    expect(() => value('0 keys-path-length figure=p', noKeys)).toThrow(/needs a figure with keys=/);
  });

  it('a lesson quotes them, and a wrong one stops the build', () => {
    const FRONT = '---\ntitle: T\norder: 1\nslides: 2-10\n---\n';
    const fig =
      '::: figure id=sway preset=lamp solve=off theta=0,-0.5,0,0 keys=0,0.5,0,0\nCaption.\n:::\n';
    expect(
      compileLesson(
        'lessons/x.md',
        `${FRONT}${fig}\nOff by {{0.1124 keys-max-offline figure=sway}} m.\n`,
      ).body,
    ).toContain('Off by 0.1124 m.');
    expect(() =>
      compileLesson(
        'lessons/x.md',
        `${FRONT}${fig}\n{{0.2 keys-velocity-jump figure=sway interp=spline}}\n`,
      ),
    ).toThrow(/the solver gives/);
  });
});
