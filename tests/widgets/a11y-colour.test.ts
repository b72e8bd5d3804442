/**
 * Issue 10, items 5 and 6: the pure parts of the colour and accessibility work. The keys of the
 * keyboard sliders (λ, the largest step); what the status's live region says and when it changes;
 * the strip charts' labelled gridlines; the filter plot's legend rows; the compare arm's dashes
 * and the ellipse's outline loops; and the palette's contrast of the goal against the joints.
 */
import { describe, expect, it } from 'vitest';
import { sliderKeyValue } from '../../src/widgets/sliderKeys.ts';
import { statusAnnouncement } from '../../src/widgets/statusLive.ts';
import { logSplits, logTickLabel } from '../../src/widgets/stripChart.ts';
import { flowRows } from '../../src/plots/common.ts';
import {
  GHOST_DASHES,
  GHOST_DASH_DUTY,
  dashCentre,
  dashLength,
  unitLoopSegments,
} from '../../src/scene/armView.ts';
import {
  DARK_THEME,
  LESSON_COLORS,
  LESSON_THEME,
  OKABE_ITO,
  PROJECTOR_THEME,
} from '../../src/theme/palette.ts';

describe('keyboard slider keys (sliderKeyValue)', () => {
  const r = { min: 0, max: 400, step: 1, page: 20 };
  it('arrows move by one step, Page keys by a page, Home/End to the ends', () => {
    expect(sliderKeyValue('ArrowRight', 10, r)).toBe(11);
    expect(sliderKeyValue('ArrowUp', 10, r)).toBe(11);
    expect(sliderKeyValue('ArrowLeft', 10, r)).toBe(9);
    expect(sliderKeyValue('ArrowDown', 10, r)).toBe(9);
    expect(sliderKeyValue('PageUp', 10, r)).toBe(30);
    expect(sliderKeyValue('PageDown', 10, r)).toBe(0);
    expect(sliderKeyValue('Home', 123, r)).toBe(0);
    expect(sliderKeyValue('End', 123, r)).toBe(400);
  });
  it('clamps to the range, rounds to the step grid, and ignores other keys', () => {
    expect(sliderKeyValue('ArrowRight', 400, r)).toBe(400);
    expect(sliderKeyValue('ArrowLeft', 0, r)).toBe(0);
    expect(sliderKeyValue('ArrowRight', 10.4, r)).toBe(11);
    expect(sliderKeyValue('a', 10, r)).toBeNull();
    expect(sliderKeyValue('Tab', 10, r)).toBeNull();
    expect(sliderKeyValue('PageUp', 0, { min: 0, max: 300, step: 1 })).toBe(30); // default page: a tenth
  });
});

describe('the status live region (statusAnnouncement)', () => {
  it('says the sentence of a status at rest, nothing while iterating', () => {
    expect(statusAnnouncement('converged', 'converged', 'converged: ‖G − E‖ = 1e-9 …')).toEqual({
      key: 'converged|converged',
      text: 'converged: ‖G − E‖ = 1e-9 …',
    });
    expect(statusAnnouncement('running', 'iterating', 'iterating: …')).toEqual({
      key: '',
      text: '',
    });
    expect(statusAnnouncement('running', '', '')).toEqual({ key: '', text: '' });
  });
  it('changes its key with the status, not with the numbers of the sentence', () => {
    const a = statusAnnouncement('unreachable', 'unreachable', 'unreachable: … closest 0.51');
    const b = statusAnnouncement('unreachable', 'unreachable', 'unreachable: … closest 0.50');
    expect(a.key).toBe(b.key);
    expect(statusAnnouncement('stalled', 'stalled at a singularity', 's').key).not.toBe(
      statusAnnouncement('stalled', 'stalled at a joint limit', 's').key,
    );
  });
});

describe('strip chart gridlines: every one labelled', () => {
  it('a few decades, the top one included, each with its label', () => {
    const s = logSplits(3e-8, 2);
    expect(s.length).toBeGreaterThanOrEqual(2);
    expect(s.length).toBeLessThanOrEqual(5);
    expect(s[s.length - 1]).toBe(10);
    for (const v of s) expect(logTickLabel(v)).toMatch(/^1e-?\d+$/);
    expect(logTickLabel(1e-7)).toBe('1e-7');
    expect(logTickLabel(null)).toBe('');
  });
});

