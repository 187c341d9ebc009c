// The 3D view: link capsules, flange, path, obstacles and the closest pair.
// Z is up (the robot's base frame).

import {
  AmbientLight, ArrowHelper, AxesHelper, BoxGeometry, BufferGeometry, CapsuleGeometry, CatmullRomCurve3, Color,
  CylinderGeometry,
  DirectionalLight, Euler, GridHelper, Group, Line, LineBasicMaterial, Mesh, MeshStandardMaterial,
  Object3D, PerspectiveCamera, Points, PointsMaterial, Quaternion, Scene, SphereGeometry, TubeGeometry, Vector3,
  WebGLRenderer, Float32BufferAttribute,
} from "three";
import { ConvexGeometry } from "three/examples/jsm/geometries/ConvexGeometry.js";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import type { Obstacle, Sample, V3 } from "./api";

const UP = new Vector3(0, 1, 0);
const LINK = 0x8aa2c8, LINK_HOT = 0xff8c1a, OBST = 0x3fa34d, OBST_HOT = 0xd4472c;

/// Put a Y-aligned object between a and b.
function alongSegment(o: Object3D, a: Vector3, b: Vector3): void {
  o.position.copy(a).add(b).multiplyScalar(0.5);
  const d = new Vector3().subVectors(b, a);
  if (d.lengthSq() > 1e-16) o.quaternion.setFromUnitVectors(UP, d.normalize());
}

const vec = (v: V3 | number[], o = 0) => new Vector3(v[o], v[o + 1], v[o + 2]);

export class View {
  readonly renderer: WebGLRenderer;
  private scene = new Scene();
  private camera: PerspectiveCamera;
  private controls: OrbitControls;
  private links: Mesh[] = [];
  private linkNames: string[] = [];
  private obstacles: { mesh: Object3D; base: Vector3; name: string }[] = [];
  private dynamic = new Group();
  private flange: Mesh;
  private desired: Mesh;
  private witness: Group;
  private witnessLine: Line;
  private witnessA: Mesh;
  private witnessB: Mesh;
  private normal: ArrowHelper;
  /// The tool frame (x red, y green, z blue) at the tool point, for samples with a rotation.
  private toolAxes: AxesHelper;

