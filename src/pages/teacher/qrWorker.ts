/**
 * The QR code's encoding, in a worker of its own: a file the dashboard fetches only once a
 * session is shown (qr.ts), so that neither uqr nor Vite's preload helper (which would bring the
 * site's shared chunk, 56 KB of solver the dashboard never runs) is in the page's first load.
 * Takes the text; answers with the rows of dark (true) and light modules, without a border.
 * The encoding is uqr's (MIT, pinned in package.json), error correction level M (15 % of the
 * code may be lost: a projector's glare).
 */
import { encode } from 'uqr';

self.onmessage = (e: MessageEvent<string>) => {
  postMessage(encode(e.data, { ecc: 'M', border: 0 }).data);
};
