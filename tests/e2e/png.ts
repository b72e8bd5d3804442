/**
 * A tiny PNG decoder for what Chromium's screenshots contain: 8-bit, non-interlaced, colour
 * type 0 (grey), 2 (RGB), 4 (grey + alpha) or 6 (RGBA). Anything else throws, naming what it
 * found, rather than returning wrong pixels. Output is always RGBA, 4 bytes a pixel.
 */
import { inflateSync } from 'node:zlib';

export interface RGBAImage {
  width: number;
  height: number;
  /** width · height · 4 bytes, row-major, R G B A */
  data: Uint8Array;
}

const SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
const CHANNELS: Record<number, number> = { 0: 1, 2: 3, 4: 2, 6: 4 };

export function decodePNG(buf: Uint8Array): RGBAImage {
  for (let i = 0; i < SIGNATURE.length; i++) {
    if (buf[i] !== SIGNATURE[i]) throw new Error('decodePNG: not a PNG (bad signature)');
  }
  const view = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
  let pos = 8;
  let width = 0;
  let height = 0;
  let colourType = -1;
  const idat: Uint8Array[] = [];
  while (pos + 8 <= buf.length) {
    const len = view.getUint32(pos);
    const type = String.fromCharCode(buf[pos + 4], buf[pos + 5], buf[pos + 6], buf[pos + 7]);
    const body = buf.subarray(pos + 8, pos + 8 + len);
    if (body.length !== len) throw new Error(`decodePNG: truncated ${type} chunk`);
    if (type === 'IHDR') {
      width = view.getUint32(pos + 8);
      height = view.getUint32(pos + 12);
      const bitDepth = body[8];
      colourType = body[9];
      const interlace = body[12];
      if (bitDepth !== 8) throw new Error(`decodePNG: bit depth ${bitDepth} unsupported (8 only)`);
      if (!(colourType in CHANNELS))
        throw new Error(`decodePNG: colour type ${colourType} unsupported`);
      if (interlace !== 0) throw new Error('decodePNG: interlaced PNG unsupported');
    } else if (type === 'IDAT') {
      idat.push(body);
    } else if (type === 'IEND') {
      break;
    }
    pos += 12 + len; // length, type, body, CRC
  }
  if (colourType < 0 || width === 0 || height === 0) throw new Error('decodePNG: no IHDR');
  const channels = CHANNELS[colourType];
  const stride = width * channels;
  const raw = inflateSync(Buffer.concat(idat));
  if (raw.length < height * (stride + 1)) throw new Error('decodePNG: image data too short');

  // Undo the per-row filters (PNG spec §9), bytes-per-pixel = channels at bit depth 8.
  const pixels = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const row = pixels.subarray(y * stride, (y + 1) * stride);
    const prev = y > 0 ? pixels.subarray((y - 1) * stride, y * stride) : null;
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? row[x - channels] : 0;
      const b = prev ? prev[x] : 0;
      const c = prev && x >= channels ? prev[x - channels] : 0;
      let v: number;
      switch (filter) {
        case 0:
          v = src[x];
          break;
        case 1:
          v = src[x] + a;
          break;
        case 2:
          v = src[x] + b;
          break;
        case 3:
          v = src[x] + ((a + b) >> 1);
          break;
        case 4: {
          const p = a + b - c;
          const pa = Math.abs(p - a);
          const pb = Math.abs(p - b);
          const pc = Math.abs(p - c);
          v = src[x] + (pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
          break;
        }
        default:
          throw new Error(`decodePNG: bad filter type ${filter} in row ${y}`);
      }
      row[x] = v & 0xff;
    }
  }

  const data = new Uint8Array(width * height * 4);
  for (let i = 0, j = 0; i < width * height; i++, j += channels) {
    const o = i * 4;
    switch (colourType) {
      case 0:
        data[o] = data[o + 1] = data[o + 2] = pixels[j];
        data[o + 3] = 255;
        break;
      case 4:
        data[o] = data[o + 1] = data[o + 2] = pixels[j];
        data[o + 3] = pixels[j + 1];
        break;
      case 2:
        data[o] = pixels[j];
        data[o + 1] = pixels[j + 1];
        data[o + 2] = pixels[j + 2];
        data[o + 3] = 255;
        break;
      default:
        data[o] = pixels[j];
        data[o + 1] = pixels[j + 1];
        data[o + 2] = pixels[j + 2];
        data[o + 3] = pixels[j + 3];
    }
  }
  return { width, height, data };
}

export interface PixelStats {
  /** the most frequent colour, taken to be the background, [r, g, b] */
  background: [number, number, number];
  /** pixels whose colour differs from the background by more than the tolerance in some channel */
  differing: number;
  total: number;
  fraction: number;
}

/**
 * Count the pixels that differ from the background. The background is the image's most frequent
 * colour unless given; `tolerance` (per channel, 0–255) absorbs dithering and antialiasing.
 */
export function pixelStats(
  img: RGBAImage,
  background?: [number, number, number],
  tolerance = 12,
): PixelStats {
  const n = img.width * img.height;
  let bg = background;
  if (!bg) {
    const counts = new Map<number, number>();
    let best = 0;
    let bestKey = 0;
    for (let i = 0; i < n; i++) {
      const o = i * 4;
      const key = (img.data[o] << 16) | (img.data[o + 1] << 8) | img.data[o + 2];
      const c = (counts.get(key) ?? 0) + 1;
      counts.set(key, c);
      if (c > best) {
        best = c;
        bestKey = key;
      }
    }
    bg = [(bestKey >> 16) & 0xff, (bestKey >> 8) & 0xff, bestKey & 0xff];
  }
  let differing = 0;
  for (let i = 0; i < n; i++) {
    const o = i * 4;
    if (
      Math.abs(img.data[o] - bg[0]) > tolerance ||
      Math.abs(img.data[o + 1] - bg[1]) > tolerance ||
      Math.abs(img.data[o + 2] - bg[2]) > tolerance
    )
      differing++;
  }
  return { background: bg, differing, total: n, fraction: n ? differing / n : 0 };
}

/** WCAG relative luminance of an sRGB colour given as 0–255 channels, in [0, 1]. */
export function relativeLuminance(r: number, g: number, b: number): number {
  const lin = (c: number) => {
    const s = c / 255;
    return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b);
}
