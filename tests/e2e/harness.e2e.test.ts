/**
 * Tests of the harness itself, on pages it writes: errors are caught, pixels are read right.
 * Independent of the site, so a broken page cannot hide a broken harness (or the reverse).
 */
import { deflateSync } from 'node:zlib';
import { describe, expect, inject, it } from 'vitest';
import { canvasPixelStats, decodePNG, pixelStats, relativeLuminance, withPage } from './harness.ts';

const baseURL = inject('e2eBaseURL');

function page(html: string): string {
  return `data:text/html;charset=utf-8,${encodeURIComponent(html)}`;
}

/** A hand-made PNG (colour type 2 or 6) with every filter type, to check the decoder. */
function makePNG(
  width: number,
  height: number,
  channels: 3 | 4,
  px: (x: number, y: number) => number[],
): Uint8Array {
  const stride = width * channels;
  const raw: number[] = [];
  const rows: number[][] = [];
  for (let y = 0; y < height; y++) {
    const row: number[] = [];
    for (let x = 0; x < width; x++) row.push(...px(x, y).slice(0, channels));
    rows.push(row);
  }
  for (let y = 0; y < height; y++) {
    const filter = y % 5;
    raw.push(filter);
    const row = rows[y];
    const prev = y > 0 ? rows[y - 1] : new Array<number>(stride).fill(0);
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? row[x - channels] : 0;
      const b = prev[x];
      const c = x >= channels ? prev[x - channels] : 0;
      let pred = 0;
      if (filter === 1) pred = a;
      else if (filter === 2) pred = b;
      else if (filter === 3) pred = (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a),
          pb = Math.abs(p - b),
          pc = Math.abs(p - c);
        pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      raw.push((row[x] - pred) & 0xff);
    }
  }
  const chunk = (type: string, body: Uint8Array) => {
    const out = Buffer.alloc(12 + body.length);
    out.writeUInt32BE(body.length, 0);
    out.write(type, 4, 'ascii');
    Buffer.from(body).copy(out, 8);
    return out; // CRC left 0: the decoder does not check it
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr[8] = 8;
  ihdr[9] = channels === 3 ? 2 : 6;
  const idat = deflateSync(Uint8Array.from(raw));
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', ihdr),
    chunk('IDAT', idat.subarray(0, 7)), // split IDAT across chunks
    chunk('IDAT', idat.subarray(7)),
    chunk('IEND', new Uint8Array(0)),
  ]);
}

describe('PNG decoder and pixel statistics (no browser)', () => {
  it('decodes RGB and RGBA with all five filter types', () => {
    const px = (x: number, y: number) => [
      (x * 37 + y * 11) & 255,
      (x * y * 7) & 255,
      (255 - x * 13) & 255,
      (x + y * 3) & 255,
    ];
    for (const ch of [3, 4] as const) {
      const img = decodePNG(makePNG(9, 10, ch, px));
      expect([img.width, img.height]).toEqual([9, 10]);
      for (let y = 0; y < 10; y++) {
        for (let x = 0; x < 9; x++) {
          const o = (y * 9 + x) * 4;
          const want = px(x, y);
          expect(Array.from(img.data.subarray(o, o + 4))).toEqual([
            want[0],
            want[1],
            want[2],
            ch === 4 ? want[3] : 255,
          ]);
        }
      }
    }
  });

  it('counts pixels that differ from the dominant colour', () => {
    const img = decodePNG(
      makePNG(10, 10, 3, (x, y) => (x < 3 && y < 2 ? [200, 10, 10] : [20, 22, 30])),
    );
    const s = pixelStats(img);
    expect(s.background).toEqual([20, 22, 30]);
    expect(s.differing).toBe(6);
    expect(s.fraction).toBeCloseTo(0.06, 12);
  });

  it('relative luminance: white 1, black 0, #808080 ≈ 0.216', () => {
    expect(relativeLuminance(255, 255, 255)).toBeCloseTo(1, 12);
    expect(relativeLuminance(0, 0, 0)).toBe(0);
    expect(relativeLuminance(128, 128, 128)).toBeCloseTo(0.2158, 3);
  });
});

describe.skipIf(!baseURL)('browser harness', () => {
  it('fails a page that calls console.error', async () => {
    const run = withPage(
      page('<script>console.error("boom from the page")</script>'),
      async () => {},
      {
        failureScreenshot: false,
      },
    );
    await expect(run).rejects.toThrow(/console\.error: boom from the page/);
  });

  it('fails a page with an uncaught exception (pageerror)', async () => {
    const run = withPage(
      page('<script>setTimeout(() => { throw new Error("late failure") }, 0)</script>'),
      async ({ page: p }) => {
        await p.waitForTimeout(100);
      },
      { failureScreenshot: false },
    );
    await expect(run).rejects.toThrow(/pageerror: .*late failure/);
  });

  it('passes a page with only warnings and logs', async () => {
    await withPage(
      page('<script>console.warn("just a warning"); console.log("hello")</script>'),
      async () => {},
    );
  });

  it('reads WebGL pixels from an element screenshot without preserveDrawingBuffer', async () => {
    const html = `<body style="margin:0;background:#000">
      <canvas width="200" height="100" style="display:block"></canvas>
      <script>
        const gl = document.querySelector('canvas').getContext('webgl2');
        function frame() {
          gl.disable(gl.SCISSOR_TEST);
          gl.clearColor(0.1, 0.1, 0.1, 1); gl.clear(gl.COLOR_BUFFER_BIT);
          gl.enable(gl.SCISSOR_TEST); gl.scissor(0, 0, 50, 100);
          gl.clearColor(1, 0.5, 0, 1); gl.clear(gl.COLOR_BUFFER_BIT);
          window.drawn = (window.drawn || 0) + 1;
        }
        requestAnimationFrame(frame); // one frame only: the buffer is not preserved afterwards
      </script></body>`;
    await withPage(page(html), async ({ page: p }) => {
      await p.waitForFunction(() => (window as unknown as { drawn?: number }).drawn === 1);
      const s = await canvasPixelStats(p);
      expect(s.total).toBe(200 * 100);
      expect(s.background[0]).toBeGreaterThan(20);
      expect(s.background[0]).toBeLessThan(31);
      expect(s.fraction).toBeCloseTo(0.25, 2);
    });
  });
});
