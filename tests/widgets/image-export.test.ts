/**
 * Save image's resolution (src/widgets/imageExport.ts exportScale) and the embed code's HTML
 * (src/widgets/embed.ts embedCode). The painting itself needs a browser's layout, and is tested
 * end to end in tests/e2e/image-embed.e2e.test.ts.
 */
import { describe, expect, it } from 'vitest';
import { MAX_EXPORT_PIXELS, MAX_EXPORT_SCALE, exportScale } from '../../src/widgets/imageExport.ts';
import { EMBED_HEIGHT, EMBED_WIDTH, embedCode } from '../../src/widgets/embed.ts';

describe('exportScale: twice the device pixels, within the limits', () => {
  // [devicePixelRatio, expected image px per CSS px] for a 1280 × 800 page
  for (const [dpr, want] of [
    [1, 2],
    [1.25, 2.5],
    [1.5, 3],
    [2, 4],
    [3, MAX_EXPORT_SCALE],
    [0, 2],
    [0.5, 2],
  ] as const) {
    it(`devicePixelRatio ${dpr} → ${want}`, () => {
      expect(exportScale(1280, 800, dpr)).toBe(want);
    });
  }
  it('a very large page is drawn at the scale that fits MAX_EXPORT_PIXELS, never below 1', () => {
    const s = exportScale(6000, 4000, 2);
    expect(s).toBeLessThan(2);
    expect(6000 * 4000 * s * s).toBeLessThanOrEqual(MAX_EXPORT_PIXELS * (1 + 1e-12));
    expect(exportScale(1e5, 1e5, 2)).toBe(1);
  });
});

describe('embedCode', () => {
  it('escapes the address and the title as attribute values, with the default 16:9 size', () => {
    const code = embedCode('https://x.test/?a=1&b="2"<', 'A "title" & <more>');
    expect(code).toBe(
      `<iframe src="https://x.test/?a=1&amp;b=&quot;2&quot;&lt;" title="A &quot;title&quot; &amp; &lt;more&gt;" width="${EMBED_WIDTH}" height="${EMBED_HEIGHT}" ` +
        'style="border:0;max-width:100%" allow="fullscreen; clipboard-write" loading="lazy"></iframe>',
    );
  });
  it('parses back (DOMParser-free: one element, its attributes unescaped) to what it was given', () => {
    const src = 'http://127.0.0.1:5173/lessons/07-singularities.html?embed=pose&x=<y>';
    const code = embedCode(src, 'Singularities: figure pose', 800, 450);
    const attrs = Object.fromEntries(
      [...code.matchAll(/ ([a-z]+)="([^"]*)"/g)].map((m) => [
        m[1],
        m[2]
          .replace(/&lt;/g, '<')
          .replace(/&gt;/g, '>')
          .replace(/&quot;/g, '"')
          .replace(/&amp;/g, '&'),
      ]),
    );
    expect(attrs).toMatchObject({
      src,
      title: 'Singularities: figure pose',
      width: '800',
      height: '450',
    });
    expect(code.match(/</g)).toHaveLength(2);
  });
});