  constructor(private host: HTMLElement) {
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    host.appendChild(this.renderer.domElement);
    this.scene.background = new Color(0xf4f5f7);
    this.camera = new PerspectiveCamera(40, 1, 0.01, 20);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(1.75, -0.95, 0.95);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0.3, 0, 0.3);
    this.controls.update();
    this.scene.add(new AmbientLight(0xffffff, 1.2));
    const sun = new DirectionalLight(0xffffff, 2.0);
    sun.position.set(1, -1.5, 2.5);
    this.scene.add(sun);
    const grid = new GridHelper(2, 20, 0x999999, 0xdddddd);
    grid.rotation.x = Math.PI / 2;
    this.scene.add(grid);
    this.scene.add(this.dynamic);
    this.scene.add(new AxesHelper(0.15));
    // Markers drawn over everything, so that they show through the links.
    const ball = (r: number, c: number) =>
      new Mesh(new SphereGeometry(r, 16, 12), new MeshStandardMaterial({ color: c, depthTest: false }));
    this.flange = ball(0.014, 0x1f4fd1);
    this.desired = ball(0.007, 0x111111);
    this.witnessA = ball(0.009, 0xd00000);
    this.witnessB = ball(0.009, 0xd00000);
    this.witnessLine = new Line(new BufferGeometry().setFromPoints([new Vector3(), new Vector3()]),
      new LineBasicMaterial({ color: 0xd00000, depthTest: false }));
    this.normal = new ArrowHelper(new Vector3(1, 0, 0), new Vector3(), 0.12, 0xd00000, 0.03, 0.018);
    this.normal.traverse((o) => {
      const m = (o as Mesh).material as MeshStandardMaterial | undefined;
      if (m) m.depthTest = false;
    });
    this.witness = new Group();
    this.witness.add(this.witnessA, this.witnessB, this.witnessLine, this.normal);
    for (const o of [this.flange, this.desired, this.witness]) o.traverse((c) => (c.renderOrder = 10));
    this.toolAxes = new AxesHelper(0.08);
    (this.toolAxes.material as LineBasicMaterial).depthTest = false;
    this.toolAxes.renderOrder = 10;
    this.toolAxes.visible = false;
    this.scene.add(this.flange, this.desired, this.witness, this.toolAxes);
    new ResizeObserver(() => this.resize()).observe(host);
    this.resize();
  }

  private resize(): void {
    const w = this.host.clientWidth || 600, h = this.host.clientHeight || 400;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  /// New plan: rebuild the links, obstacles and path.
  /// `linkRadius`: one radius for every link, or one per link [m].
  setPlan(samples: Sample[], links: string[], linkRadius: number | number[], obstacles: Obstacle[]): void {
    for (const o of this.dynamic.children.slice()) this.dynamic.remove(o);
    this.links = [];
    this.linkNames = links;
    this.obstacles = [];
    const s0 = samples[0];
    s0.segments.forEach((seg, i) => {
      const len = vec(seg, 0).distanceTo(vec(seg, 3));
      // Every other link drawn 1.5 % thinner (above the 32-gon's 0.5 % sag):
      // no z-fighting where equal capsules overlap at a joint.
      const r = (Array.isArray(linkRadius) ? linkRadius[i] ?? 0.05 : linkRadius) * (i % 2 ? 0.985 : 1);
      const geo = len > 1e-6 ? new CapsuleGeometry(r, len, 8, 32) : new SphereGeometry(r, 32, 16);
      const m = new Mesh(geo, new MeshStandardMaterial({ color: LINK, roughness: 0.6 }));
      this.links.push(m);
      this.dynamic.add(m);
    });
    for (const o of obstacles) {
      const mesh = obstacleMesh(o);
      if (!mesh) continue;
      this.obstacles.push({ mesh, base: mesh.position.clone(), name: o.name ?? "" });
      this.dynamic.add(mesh);
    }
    const line = (pts: Vector3[], color: number) =>
      new Line(new BufferGeometry().setFromPoints(pts), new LineBasicMaterial({ color }));
    // The path as a thin tube (WebGL lines are 1 px), the flange's trace as a line.
    // (A planned motion has no path to follow: no tube.)
    const path = samples
      .filter((s) => s.p_desired !== undefined)
      .map((s) => vec(s.p_desired!))
      .filter((p, i, a) => i === 0 || p.distanceTo(a[i - 1]) > 1e-4);
    if (path.length > 1) {
      const curve = new CatmullRomCurve3(path, false, "catmullrom", 0);
      this.dynamic.add(new Mesh(new TubeGeometry(curve, Math.min(400, 4 * path.length), 0.003, 6),
        new MeshStandardMaterial({ color: 0x111111 })));
    }
    this.dynamic.add(line(samples.map((s) => vec(s.p)), 0x1f4fd1));
  }

  /// Pose at one sample.
  show(s: Sample): void {
    s.segments.forEach((seg, i) => {
      const m = this.links[i];
      if (!m) return;
      alongSegment(m, vec(seg, 0), vec(seg, 3));
      const hot = s.closest !== null && this.linkNames[i] === s.closest.link;
      (m.material as MeshStandardMaterial).color.setHex(hot ? LINK_HOT : LINK);
    });
    this.obstacles.forEach((o, i) => {
      const off = s.obstacle_offsets?.[i];
      o.mesh.position.copy(o.base);
      if (off) o.mesh.position.add(vec(off));
      const hot = s.closest !== null && o.name === s.closest.obstacle;
      ((o.mesh as Mesh).material as MeshStandardMaterial).color.setHex(hot ? OBST_HOT : OBST);
    });
    this.flange.position.copy(vec(s.p));
    this.desired.visible = s.p_desired !== undefined;
    if (s.p_desired) this.desired.position.copy(vec(s.p_desired));
    this.showTool(s);
    const cp = s.closest_points;
    this.witness.visible = cp !== null;
    if (cp) {
      const a = vec(cp.point_on_link), b = vec(cp.point_on_obstacle);
      this.witnessA.position.copy(a);
      this.witnessB.position.copy(b);
      this.witnessLine.geometry.setFromPoints([a, b]);
      this.normal.position.copy(b);
      this.normal.setDirection(vec(cp.normal));
    }
  }

  /// The tool axes at the sample's tool pose (hidden without a rotation); the
  /// page's data-tool-axes says which, and data-tool-z the tool z axis (world).
  private showTool(s: Sample): void {
    const r = s.rotation;
    this.toolAxes.visible = !!r;
    document.body.dataset.toolAxes = r ? "shown" : "hidden";
    if (!r) {
      delete document.body.dataset.toolZ;
      return;
    }
    this.toolAxes.position.copy(vec(s.p));
    this.toolAxes.quaternion.set(r[0], r[1], r[2], r[3]).normalize();
    const z = new Vector3(0, 0, 1).applyQuaternion(this.toolAxes.quaternion);
    document.body.dataset.toolZ = [z.x, z.y, z.z].map((c) => c.toFixed(4)).join(",");
  }

  render(): void {
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }
}

