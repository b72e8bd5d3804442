/**
 * A URDF robot's visual model in the scene (loaded with the URDF reader, on demand): each link's
 * visuals (meshes, boxes, cylinders, spheres) on the chain frame it rides on, moved with the arm,
 * or, when a mesh is missing or fails to load, the links as capsules between the joint origins.
 *
 * A visual's world pose is T_frame · A_link · V (src/robots/visuals.ts): the group of each link
 * gets the matrix T_frame · A_link every frame, its visuals V (and the mesh's scale) once.
 * URDF is Z-up, as the scene is (the camera's up is +z): a URDF's coordinates are drawn as they
 * are. Mesh files: STL and OBJ coordinates are the link's;
 * glTF is Y-up by its specification, turned to Z-up by +90° about x (as Drake does). The files
 * are read by meshFormats.ts (STL, OBJ, glTF, COLLADA, whose up axis is applied; why not three's
 * loaders is said there).
 */
import {
  Color,
  Group,
  Matrix4,
  Mesh,
  MeshStandardMaterial,
  type Object3D,
  BoxGeometry,
  CylinderGeometry,
  SphereGeometry,
  Quaternion,
  Vector3,
  type BufferGeometry,
  type Material,
} from 'three';
import { type LinkAttachment, type MeshFormat, type URDFVisual } from '../robots/index.ts';
import type { Chain } from '../solver/index.ts';
import { drawnScale } from './pixels.ts';
import { DEFAULT_MESH_COLOR, type FetchBytes, loadMesh } from './meshFormats.ts';

/** Where to fetch one mesh: the addresses to try in order (a dropped file's is mapped to it). */
export interface MeshRequest {
  readonly filename: string;
  readonly urls: readonly string[];
  readonly format: MeshFormat;
}

/** A mesh file read into an object; `fetchBytes` fetches it and its resources (a .gltf's buffers). */
export type MeshLoader = (
  url: string,
  format: MeshFormat,
  fetchBytes: FetchBytes,
) => Promise<Object3D>;

/** glTF's Y-up turned into URDF's Z-up: +90° about x. */
const Y_UP_TO_Z_UP = /*@__PURE__*/ new Matrix4().makeRotationX(Math.PI / 2);
/** The capsules' radius, times the chain's drawn scale (drawnScale: about its reach). */
export const CAPSULE_RADIUS = 0.045;

/** The default loader (meshFormats.ts), glTF turned to Z-up. */
export const defaultMeshLoader: MeshLoader = async (url, format, fetchBytes) => {
  const obj = await loadMesh(url, format, fetchBytes);
  if (format !== 'gltf' && format !== 'glb') return obj;
  const g = new Group();
  g.add(obj);
  g.applyMatrix4(Y_UP_TO_Z_UP);
  return g;
};

