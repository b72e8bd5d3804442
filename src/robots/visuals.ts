/**
 * A URDF robot's visual model: each link's <visual> elements (their origin, geometry and colour),
 * the frame of the chain each link rides on, and where a mesh's file is. Pure TypeScript, no DOM
 * and no three.js (the scene's part is src/scene/robotVisuals.ts, loaded on demand).
 *
 * Where a visual is: a point p of the visual's geometry is, in world coordinates,
 *   p_world = T_frame · A_link · V · p,
 * T_frame the chain frame the link rides on (T_j of joint j, whose child link it is or hangs below
 * through fixed joints; the base M_0 for the root link), A_link the product of the joint origins
 * from that frame's link down to this link (fixed joints, and movable joints off the chain's path
 * at θ = 0: a gripper's fingers when the tip is the hand), and V = Trans(xyz)·RPY(rpy) the
 * visual's <origin>. Links that are not below the chain's root are not drawn.
 *
 * Mesh files: a filename is resolved against the URDF's address (a relative path, or an absolute
 * URL as given); `package://pkg/path` names a ROS package that a page cannot look up, so its path
 * is matched by its tail: against the files at hand (a dropped folder: the file whose path ends
 * with the most of the path's last segments; so is a relative path not found where it points,
 * for files chosen without their folders), or, for a URDF read from an address, as the
 * candidates <dir>/tail and <dir>/../tail for each tail of the path, longest first (the URDF in
 * the package's root or in its urdf/ folder).
 */
import type { Vec3 } from '../solver/index.ts';
import type { XmlElement } from './xml.ts';
import { composeOrigins, pathToTip, robotElement, URDFError, type URDFRobot } from './urdf.ts';

/** A <geometry>: a mesh file (with its scale), or one of URDF's three primitives (metres). */
export type URDFGeometry =
  | { readonly kind: 'mesh'; readonly filename: string; readonly scale: Vec3 }
  | { readonly kind: 'box'; readonly size: Vec3 }
  | { readonly kind: 'cylinder'; readonly radius: number; readonly length: number }
  | { readonly kind: 'sphere'; readonly radius: number };

/** One <visual> of a link. */
export interface URDFVisual {
  readonly link: string;
  /** V, the visual's origin in its link's frame. */
  readonly origin: { readonly xyz: Vec3; readonly rpy: Vec3 };
  readonly geometry: URDFGeometry;
  /** The material's rgba (its own <color>, or the robot's <material> of that name), else null. */
  readonly color: readonly [number, number, number, number] | null;
  readonly line: number;
}

/** A decimal number as XML Schema's double writes it. */
const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

function where(el: XmlElement, link: string): string {
  return `<link name=${JSON.stringify(link)}>: <${el.name}>`;
}

/** `count` finite numbers from attribute `attr` of `el` (`fallback` when absent; required when null). */
function nums(
  el: XmlElement,
  link: string,
  attr: string,
  count: number,
  fallback: number[] | null,
  positive = false,
): number[] {
  const raw = el.attributes[attr];
  if (raw === undefined) {
    if (fallback) return fallback;
    throw new URDFError(el.line, where(el, link), `has no ${attr} attribute`);
  }
  const parts = raw.trim().split(/\s+/).filter(Boolean);
  const want = `${count === 1 ? 'a' : count} ${positive ? 'positive' : 'finite'} number${count === 1 ? '' : 's'}`;
  const bad = parts.find((p) => !NUMBER.test(p) || !(positive ? Number(p) > 0 : true));
  if (parts.length !== count || bad !== undefined)
    throw new URDFError(el.line, where(el, link), `${attr}=${JSON.stringify(raw)} must be ${want}`);
  return parts.map(Number);
}

function only(el: XmlElement, name: string, link: string): XmlElement | null {
  const list = el.children.filter((c) => c.name === name);
  if (list.length > 1)
    throw new URDFError(
      list[1].line,
      where(el, link),
      `has a second <${name}> (the first is on line ${list[0].line})`,
    );
  return list[0] ?? null;
}