/// The obstacle's rotation: its quaternion, else its rpy (URDF order), else identity.
function pose(o: Obstacle): Quaternion {
  if (o.orientation) {
    const [x, y, z, w] = o.orientation;
    return new Quaternion(x, y, z, w).normalize();
  }
  const r = o.rpy ?? [0, 0, 0];
  return new Quaternion().setFromEuler(new Euler(r[0], r[1], r[2], "ZYX"));
}

/// True when the browser can draw WebGL (else the viewer says so in place of the 3D view).
export function webglAvailable(): boolean {
  try {
    const c = document.createElement("canvas");
    return !!(c.getContext("webgl2") || c.getContext("webgl"));
  } catch {
    return false;
  }
}

function obstacleMesh(o: Obstacle): Object3D | null {
  const mat = new MeshStandardMaterial({ color: OBST, transparent: true, opacity: 0.55, roughness: 0.5 });
  let mesh: Object3D;
  switch (o.shape) {
    case "cylinder": {
      mesh = new Mesh(new CylinderGeometry(o.radius, o.radius, o.height, 32), mat);
      mesh.position.copy(vec(o.center!));
      // The axis is given in the cylinder's frame; the orientation turns it.
      const axis = vec(o.axis ?? [0, 0, 1]).normalize().applyQuaternion(pose(o));
      mesh.quaternion.setFromUnitVectors(UP, axis);
      break;
    }
    case "sphere":
      mesh = new Mesh(new SphereGeometry(o.radius, 24, 16), mat);
      mesh.position.copy(vec(o.center!));
      break;
    case "capsule": {
      const q = pose(o), c = vec(o.center ?? [0, 0, 0]);
      const a = vec(o.from!).applyQuaternion(q).add(c), b = vec(o.to!).applyQuaternion(q).add(c);
      mesh = new Mesh(new CapsuleGeometry(o.radius, a.distanceTo(b), 6, 24), mat);
      alongSegment(mesh, a, b);
      break;
    }
    case "box": {
      const h = o.half_extents!;
      mesh = new Mesh(new BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2]), mat);
      mesh.position.copy(vec(o.center!));
      mesh.quaternion.copy(pose(o));
      break;
    }
    case "mesh": {
      if (!o.vertices || !o.triangles) return null; // a file: drawn by the server only
      const g = new BufferGeometry();
      const s = o.scale ?? 1;
      g.setAttribute("position", new Float32BufferAttribute(o.vertices.flat().map((x) => x * s), 3));
      g.setIndex(o.triangles.flat());
      g.computeVertexNormals();
      mat.side = 2; // DoubleSide: open meshes are surfaces
      mesh = new Mesh(g, mat);
      mesh.position.copy(vec(o.center ?? [0, 0, 0]));
      mesh.quaternion.copy(pose(o));
      break;
    }
    case "convex_hull": {
      if (!o.points || o.points.length < 4) return null;
      mesh = new Mesh(new ConvexGeometry(o.points.map((p) => vec(p))), mat);
      mesh.position.copy(vec(o.center ?? [0, 0, 0]));
      mesh.quaternion.copy(pose(o));
      break;
    }
    case "point_cloud": {
      if (!o.points) return null;
      const g = new BufferGeometry();
      g.setAttribute("position", new Float32BufferAttribute(o.points.flat(), 3));
      mesh = new Points(g, new PointsMaterial({ color: OBST, size: 2 * (o.radius ?? 0.005), sizeAttenuation: true }));
      break;
    }
    default:
      return null;
  }
  return mesh;
}
