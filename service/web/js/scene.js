// The 3-D view: the map's occupied voxels (one InstancedMesh, coloured by height), the planned
// path of every leg (the current one lit), the flown path growing, the points the vehicle
// reached, the vehicle's pose (along the current leg by mission time while it flies); orbit
// controls; follows the vehicle on request. Drawn on demand, not every frame (software WebGL is
// slow).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

export class SceneView {
  constructor(canvas, info) {
    this.canvas = canvas;
    this.info = info;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(1);
    this.renderer.localClippingEnabled = true;
    this.ceiling = new THREE.Plane(new THREE.Vector3(0, 0, -1), Infinity);
    this.z_range = [0, 0];
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x10161a);
    this.camera = new THREE.PerspectiveCamera(50, 1, 0.1, 5000);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(-20, -20, 20);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.addEventListener('change', () => this.draw());
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.2);
    sun.position.set(0.4, 0.3, 1);
    this.scene.add(sun);
    this.voxels = null;
    this.path_points = [];
    this.path = new THREE.Line(new THREE.BufferGeometry(),
      new THREE.LineBasicMaterial({ color: 0x4fc3f7 }));
    this.scene.add(this.path);
    this.marks = new THREE.Group();
    this.scene.add(this.marks);
    this.obstacles = new THREE.Group();  // the run's dropped obstacles present now
    this.scene.add(this.obstacles);
    this.planned = new THREE.Group();  // a line per leg, in the order they were planned
    this.scene.add(this.planned);
    this.legs = [];
    this.current = null;  // the leg being flown
    this.vehicle = new THREE.Mesh(new THREE.ConeGeometry(0.5, 1.4, 12),
      new THREE.MeshStandardMaterial({ color: 0xff7043 }));
    this.vehicle.geometry.rotateZ(-Math.PI / 2);  // the cone's tip along +x: the heading
    this.vehicle.visible = false;
    this.scene.add(this.vehicle);
    this.follow = false;
    this.pending = false;
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.resize();
  }

  resize() {
    const p = this.canvas.parentElement;
    const w = Math.max(1, p.clientWidth), h = Math.max(1, p.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.draw();
  }

  draw() {
    if (this.pending) return;
    this.pending = true;
    const asked = performance.now();
    requestAnimationFrame(() => {
      this.pending = false;
      this.renderer.render(this.scene, this.camera);
      // From the ask to the frame: how long the page waits for one (seconds where software
      // WebGL draws a big map on a loaded machine).
      this.frame_ms = performance.now() - asked;
      this.drawn = (this.drawn || 0) + 1;
    });
  }

  /// A draw for what changes continually (the vehicle along its leg): at most one every few
  /// frame times, so that a slow frame does not keep the page busy.
  draw_soon() {
    if (this.pending || this.soon) return;
    const wait = Math.min(2000, 4 * (this.frame_ms || 0));
    if (wait < 50) { this.draw(); return; }
    this.soon = setTimeout(() => { this.soon = null; this.draw(); }, wait);
  }

  clear_map() {
    if (this.voxels) {
      this.scene.remove(this.voxels);
      this.voxels.geometry.dispose();
      this.voxels.material.dispose();
      this.voxels = null;
    }
    this.info.textContent = '';
    this.draw();
  }

  /// The voxels: little-endian float32 x, y, z, size per box.
  show_voxels(buffer, depth) {
    this.clear_map();
    const f = new Float32Array(buffer);
    const n = Math.floor(f.length / 4);
    if (n === 0) return;
    let zmin = Infinity, zmax = -Infinity;
    const box = new THREE.Box3();
    for (let i = 0; i < n; ++i) {
      zmin = Math.min(zmin, f[4 * i + 2]);
      zmax = Math.max(zmax, f[4 * i + 2]);
      box.expandByPoint(new THREE.Vector3(f[4 * i], f[4 * i + 1], f[4 * i + 2]));
    }
    const mesh = new THREE.InstancedMesh(new THREE.BoxGeometry(1, 1, 1),
      new THREE.MeshLambertMaterial({ color: 0xffffff, clippingPlanes: [this.ceiling] }), n);
    const m = new THREE.Matrix4(), c = new THREE.Color();
    for (let i = 0; i < n; ++i) {
      const s = f[4 * i + 3];
      m.makeScale(s, s, s).setPosition(f[4 * i], f[4 * i + 1], f[4 * i + 2]);
      mesh.setMatrixAt(i, m);
      const h = zmax > zmin ? (f[4 * i + 2] - zmin) / (zmax - zmin) : 0;
      mesh.setColorAt(i, c.setHSL(0.66 * (1 - h), 0.7, 0.5));
    }
    mesh.instanceMatrix.needsUpdate = true;
    this.voxels = mesh;
    this.z_range = [zmin, zmax];
    this.scene.add(mesh);
    const centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3());
    const r = Math.max(size.x, size.y, size.z, 1);
    this.controls.target.copy(centre);
    this.camera.position.set(centre.x - 0.6 * r, centre.y - 0.9 * r, centre.z + 0.8 * r);
    this.controls.update();
    this.info.textContent = `${n} voxels (depth ${depth})`;
    this.draw();
  }

  /// Voxels drawn only up to this fraction of the map's height (to see under a roof).
  set_ceiling(fraction) {
    const [lo, hi] = this.z_range;
    this.ceiling.constant = fraction >= 1 ? Infinity : lo + fraction * (hi - lo);
    this.draw();
  }

  /// The flown path only (the planned legs stay).
  clear_flown() {
    this.path_points = [];
    this.path.geometry.setFromPoints([]);
    this.draw();
  }

  reset_run() {
    this.clear_flown();
    this.marks.clear();
    for (const leg of this.legs) { leg.line.geometry.dispose(); leg.line.material.dispose(); }
    for (const o of this.obstacles.children) { o.geometry.dispose(); o.material.dispose(); }
    this.obstacles.clear();
    this.planned.clear();
    this.legs = [];
    this.current = null;
    this.vehicle.visible = false;
    this.draw();
  }

  /// The vehicle at (x, y, z, yaw); the flown path grows by that point.
  move(x, y, z, yaw) {
    this.move_along([{ x, y, z, yaw }]);
  }

  /// The vehicle through the samples ({x, y, z, yaw}) in turn: the flown path grows by them,
  /// its line made once.
  move_along(samples) {
    if (samples.length === 0) return;
    let grown = false;
    for (const s of samples) {
      const p = new THREE.Vector3(s.x, s.y, s.z);
      const last = this.path_points[this.path_points.length - 1];
      if (!last || last.distanceToSquared(p) > 1e-6) {
        this.path_points.push(p);
        grown = true;
      }
    }
    if (grown) {
      this.path.geometry.dispose();
      this.path.geometry = new THREE.BufferGeometry().setFromPoints(this.path_points);
    }
    const s = samples[samples.length - 1];
    this.place(new THREE.Vector3(s.x, s.y, s.z), s.yaw);
  }

  /// The vehicle's marker at p (heading yaw, if given), the view after it when following;
  /// drawn now, or soon where `soon`.
  place(p, yaw, soon = false) {
    this.vehicle.position.copy(p);
    if (yaw !== undefined) this.vehicle.rotation.set(0, 0, yaw);
    this.vehicle.visible = true;
    if (this.follow) {
      const d = new THREE.Vector3().subVectors(p, this.controls.target);
      this.controls.target.add(d);
      this.camera.position.add(d);
      this.controls.update();
    }
    if (soon) this.draw_soon(); else this.draw();
  }

  /// A point the run reports (a goal reached, a collision), as a small sphere.
  mark(x, y, z, colour) {
    const s = new THREE.Mesh(new THREE.SphereGeometry(0.35, 10, 8),
      new THREE.MeshBasicMaterial({ color: colour }));
    s.position.set(x, y, z);
    this.marks.add(s);
    this.draw();
  }

  /// A `plan` event's path (a path about to be flown): a new leg, lit as the current one.
  plan(e) {
    if (!Array.isArray(e.path) || e.path.length === 0) return;
    this.end_leg();
    const points = e.path.map(([x, y, z]) => new THREE.Vector3(x, y, z));
    const along = [0];
    for (let i = 1; i < points.length; ++i) along.push(along[i - 1] + points[i].distanceTo(points[i - 1]));
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
      new THREE.LineBasicMaterial({ color: LEG_CURRENT }));
    const leg = { key: leg_key(e), t: e.t, duration: Number(e.duration) || 0, points, along, line };
    this.planned.add(line);
    this.legs.push(leg);
    this.current = leg;
    this.draw();
  }

  /// An `obstacle` event: a box or sphere the run's scenario added (drawn, translucent red) or
  /// removed (taken away again).
  obstacle(e) {
    const key = obstacle_key(e);
    if (e.message === 'removed') {
      const o = this.obstacles.children.find((c) => c.userData.key === key);
      if (o) { this.obstacles.remove(o); o.geometry.dispose(); o.material.dispose(); }
    } else if (e.message === 'added') {
      const geometry = e.shape === 'sphere' ? new THREE.SphereGeometry(Number(e.radius), 20, 14)
        : new THREE.BoxGeometry(Number(e.size_x), Number(e.size_y), Number(e.size_z));
      const o = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial(
        { color: 0xe53935, transparent: true, opacity: 0.6 }));
      o.position.set(Number(e.x), Number(e.y), Number(e.z));
      o.userData.key = key;
      this.obstacles.add(o);
    }
    this.draw();
  }

  /// The current leg is flown (arrived, halted, replanned): drawn as a past one.
  end_leg() {
    if (!this.current) return;
    this.current.line.material.color.setHex(LEG_PAST);
    this.current = null;
    this.draw();
  }

  /// The vehicle at mission time t along the current leg: at the fraction of the plan's
  /// duration gone by since the plan, that fraction of its length along (the service's
  /// estimate of `live.progress`). Nothing without a current leg.
  at_time(t) {
    const leg = this.current;
    if (!leg || !Number.isFinite(t)) return;
    const fraction = leg.duration > 0 ? Math.min(1, Math.max(0, (t - leg.t) / leg.duration)) : 1;
    const { points, along } = leg;
    const d = fraction * along[along.length - 1];
    let i = 1;
    while (i < points.length - 1 && along[i] < d) ++i;
    if (points.length === 1) { this.place(points[0], undefined, true); return; }
    const a = points[i - 1], b = points[i];
    const span = along[i] - along[i - 1];
    const p = span > 0 ? a.clone().lerp(b, Math.min(1, (d - along[i - 1]) / span)) : b.clone();
    this.place(p, Math.hypot(b.x - a.x, b.y - a.y) > 1e-9 ? Math.atan2(b.y - a.y, b.x - a.x) : undefined,
      true);
  }

  /// A trace event, in order: a plan starts a leg, arrivals and collisions carry the vehicle's
  /// position and end it; every event's time moves the vehicle along the current leg.
  apply(e) {
    if (e.event === 'plan') this.plan(e);
    if (e.event === 'obstacle') this.obstacle(e);
    const ends = e.event === 'arrived' || e.event === 'collision' || e.event === 'replan' ||
      ((e.event === 'action_end' || e.event === 'action_halt') && this.current &&
        this.current.key === leg_key(e));
    if (ends) this.end_leg();
    if ((e.event === 'arrived' || e.event === 'collision') && e.x !== undefined) {
      this.move(e.x, e.y, e.z);
      this.mark(e.x, e.y, e.z, e.event === 'arrived' ? 0x66bb6a : 0xef5350);
    } else {
      this.at_time(e.t);
    }
  }

  /// The whole flown path at once (a finished run's flown.csv); no leg is current any more.
  show_flown(samples) {
    this.clear_flown();
    this.end_leg();
    this.move_along(samples);
  }
}

const LEG_CURRENT = 0xffd54f;  // the leg being flown
const LEG_PAST = 0x8d7a4a;     // legs planned before it

/// One obstacle's identity: its shape, place and size (a removal names the one it removes).
const obstacle_key = (e) =>
  [e.shape, e.x, e.y, e.z, e.size_x, e.size_y, e.size_z, e.radius].join('|');

/// Which action a leg belongs to (its plan and its end name the same).
const leg_key = (e) => `${e.sequence || ''}|${e.maneuver || ''}|${e.action || ''}`;

/// flown.csv (t,x,y,z,yaw,maneuver) as samples.
export function parse_flown(text) {
  const out = [];
  for (const line of text.split('\n').slice(1)) {
    const f = line.split(',');
    if (f.length < 5) continue;
    out.push({ t: Number(f[0]), x: Number(f[1]), y: Number(f[2]), z: Number(f[3]), yaw: Number(f[4]),
      maneuver: f.slice(5).join(',') });
  }
  return out;
}
