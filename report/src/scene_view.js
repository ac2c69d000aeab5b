// The 3D view, drawn by three.js: the robots' kinematic trees as rods and joints, solid bodies
// (the object, mobile robots, URDF visual shapes), grasp frames as axes, forces as arrows (scene.metres_per_newton long
// per newton), paths, and friction cones; world z up. setFrame(f) poses everything at frame f.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { kPalette } from './plot_view.js';

const kUp = new THREE.Vector3(0, 1, 0);

// Frame f of a per-frame array of `stride` numbers; the last frame for arrays that hold fewer.
function frameOf(values, stride, f) {
  const frames = Math.max(1, Math.floor(values.length / stride));
  return Math.min(f, frames - 1) * stride;
}

function vector(values, at) {
  return new THREE.Vector3(values[at], values[at + 1], values[at + 2]);
}

function legendEntry(list, color, text) {
  const item = document.createElement('li');
  const swatch = document.createElement('span');
  swatch.className = 'swatch';
  swatch.style.background = color;
  item.append(swatch, text);
  list.append(item);
}

// The extent of what frame 0 draws: every chain point and box corner.
function bounds(scene) {
  const box = new THREE.Box3();
  for (const chain of scene.chains) {
    for (let k = 0; k < chain.parent.length; ++k) box.expandByPoint(vector(chain.points, 3 * k));
  }
  for (const b of scene.bodies) {
    const centre = vector(b.poses, 0);
    const half = new THREE.Vector3(...b.size).multiplyScalar(0.5);
    box.expandByPoint(centre.clone().add(half));
    box.expandByPoint(centre.clone().sub(half));
  }
  for (const path of scene.paths) {
    for (let k = 0; k + 2 < path.points.length; k += 3) box.expandByPoint(vector(path.points, k));
  }
  return box;
}

export class SceneView {
  constructor(container, scene) {
    this.scene = scene;
    this.canvasBox = document.createElement('div');
    this.canvasBox.className = 'canvas-box';
    container.append(this.canvasBox);
    try {
      this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (error) {
      this.canvasBox.textContent = `The 3D view needs WebGL, which this browser does not provide (${error.message}).`;
      this.renderer = null;
      return;
    }
    const width = Math.min(container.clientWidth || 720, 900);
    const height = Math.round(width * 0.62);
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setSize(width, height);
    this.renderer.setClearColor(0xf7f7f7);
    this.canvasBox.append(this.renderer.domElement);

    this.world = new THREE.Scene();
    this.world.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.0));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(1, -2, 3);
    this.world.add(sun);

    const extentBox = bounds(scene);
    this.extent = Math.max(extentBox.getSize(new THREE.Vector3()).length(), 0.1);
    const centre = extentBox.getCenter(new THREE.Vector3());
    this.up = new THREE.Vector3(...(scene.up ?? [0, 0, 1])).normalize();
    this.addGround(extentBox, centre);

    const legend = document.createElement('ul');
    legend.className = 'legend';
    this.rods = [];
    this.joints = [];
    this.buildChains(legend);
    this.buildBodies(legend);
    this.buildTriads();
    this.buildArrows(legend);
    this.buildPaths(legend);
    this.buildCones(legend);
    container.append(legend);