describe('legend rows above a plot (flowRows)', () => {
  it('fills a row, then wraps; an item wider than the row gets its own', () => {
    expect(flowRows([50, 50, 50], 200, 10)).toEqual([
      { row: 0, x: 0 },
      { row: 0, x: 60 },
      { row: 0, x: 120 },
    ]);
    expect(flowRows([100, 100, 100], 200, 10)).toEqual([
      { row: 0, x: 0 },
      { row: 1, x: 0 },
      { row: 2, x: 0 },
    ]);
    expect(flowRows([300, 20], 200, 10)).toEqual([
      { row: 0, x: 0 },
      { row: 1, x: 0 },
    ]);
    expect(flowRows([], 200)).toEqual([]);
  });
});

describe('the compare arm’s dashes and the ellipse’s outline', () => {
  it('dashes are evenly spaced, inside the link, with gaps at both ends', () => {
    const len = dashLength();
    expect(len).toBeCloseTo(GHOST_DASH_DUTY / GHOST_DASHES, 15);
    for (let k = 0; k < GHOST_DASHES; k++) {
      const c = dashCentre(k);
      expect(c - len / 2).toBeGreaterThan(0);
      expect(c + len / 2).toBeLessThan(1);
      if (k > 0) expect(c - dashCentre(k - 1)).toBeCloseTo(1 / GHOST_DASHES, 15);
    }
  });
  it('outline loops are closed unit circles in their coordinate plane', () => {
    for (const plane of [0, 1, 2] as const) {
      const seg = unitLoopSegments(plane, 32);
      expect(seg.length).toBe(6 * 32);
      const off = (plane + 2) % 3;
      for (let i = 0; i < seg.length; i += 3) {
        expect(Math.hypot(seg[i], seg[i + 1], seg[i + 2])).toBeCloseTo(1, 6);
        expect(seg[i + off]).toBe(0);
      }
      // each segment starts where the last one ended, and the last ends at the first's start
      for (let s = 1; s < 32; s++)
        for (let c = 0; c < 3; c++) expect(seg[6 * s + c]).toBe(seg[6 * (s - 1) + 3 + c]);
      for (let c = 0; c < 3; c++) expect(seg[6 * 31 + 3 + c]).toBeCloseTo(seg[c], 6);
    }
  });
});

describe('palette: the goal apart from the joints by lightness, the compare arm by colour', () => {
  const lum = (c: number) => {
    const lin = (v: number) => {
      const s = v / 255;
      return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
    };
    return 0.2126 * lin((c >> 16) & 255) + 0.7152 * lin((c >> 8) & 255) + 0.0722 * lin(c & 255);
  };
  const contrast = (a: number, b: number) =>
    (Math.max(lum(a), lum(b)) + 0.05) / (Math.min(lum(a), lum(b)) + 0.05);
  it('the goal’s core is at the far end of lightness from the joints in every theme', () => {
    // as flat colours; lit and shaded, the joints are darker still (tests/e2e/colour measures the
    // rendered pixels: 3.5:1 on the dark stage under deuteranopia)
    expect(contrast(DARK_THEME.goalCore, DARK_THEME.joint)).toBeGreaterThanOrEqual(2);
    expect(lum(DARK_THEME.goalCore)).toBeGreaterThan(lum(DARK_THEME.joint));
    for (const t of [PROJECTOR_THEME, LESSON_THEME]) {
      expect(contrast(t.goalCore, t.joint)).toBeGreaterThanOrEqual(7);
      expect(lum(t.goalCore)).toBeLessThan(lum(t.joint));
    }
  });
  it('the compare arm is not the joints’ orange, and the lessons’ pinv plots share its colour', () => {
    for (const t of [DARK_THEME, PROJECTOR_THEME, LESSON_THEME]) expect(t.ghost).not.toBe(t.joint);
    expect(LESSON_THEME.ghost).toBe(LESSON_COLORS.pinv);
    expect(LESSON_COLORS.pinv).toBe(OKABE_ITO.purple);
  });
});
