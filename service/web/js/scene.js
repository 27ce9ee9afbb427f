// The 3-D view: the map's occupied voxels (one InstancedMesh, coloured by height), the flown
// path growing, the points the vehicle reached, the vehicle's pose; orbit controls; follows the
// vehicle on request. Drawn on demand, not every frame (software WebGL is slow).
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
    requestAnimationFrame(() => {
      this.pending = false;
      this.renderer.render(this.scene, this.camera);
      this.drawn = (this.drawn || 0) + 1;
    });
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

  reset_run() {
    this.path_points = [];
    this.path.geometry.setFromPoints([]);
    this.marks.clear();
    this.vehicle.visible = false;
    this.draw();
  }

  /// The vehicle at (x, y, z, yaw); the flown path grows by that point.
  move(x, y, z, yaw) {
    const p = new THREE.Vector3(x, y, z);
    const last = this.path_points[this.path_points.length - 1];
    if (!last || last.distanceToSquared(p) > 1e-6) {
      this.path_points.push(p);
      this.path.geometry.dispose();
      this.path.geometry = new THREE.BufferGeometry().setFromPoints(this.path_points);
    }
    this.vehicle.position.copy(p);
    if (yaw !== undefined) this.vehicle.rotation.set(0, 0, yaw);
    this.vehicle.visible = true;
    if (this.follow) {
      const d = new THREE.Vector3().subVectors(p, this.controls.target);
      this.controls.target.add(d);
      this.camera.position.add(d);
      this.controls.update();
    }
    this.draw();
  }

  /// A point the run reports (a goal reached, a collision), as a small sphere.
  mark(x, y, z, colour) {
    const s = new THREE.Mesh(new THREE.SphereGeometry(0.35, 10, 8),
      new THREE.MeshBasicMaterial({ color: colour }));
    s.position.set(x, y, z);
    this.marks.add(s);
    this.draw();
  }

  /// A trace event, in order: arrivals and collisions carry the vehicle's position.
  apply(e) {
    if ((e.event === 'arrived' || e.event === 'collision') && e.x !== undefined) {
      this.move(e.x, e.y, e.z);
      this.mark(e.x, e.y, e.z, e.event === 'arrived' ? 0x66bb6a : 0xef5350);
    }
  }

  /// The whole flown path at once (a finished run's flown.csv).
  show_flown(samples) {
    this.reset_run();
    for (const s of samples) this.move(s.x, s.y, s.z, s.yaw);
  }
}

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
