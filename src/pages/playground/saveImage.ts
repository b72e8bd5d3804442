/**
 * The playground's Save image (and ik.exportPNG()): the scene as shown, with what is on screen of
 * its panels: the plots under the scene, and the diagnostics (status, settings, κ, σ, the
 * iteration's numbers and J) beside it, laid out as the page lays them out, drawn again at
 * exportScale() (twice the device's pixels) by the painter of src/widgets/imageExport.ts. The
 * scene and the filter plot are drawn anew at that scale, so they stay sharp; in present mode or
 * embedded, the panels are hidden, and the image is the scene with its readouts.
 */
import { type SnapshotPart, exportScale, snapshot } from '../../widgets/imageExport.ts';

export { imageFileName, toPNG } from '../../widgets/imageExport.ts';
import { plotAtScale } from '../../plots/common.ts';

/** Space between the scene and its panels, and around the whole, CSS px. */
const GAP = 12;

export interface PlaygroundImageParts {
  readonly stage: HTMLElement;
  /** The plots under the scene. */
  readonly below: HTMLElement;
  /** The diagnostics beside it. */
  readonly diagnostics: HTMLElement;
  /** The scene drawn at a scale, or null (context lost). */
  readonly renderScene: (scale: number) => HTMLCanvasElement | null;
  readonly sceneCanvas: HTMLCanvasElement;
}

const shown = (e: HTMLElement) => {
  const r = e.getBoundingClientRect();
  return r.width > 0 && r.height > 0 ? r : null;
};

/** The image on a canvas, and its scale (image px per CSS px). */
export function playgroundImage(p: PlaygroundImageParts): {
  canvas: HTMLCanvasElement;
  scale: number;
} {
  const stage = shown(p.stage);
  if (!stage) throw new Error('Save image: the scene is not on screen.');
  // the scene at the top left, the plots under it, the diagnostics beside them; GAP around all
  const parts: SnapshotPart[] = [{ element: p.stage, x: GAP, y: GAP }];
  let leftWidth = stage.width,
    leftHeight = stage.height;
  const below = shown(p.below),
    diag = shown(p.diagnostics);
  if (below) {
    parts.push({ element: p.below, x: GAP, y: GAP + leftHeight + GAP });
    leftHeight += GAP + below.height;
    leftWidth = Math.max(leftWidth, below.width);
  }
  let width = GAP + leftWidth + GAP,
    height = GAP + leftHeight + GAP;
  if (diag) {
    // on the panel's background (the section's own is transparent)
    const panel = p.diagnostics.parentElement
      ? getComputedStyle(p.diagnostics.parentElement).backgroundColor
      : '';
    parts.push({
      element: p.diagnostics,
      x: width,
      y: GAP,
      ...(panel ? { background: panel } : {}),
    });
    width += diag.width + GAP;
    height = Math.max(height, GAP + diag.height + GAP);
  }
  const scale = exportScale(width, height);
  const canvas = snapshot(parts, {
    width,
    height,
    scale,
    background: getComputedStyle(document.body).backgroundColor,
    source: (c, s) => (c === p.sceneCanvas ? p.renderScene(s) : plotAtScale(c, s)),
  });
  return { canvas, scale };
}