function readGeometry(visual: XmlElement, link: string): URDFGeometry {
  const g = only(visual, 'geometry', link);
  if (!g) throw new URDFError(visual.line, where(visual, link), 'has no <geometry>');
  const shapes = g.children.filter((c) => ['mesh', 'box', 'cylinder', 'sphere'].includes(c.name));
  if (shapes.length !== 1)
    throw new URDFError(
      g.line,
      where(g, link),
      shapes.length === 0
        ? `holds none of <mesh>, <box>, <cylinder>, <sphere>${g.children[0] ? ` (it holds <${g.children[0].name}>)` : ''}`
        : `holds ${shapes.length} shapes (${shapes.map((s) => `<${s.name}>`).join(', ')}); a geometry is one`,
    );
  const s = shapes[0];
  switch (s.name) {
    case 'mesh': {
      const filename = s.attributes.filename;
      if (filename === undefined || filename.trim() === '')
        throw new URDFError(s.line, where(s, link), 'has no filename attribute');
      return {
        kind: 'mesh',
        filename: filename.trim(),
        scale: nums(s, link, 'scale', 3, [1, 1, 1]) as Vec3,
      };
    }
    case 'box':
      return { kind: 'box', size: nums(s, link, 'size', 3, null, true) as Vec3 };
    case 'cylinder':
      return {
        kind: 'cylinder',
        radius: nums(s, link, 'radius', 1, null, true)[0],
        length: nums(s, link, 'length', 1, null, true)[0],
      };
    default:
      return { kind: 'sphere', radius: nums(s, link, 'radius', 1, null, true)[0] };
  }
}

type RGBA = readonly [number, number, number, number];

function colorOf(material: XmlElement, link: string): RGBA | null {
  const c = only(material, 'color', link);
  if (!c) return null;
  const v = nums(c, link, 'rgba', 4, null);
  if (v.some((x) => x < 0 || x > 1))
    throw new URDFError(
      c.line,
      where(c, link),
      `rgba=${JSON.stringify(c.attributes.rgba)} must be four numbers from 0 to 1`,
    );
  return v as unknown as RGBA;
}

/** Every link's visuals, in document order. Throws URDFError naming the element and its line. */
export function readVisuals(text: string): URDFVisual[] {
  const doc = robotElement(text);
  // the robot's named materials, which a visual's <material name="…"/> may refer to
  const named = new Map<string, RGBA | null>();
  for (const m of doc.children)
    if (m.name === 'material' && m.attributes.name !== undefined)
      named.set(m.attributes.name, colorOf(m, '(robot)'));
  const out: URDFVisual[] = [];
  for (const l of doc.children) {
    if (l.name !== 'link') continue;
    const link = l.attributes.name ?? '';
    for (const v of l.children) {
      if (v.name !== 'visual') continue;
      const o = only(v, 'origin', link);
      const m = only(v, 'material', link);
      let color: RGBA | null = null;
      if (m) color = colorOf(m, link) ?? named.get(m.attributes.name ?? '') ?? null;
      out.push(
        Object.freeze({
          link,
          origin: {
            xyz: (o ? nums(o, link, 'xyz', 3, [0, 0, 0]) : [0, 0, 0]) as Vec3,
            rpy: (o ? nums(o, link, 'rpy', 3, [0, 0, 0]) : [0, 0, 0]) as Vec3,
          },
          geometry: readGeometry(v, link),
          color,
          line: v.line,
        }),
      );
    }
  }
  return out;
}

/** Where a link is drawn: on chain frame `frame` (−1: the base M_0), then A_link (column-major 4×4). */
export interface LinkAttachment {
  readonly link: string;
  readonly frame: number;
  readonly offset: Float64Array;
}

/**
 * The frame each link below `root` rides on, for a chain whose joints are `jointNames` (the URDF
 * joints the chain was built from, in its order, mimic joints included: chain.frameNames), and A_link (see the module's
 * comment). Links not below the root are left out.
 */
export function linkAttachments(
  robot: URDFRobot,
  jointNames: readonly string[],
  root: string = robot.root,
): LinkAttachment[] {
  const index = new Map(jointNames.map((n, k) => [n, k]));
  const out: LinkAttachment[] = [];
  for (const l of robot.links) {
    const path = l.name === root ? [] : pathToTip(robot, root, l.name);
    if (l.name !== root && path.length === 0) continue;
    // the last chain joint on the path is the frame; the joints after it make A_link
    let k = path.length - 1;
    while (k >= 0 && !index.has(path[k].name)) k--;
    const offset = composeOrigins(path.slice(k + 1).map((j) => j.origin));
    out.push({ link: l.name, frame: k >= 0 ? index.get(path[k].name)! : -1, offset });
  }
  return out;
}

