/**
 * Colours used everywhere: the Okabe–Ito palette, safe for the common colour-vision
 * deficiencies. Two themes: the default dark stage, and a light, high-contrast one for
 * projectors (black projects as nothing).
 */
export const OKABE_ITO = {
  orange: 0xe69f00,
  skyBlue: 0x56b4e9,
  green: 0x009e73,
  yellow: 0xf0e442,
  blue: 0x0072b2,
  vermillion: 0xd55e00,
  purple: 0xcc79a7,
  black: 0x000000,
} as const;

export interface Theme {
  background: number;
  grid: number;
  link: number;
  joint: number;
  effector: number;
  goal: number;
  ellipsoid: number;
  highlight: number;
  /** The compare (ghost) arm; the highlight colour when not given. */
  ghost?: number;
  /** The step dX and the dΘ arcs; the highlight colour when not given. */
  step?: number;
  /** Line and tube thickness factor. */
  thickness: number;
}

export const DARK_THEME: Theme = {
  background: 0x15181d,
  grid: 0x3a404a,
  link: OKABE_ITO.skyBlue,
  joint: OKABE_ITO.orange,
  effector: OKABE_ITO.yellow,
  goal: OKABE_ITO.vermillion,
  ellipsoid: OKABE_ITO.green,
  highlight: OKABE_ITO.purple,
  thickness: 1,
};

export const PROJECTOR_THEME: Theme = {
  background: 0xffffff,
  grid: 0xb0b0b0,
  link: OKABE_ITO.blue,
  joint: OKABE_ITO.orange,
  effector: OKABE_ITO.black,
  goal: OKABE_ITO.vermillion,
  ellipsoid: OKABE_ITO.green,
  highlight: OKABE_ITO.purple,
  thickness: 1.8,
};

/** The lesson pages: a light page, so the figures use a light stage. */
export const LESSON_THEME: Theme = {
  ...PROJECTOR_THEME,
  background: 0xf7f7f4,
  grid: 0xc9c9c4,
  // a neutral arm, so that the coloured overlays (u_j, v_j, the ellipse, dX) stand out
  link: 0x6b7078,
  // dX = G − E in the goal's colour; the pseudoinverse's ghost in the plots' pinv colour
  step: OKABE_ITO.vermillion,
  ghost: OKABE_ITO.orange,
  thickness: 2,
};

/**
 * Colours the lessons share between the scene, the formulas (\htmlClass{ik-…}) and the plots,
 * so that u_j in an equation has the colour of the u_j arrows.
 */
export const LESSON_COLORS = {
  u: OKABE_ITO.blue,
  v: OKABE_ITO.purple,
  goal: LESSON_THEME.goal,
  effector: LESSON_THEME.effector,
  link: LESSON_THEME.link,
  joint: LESSON_THEME.joint,
  ellipsoid: LESSON_THEME.ellipsoid,
  dx: OKABE_ITO.vermillion,
  dtheta: OKABE_ITO.vermillion,
  pinv: OKABE_ITO.orange,
  dls: OKABE_ITO.blue,
  /** Local frame axes x, y, z. */
  axisX: OKABE_ITO.vermillion,
  axisY: OKABE_ITO.green,
  axisZ: OKABE_ITO.blue,
} as const;

export function cssColor(c: number): string {
  return `#${c.toString(16).padStart(6, '0')}`;
}