    this.camera = new THREE.PerspectiveCamera(40, width / height, this.extent / 200, this.extent * 50);
    this.camera.up.copy(this.up);
    // Seen from the side and above: along (1.1, −1.5, 0.9) in axes whose third is `up`; a chain in
    // the x–z plane (a mobile lift) from the front.
    const flat = scene.cones.some((c) => c.planar);
    const side = new THREE.Vector3(1, 0, 0).projectOnPlane(this.up);
    if (side.lengthSq() < 1e-12) side.set(0, 1, 0).projectOnPlane(this.up);
    side.normalize();
    const across = this.up.clone().cross(side);
    const [a, b, c] = flat ? [0.15, -1, 0.3] : [1.1, -1.5, 0.9];
    const direction = side.multiplyScalar(a).addScaledVector(across, b).addScaledVector(this.up, c);
    this.camera.position.copy(centre).add(direction.normalize().multiplyScalar(this.extent * 1.3));
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(centre);
    this.controls.update();
    this.controls.addEventListener('change', () => this.render());
    this.setFrame(0);
  }

  // A grid under the scene, normal to `up`, at its lowest point (or the world origin's level).
  addGround(extentBox, centre) {
    const grid = new THREE.GridHelper(this.extent * 2, 20, 0xbbbbbb, 0xdddddd);
    grid.quaternion.setFromUnitVectors(kUp, this.up);
    let lowest = 0;
    for (const x of [extentBox.min.x, extentBox.max.x]) {
      for (const y of [extentBox.min.y, extentBox.max.y]) {
        for (const z of [extentBox.min.z, extentBox.max.z]) lowest = Math.min(lowest, new THREE.Vector3(x, y, z).dot(this.up));
      }
    }
    grid.position.copy(centre).addScaledVector(this.up, lowest - centre.dot(this.up));
    this.world.add(grid);
  }

  buildChains(legend) {
    const radius = this.extent * 0.01;
    this.scene.chains.forEach((chain, i) => {
      const color = kPalette[i % kPalette.length];
      const material = new THREE.MeshStandardMaterial({ color, metalness: 0.1, roughness: 0.6 });
      const jointMaterial = new THREE.MeshStandardMaterial({ color: 0x333333 });
      const rods = [];
      const joints = [];
      chain.parent.forEach((parent) => {
        const joint = new THREE.Mesh(new THREE.SphereGeometry(radius * 1.6, 16, 12), jointMaterial);
        this.world.add(joint);
        joints.push(joint);
        if (parent >= 0) {
          const rod = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, 1, 12), material);
          this.world.add(rod);
          rods.push(rod);
        } else {
          rods.push(null);
        }
      });
      this.rods.push(rods);
      this.joints.push(joints);
      legendEntry(legend, color, chain.name);
    });
  }

  // A body's solid: three.js's cylinder has its axis along y, coopdyn's along z.
  static geometryOf(body) {
    const [x, y, z] = body.size;
    if (body.shape === 'sphere') return new THREE.SphereGeometry(x, 24, 16);
    if (body.shape === 'cylinder') return new THREE.CylinderGeometry(x, x, z, 24).rotateX(Math.PI / 2);
    return new THREE.BoxGeometry(x, y, z);
  }

  buildBodies(legend) {
    const groups = this.scene.chains.map((c) => c.name);
    let ungrouped = 0;
    this.bodies = this.scene.bodies.map((b) => {
      const group = groups.indexOf(b.group);
      const isObject = !b.group && this.scene.chains.length && ungrouped === 0;
      const color = group >= 0 ? kPalette[group % kPalette.length]
        : isObject ? '#9e9e9e' : kPalette[(ungrouped + 4) % kPalette.length];
      if (group < 0) ++ungrouped;
      const geometry = SceneView.geometryOf(b);
      const opacity = group >= 0 ? 0.35 : 0.55;
      const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color, transparent: true, opacity }));
      mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 30), new THREE.LineBasicMaterial({ color: 0x333333 })));
      this.world.add(mesh);
      if (group < 0) legendEntry(legend, color, b.name);
      return mesh;
    });
  }

  buildTriads() {
    this.triads = this.scene.triads.map((t) => {
      const axes = new THREE.AxesHelper(t.length);
      this.world.add(axes);
      return axes;
    });
  }

  buildArrows(legend) {
    const colors = ['#d62728', '#1f77b4', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b'];
    this.arrows = this.scene.arrows.map((a, i) => {
      const internal = /internal/.test(a.name);
      const color = internal ? '#17becf' : colors[i % colors.length];
      const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 1, color);
      this.world.add(arrow);
      legendEntry(legend, color, a.name);
      return arrow;
    });
    if (this.scene.arrows.length && this.scene.metres_per_newton > 0) {
      const item = document.createElement('li');
      item.className = 'arrow-scale';
      const newtonsPerDecimetre = 0.1 / this.scene.metres_per_newton;
      item.textContent = `arrows: 10 cm = ${newtonsPerDecimetre.toPrecision(3)} N`;
      legend.append(item);
    }
  }

  buildPaths(legend) {
    this.scene.paths.forEach((p, i) => {
      const color = /footprint/.test(p.name) ? '#2ca02c' : ['#e6550d', '#31a354', '#756bb1'][i % 3];
      const geometry = new THREE.BufferGeometry().setAttribute('position', new THREE.Float32BufferAttribute(p.points, 3));
      const line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color, linewidth: 2 }));
      this.world.add(line);
      legendEntry(legend, color, p.name);
    });
  }

  buildCones(legend) {
    for (const c of this.scene.cones) {
      const apex = new THREE.Vector3(...c.apex);
      const axis = new THREE.Vector3(...c.axis).normalize();
      const color = '#ffbb33';
      const material = new THREE.MeshBasicMaterial({ color, transparent: true, opacity: 0.3, side: THREE.DoubleSide });
      let mesh;
      if (c.planar) {
        // A wedge in the x–z plane: the cone's two edges at ±half_angle from its axis.
        const slant = c.height / Math.cos(c.half_angle_rad);
        const edge = (sign) => axis.clone().applyAxisAngle(new THREE.Vector3(0, 1, 0), sign * c.half_angle_rad).multiplyScalar(slant);
        const geometry = new THREE.BufferGeometry().setFromPoints([apex, apex.clone().add(edge(1)), apex.clone().add(edge(-1))]);
        mesh = new THREE.Mesh(geometry, material);
      } else {
        const geometry = new THREE.ConeGeometry(c.height * Math.tan(c.half_angle_rad), c.height, 32, 1, true);
        geometry.translate(0, -c.height / 2, 0);
        geometry.rotateX(Math.PI);
        mesh = new THREE.Mesh(geometry, material);
        mesh.position.copy(apex);
        mesh.quaternion.setFromUnitVectors(kUp, axis);
      }
      this.world.add(mesh);
      legendEntry(legend, color, c.name);
    }
  }

  setFrame(f) {
    if (!this.renderer) return;
    this.frame = f;
    this.scene.chains.forEach((chain, i) => {
      const count = chain.parent.length;
      const base = frameOf(chain.points, 3 * count, f);
      chain.parent.forEach((parent, k) => {
        const point = vector(chain.points, base + 3 * k);
        this.joints[i][k].position.copy(point);
        const rod = this.rods[i][k];
        if (!rod) return;
        const from = vector(chain.points, base + 3 * parent);
        const along = point.clone().sub(from);
        const length = along.length();
        rod.visible = length > 1e-9;
        if (!rod.visible) return;
        rod.position.copy(from).addScaledVector(along, 0.5);
        rod.quaternion.setFromUnitVectors(kUp, along.divideScalar(length));
        rod.scale.set(1, length, 1);
      });
    });
    this.scene.bodies.forEach((b, i) => this.pose(this.bodies[i], b.poses, f));
    this.scene.triads.forEach((t, i) => this.pose(this.triads[i], t.poses, f));
    this.scene.arrows.forEach((a, i) => {
      const at = frameOf(a.data, 6, f);
      const force = vector(a.data, at + 3).multiplyScalar(this.scene.metres_per_newton);
      const length = force.length();
      const arrow = this.arrows[i];
      arrow.visible = length > this.extent * 1e-4;
      if (!arrow.visible) return;
      arrow.position.copy(vector(a.data, at));
      arrow.setDirection(force.divideScalar(length));
      const head = Math.min(0.3 * length, this.extent * 0.03);
      arrow.setLength(length, head, head * 0.5);
    });
    this.render();
  }

  pose(object, poses, f) {
    const at = frameOf(poses, 7, f);
    object.position.set(poses[at], poses[at + 1], poses[at + 2]);
    object.quaternion.set(poses[at + 3], poses[at + 4], poses[at + 5], poses[at + 6]);
  }

  render() {
    if (this.renderer) this.renderer.render(this.world, this.camera);
  }
}