/** A mesh's file: the addresses to try in order, or the path of a file at hand, or why not. */
export type MeshSource =
  | { readonly kind: 'url'; readonly urls: readonly string[] }
  | { readonly kind: 'file'; readonly path: string }
  | { readonly kind: 'missing'; readonly reason: string };

/** The extensions the scene reads, lower case, with the loader each goes to. */
export const MESH_FORMATS = ['stl', 'dae', 'gltf', 'glb', 'obj'] as const;
export type MeshFormat = (typeof MESH_FORMATS)[number];

/** A filename's mesh format, or null when the scene reads no such files. */
export function meshFormat(filename: string): MeshFormat | null {
  const m = /\.([A-Za-z0-9]+)(?:[?#].*)?$/.exec(filename);
  const ext = m ? m[1].toLowerCase() : '';
  return (MESH_FORMATS as readonly string[]).includes(ext) ? (ext as MeshFormat) : null;
}

const PACKAGE = /^package:\/\/([^/]+)\/(.+)$/;

/** A path's segments, with ./ dropped and ../ applied (a segment past the top is kept as ..). */
function segments(path: string): string[] {
  const out: string[] = [];
  for (const s of path.replace(/\\/g, '/').split('/')) {
    if (s === '' || s === '.') continue;
    if (s === '..' && out.length > 0 && out[out.length - 1] !== '..') out.pop();
    else out.push(s);
  }
  return out;
}

/**
 * Where the mesh `filename` of a URDF is. `urdf` is the URDF's address (a URL, for a file read
 * from one) or its path among `files` (a dropped folder or a file opened alone: the paths of the
 * files at hand, `/`-separated, from the same top as `urdf`). See the module's comment.
 */
export function resolveMesh(
  filename: string,
  urdf: { address: string } | { path: string; files: readonly string[] },
): MeshSource {
  const pkg = PACKAGE.exec(filename);
  if ('address' in urdf) {
    if (pkg) {
      const tail = segments(pkg[2]);
      const urls: string[] = [];
      for (let k = 0; k < tail.length; k++) {
        const rest = tail.slice(k).join('/');
        for (const prefix of ['', '../']) {
          const u = new URL(prefix + rest, urdf.address).href;
          if (!urls.includes(u)) urls.push(u);
        }
      }
      return { kind: 'url', urls };
    }
    if (/^file:/i.test(filename))
      return {
        kind: 'missing',
        reason: `${filename} is on the computer the URDF was written on (a file: address); open the URDF and its meshes as a folder`,
      };
    return { kind: 'url', urls: [new URL(filename, urdf.address).href] };
  }
  const files = urdf.files.map((f) => segments(f).join('/'));
  const dir = segments(urdf.path).slice(0, -1);
  const absolute = !!pkg || /^(?:file:\/\/)?\//i.test(filename);
  if (!absolute && /^[a-z][a-z0-9+.-]*:/i.test(filename)) return { kind: 'url', urls: [filename] };
  const path = absolute ? '' : segments([...dir, filename].join('/')).join('/');
  if (files.includes(path)) return { kind: 'file', path };
  // a package path, an absolute one, or a relative one not there (files chosen without their
  // folders): the file at hand whose path ends with most of its segments
  const want = absolute
    ? segments(pkg ? `${pkg[1]}/${pkg[2]}` : filename.replace(/^file:\/\//i, ''))
    : segments(filename);
  let best = '',
    bestCount = 0;
  for (const f of files) {
    const have = f.split('/');
    let c = 0;
    while (
      c < want.length &&
      c < have.length &&
      want[want.length - 1 - c] === have[have.length - 1 - c]
    )
      c++;
    if (c > bestCount) [best, bestCount] = [f, c];
  }
  if (bestCount > 0) return { kind: 'file', path: best };
  return {
    kind: 'missing',
    reason: `no file ${absolute ? want[want.length - 1] : path} among the files opened with the URDF`,
  };
}