/** Fetch a file's bytes, an HTTP error refused with its status. */
export const fetchBytes: FetchBytes = async (url) => {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: ${r.status} ${r.statusText}`);
  return r.arrayBuffer();
};

/** How the robot's visuals came out: meshes drawn, or capsules and why. */
export interface VisualsOutcome {
  readonly meshes: number;
  readonly primitives: number;
  /** Mesh files not drawn, each with its reason. */
  readonly failed: readonly { filename: string; reason: string }[];
  readonly capsules: boolean;
}

const _m = /*@__PURE__*/ new Matrix4();
const _a = /*@__PURE__*/ new Vector3();
const _b = /*@__PURE__*/ new Vector3();
const _d = /*@__PURE__*/ new Vector3();
const _s = /*@__PURE__*/ new Vector3();
const _q = /*@__PURE__*/ new Quaternion();
const UP = /*@__PURE__*/ new Vector3(0, 1, 0);

/**
 * The visuals of one chain. `resolve` says where a visual's mesh is (or why it cannot be
 * found); `manager` maps the addresses of a dropped folder's files. `ready` settles once every
 * mesh loaded or failed; `onChange` is called when something new is to be drawn.
 */
export class RobotVisuals {
  readonly object = new Group();
  /** The arm's tubes stay while the meshes load; then the meshes (or the capsules) draw the links. */
  hidesLinks = false;
  readonly ready: Promise<VisualsOutcome>;
  private readonly links: { group: Group; frame: number; offset: Matrix4 }[] = [];
  private readonly meshGroup = new Group();
  private readonly capsuleGroup = new Group();
  private readonly capsules: { mesh: Mesh; from: number; to: number }[] = [];
  private readonly balls: { mesh: Mesh; frame: number }[] = [];
  private readonly disposables: (BufferGeometry | Material)[] = [];

  constructor(
    readonly chain: Chain,
    visuals: readonly URDFVisual[],
    attachments: readonly LinkAttachment[],
    resolve: (v: URDFVisual) => MeshRequest | { reason: string },
    onChange: () => void,
    loader: MeshLoader = defaultMeshLoader,
    fetcher: FetchBytes = fetchBytes,
  ) {
    this.object.name = 'URDF visuals';
    this.object.add(this.meshGroup, this.capsuleGroup);
    this.buildCapsules();
    this.capsuleGroup.visible = false;
    // nothing of the meshes shows before all of them are in (a half-drawn arm would mislead)
    this.meshGroup.visible = false;
    const byLink = new Map<string, Group>();
    for (const a of attachments) {
      const group = new Group();
      group.name = a.link;
      group.matrixAutoUpdate = false;
      this.meshGroup.add(group);
      this.links.push({ group, frame: a.frame, offset: new Matrix4().fromArray(a.offset) });
      byLink.set(a.link, group);
    }
    const failed: { filename: string; reason: string }[] = [];
    const loads: Promise<void>[] = [];
    const cache = new Map<string, Promise<Object3D>>();
    let meshes = 0,
      primitives = 0;
    for (const v of visuals) {
      const group = byLink.get(v.link);
      if (!group) continue;
      const holder = new Group();
      holder.position.set(...v.origin.xyz);
      // URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll), three's Euler order 'ZYX'
      holder.rotation.set(v.origin.rpy[0], v.origin.rpy[1], v.origin.rpy[2], 'ZYX');
      group.add(holder);
      const g = v.geometry;
      if (g.kind !== 'mesh') {
        holder.add(this.primitive(v));
        primitives++;
        continue;
      }
      holder.scale.set(...g.scale);
      const where = resolve(v);
      if ('reason' in where) {
        failed.push({ filename: g.filename, reason: where.reason });
        continue;
      }
      loads.push(
        this.loadFirst(where, loader, fetcher, cache).then(
          (obj) => {
            if (
              v.color &&
              where.format !== 'gltf' &&
              where.format !== 'glb' &&
              where.format !== 'dae'
            )
              this.paint(obj, v.color);
            holder.add(obj);
            meshes++;
            onChange();
          },
          (e: unknown) => {
            failed.push({
              filename: g.filename,
              reason: e instanceof Error ? e.message : String(e),
            });
          },
        ),
      );
    }
    this.ready = Promise.all(loads).then(() => {
      const capsules = failed.length > 0 || meshes + primitives === 0;
      this.capsuleGroup.visible = capsules;
      this.meshGroup.visible = !capsules;
      this.hidesLinks = true;
      onChange();
      return { meshes, primitives, failed, capsules };
    });
  }

  /** The first of the request's addresses that loads (the same address once for every link). */
  private async loadFirst(
    r: MeshRequest,
    loader: MeshLoader,
    fetcher: FetchBytes,
    cache: Map<string, Promise<Object3D>>,
  ): Promise<Object3D> {
    let last: unknown = new Error('no address to try');
    for (const url of r.urls) {
      let p = cache.get(url);
      if (!p) cache.set(url, (p = loader(url, r.format, fetcher)));
      try {
        return (await p).clone();
      } catch (e) {
        last = e;
      }
    }
    const why = last instanceof Error ? last.message : String(last);
    throw new Error(r.urls.length > 1 ? `none of ${r.urls.length} addresses loaded (${why})` : why);
  }

  private material(color: readonly number[] | null): MeshStandardMaterial {
    const m = new MeshStandardMaterial({
      color: color ? new Color(color[0], color[1], color[2]) : DEFAULT_MESH_COLOR,
      roughness: 0.6,
      transparent: !!color && color[3] < 1,
      opacity: color ? color[3] : 1,
    });
    this.disposables.push(m);
    return m;
  }

  /** A box, cylinder (along z, as URDF's) or sphere. */
  private primitive(v: URDFVisual): Mesh {
    const g = v.geometry;
    let geo: BufferGeometry;
    if (g.kind === 'box') geo = new BoxGeometry(...g.size);
    else if (g.kind === 'sphere') geo = new SphereGeometry(g.radius, 24, 16);
    else if (g.kind === 'cylinder')
      geo = new CylinderGeometry(g.radius, g.radius, g.length, 24).rotateX(Math.PI / 2);
    else throw new Error('a mesh is not a primitive');
    this.disposables.push(geo);
    return new Mesh(geo, this.material(v.color));
  }

  /** The URDF's colour on a mesh file without materials of its own (STL, OBJ). */
  private paint(obj: Object3D, color: readonly number[]): void {
    const m = this.material(color);
    obj.traverse((o) => {
      if ((o as Mesh).isMesh) (o as Mesh).material = m;
    });
  }

  /**
   * A capsule from each joint's parent (or the base) to the joint, and from each effector's joint
   * to it: a cylinder of unit height stretched to the distance each frame (a prismatic joint
   * changes it), with a sphere of the same radius at every joint origin and effector.
   */
  private buildCapsules(): void {
    const c = this.chain,
      r = CAPSULE_RADIUS * drawnScale(c);
    const mat = this.material(null);
    const tube = new CylinderGeometry(r, r, 1, 16, 1, true);
    const ball = new SphereGeometry(r, 16, 12);
    this.disposables.push(tube, ball);
    const pairs: [number, number][] = [];
    for (let j = 0; j < c.jointCount; j++) pairs.push([c.parents[j], j]);
    for (let e = 0; e < c.effectors.count; e++)
      pairs.push([c.effectors.parents[e], c.jointCount + e]);
    for (const [from, to] of pairs) {
      const mesh = new Mesh(tube, mat);
      mesh.matrixAutoUpdate = false;
      this.capsuleGroup.add(mesh);
      this.capsules.push({ mesh, from, to });
    }
    for (let f = -1; f < c.frameCount; f++) {
      const mesh = new Mesh(ball, mat);
      mesh.matrixAutoUpdate = false;
      this.capsuleGroup.add(mesh);
      this.balls.push({ mesh, frame: f });
    }
  }

  /** Place every link's visuals, and the capsules, at the arm's frames (T_1 … T_n, then E). */
  update(frames: Float64Array): void {
    const base = this.chain.base;
    for (const l of this.links) {
      if (l.frame < 0) _m.fromArray(base);
      else _m.fromArray(frames, 16 * l.frame);
      l.group.matrix.multiplyMatrices(_m, l.offset);
    }
    if (!this.capsuleGroup.visible) return;
    const at = (out: Vector3, f: number) =>
      f < 0 ? out.set(base[12], base[13], base[14]) : out.fromArray(frames, 16 * f + 12);
    for (const c of this.capsules) {
      at(_a, c.from);
      at(_b, c.to);
      _d.subVectors(_b, _a);
      const len = _d.length();
      // the unit cylinder's axis (y) along P_to − P_from, its height the distance
      _q.setFromUnitVectors(UP, len > 0 ? _d.divideScalar(len) : UP);
      c.mesh.matrix.compose(_a.add(_b).multiplyScalar(0.5), _q, _s.set(1, Math.max(len, 1e-9), 1));
      c.mesh.visible = len > 0;
    }
    for (const b of this.balls) b.mesh.matrix.makeTranslation(at(_a, b.frame));
  }

  dispose(): void {
    for (const d of this.disposables) d.dispose();
    this.object.traverse((o) => {
      const m = o as Mesh;
      if (m.isMesh) m.geometry.dispose();
    });
  }
}
