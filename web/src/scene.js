// The 3-D view: the object (frame O, metres, z up), one arrow per grasp along its
// approach axis (+z of G, ending at G's origin) coloured by epsilon, the selected grasp's
// gripper, contacts and friction cones, and in compare mode two viewports side by side.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';

const OBJECT_COLOR = 0xc0b8a6;
const REJECTED_COLOR = new THREE.Color(0x555555);
const SELECTED_COLOR = new THREE.Color(0xff2d95);

// Five stops of the viridis map: low epsilon dark purple, high yellow.
const RAMP = [0x440154, 0x3b528b, 0x21918c, 0x5ec962, 0xfde725].map((c) => new THREE.Color(c));

export function rampColor(t) {
  const x = Math.min(Math.max(t, 0), 1) * (RAMP.length - 1);
  const i = Math.min(Math.floor(x), RAMP.length - 2);
  return RAMP[i].clone().lerp(RAMP[i + 1], x - i);
}

export function meshGeometry(view) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(view.positions, 3));
  g.setIndex(view.indices);
  g.computeVertexNormals();
  return g;
}

export function poseMatrix(p) {
  const q = p.orientation;
  return new THREE.Matrix4().compose(
    new THREE.Vector3(p.position.x, p.position.y, p.position.z),
    new THREE.Quaternion(q.x, q.y, q.z, q.w).normalize(),
    new THREE.Vector3(1, 1, 1),
  );
}

function partMesh(part, opacity) {
  const [r, g, b, a] = part.rgba;
  const material = new THREE.MeshLambertMaterial({
    color: new THREE.Color(r, g, b),
    transparent: opacity < 1 || a < 1,
    opacity: opacity * a,
    depthWrite: opacity >= 1,
  });
  const mesh = new THREE.Mesh(meshGeometry(part.mesh), material);
  mesh.name = part.name;
  return mesh;
}

export function partsGroup(parts, opacity = 1) {
  const group = new THREE.Group();
  for (const p of parts) group.add(partMesh(p, opacity));
  return group;
}

// All parts as one mesh (one draw call: software WebGL pays per call), coloured as the
// first part; for a posed gripper whose links share a colour.
function mergedParts(parts, opacity) {
  if (!parts.length) return new THREE.Group();
  const merged = mergeGeometries(parts.map((p) => meshGeometry(p.mesh)));
  const mesh = partMesh({ ...parts[0], mesh: { positions: [], indices: [] } }, opacity);
  mesh.geometry.dispose();
  mesh.geometry = merged;
  mesh.name = 'gripper';
  return mesh;
}

function disposeGroup(group) {
  group.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
    if (o.material) o.material.dispose();
  });
}

// An arrow head along +z with its tip at the origin (length 0.25 of a unit arrow).
function headGeometry() {
  return new THREE.ConeGeometry(0.06, 0.25, 6, 1, true).rotateX(Math.PI / 2).translate(0, 0, -0.125);
}

// Each contact as a dot, and its friction cone (half-angle atan mu, height a quarter of
// the object's radius) with its apex at the contact, opening out of the surface against
// the inward normal: two meshes for all contacts.
function contactMeshes(contacts, radius, mu) {
  const h = radius * 0.25;
  const half = Math.atan(mu ?? 0.5);
  const up = new THREE.Vector3(0, 1, 0);
  const m = new THREE.Matrix4();
  const q = new THREE.Quaternion();
  const one = new THREE.Vector3(1, 1, 1);
  const cones = contacts.map((c) => {
    const n = new THREE.Vector3(c.normal.x, c.normal.y, c.normal.z).normalize();
    q.setFromUnitVectors(up, n);
    m.compose(new THREE.Vector3(c.point.x, c.point.y, c.point.z), q, one);
    // ConeGeometry's apex is at +y h/2: moved to the origin, it opens along -y.
    return new THREE.ConeGeometry(h * Math.tan(half), h, 24, 1, true).translate(0, -h / 2, 0).applyMatrix4(m);
  });
  const coneMaterial = new THREE.MeshBasicMaterial({ color: 0xd62020, transparent: true, opacity: 0.25, side: THREE.DoubleSide, depthWrite: false });
  const coneMesh = new THREE.Mesh(mergeGeometries(cones), coneMaterial);
  cones.forEach((c) => c.dispose());
  const dots = new THREE.InstancedMesh(
    new THREE.SphereGeometry(radius * 0.025, 12, 8),
    new THREE.MeshBasicMaterial({ color: 0xd62020 }),
    contacts.length,
  );
  contacts.forEach((c, i) => dots.setMatrixAt(i, m.makeTranslation(c.point.x, c.point.y, c.point.z)));
  return [dots, coneMesh];
}

export class GraspScene {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
    this.renderer.setPixelRatio(1);
    this.renderer.setClearColor(0xf4f4f2);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.001, 100);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.addEventListener('change', () => this.requestRender());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x888877, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(1, -1.5, 2);
    this.scene.add(sun);
    this.content = new THREE.Group();
    this.scene.add(this.content);
    this.radius = 0.1;
    this.arrows = null;
    this.grasps = [];
    this.selected = { A: null, B: null };
    this.compare = false;
    this.needsRender = true;
    this.onFrame = null;
  }

  requestRender() {
    this.needsRender = true;
  }

  // Compiles the shader programs the view will need (object, arrows, gripper, cones) on
  // stand-ins, while the grasps are still on their way: in software WebGL that compile
  // took a sixth of the time to the first frame.
  warmUp() {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0, 1, 0, 0, 0, 1, 0], 3));
    g.setAttribute('color', new THREE.Float32BufferAttribute([1, 1, 1, 1, 1, 1, 1, 1, 1], 3));
    g.setAttribute('normal', new THREE.Float32BufferAttribute([0, 0, 1, 0, 0, 1, 0, 0, 1], 3));
    const stand = new THREE.Group();
    stand.add(
      new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color: OBJECT_COLOR })),
      new THREE.Mesh(g, new THREE.MeshLambertMaterial({ transparent: true, opacity: 0.5, depthWrite: false })),
      new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true })),
      new THREE.Mesh(g, new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide })),
      new THREE.Mesh(g, new THREE.MeshBasicMaterial({ transparent: true, opacity: 0.25, side: THREE.DoubleSide, depthWrite: false })),
      new THREE.InstancedMesh(g, new THREE.MeshBasicMaterial(), 1),
    );
    this.scene.add(stand);
    this.renderer.compile(this.scene, this.camera);
    this.scene.remove(stand);
    stand.traverse((o) => o.material?.dispose());
    g.dispose();
  }

  resize() {
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.renderer.setSize(w, h, false);
      this.requestRender();
    }
  }

  clear() {
    disposeGroup(this.content);
    this.content.clear();
    this.arrows = null;
    this.heads = null;
    this.selected = { A: null, B: null };
    this.objectMesh = null;
  }

  // The object's mesh (or none) and the camera framing it (or the grasps when no mesh).
  setObject(meshView, grasps) {
    this.clear();
    const box = new THREE.Box3();
    if (meshView) {
      const geometry = meshGeometry(meshView);
      const material = new THREE.MeshLambertMaterial({ color: OBJECT_COLOR });
      this.objectMesh = new THREE.Mesh(geometry, material);
      this.content.add(this.objectMesh);
      geometry.computeBoundingBox();
      box.copy(geometry.boundingBox);
    }
    for (const g of grasps) {
      box.expandByPoint(new THREE.Vector3(g.pose.position.x, g.pose.position.y, g.pose.position.z));
    }
    const sphere = box.isEmpty() ? new THREE.Sphere(new THREE.Vector3(), 0.1) : box.getBoundingSphere(new THREE.Sphere());
    this.radius = Math.max(sphere.radius, 0.005);
    this.frame(sphere.center);
  }

  frame(center) {
    const d = this.radius * 3.2;
    this.controls.target.copy(center);
    this.camera.position.copy(center).add(new THREE.Vector3(d * 0.8, -d, d * 0.6));
    this.camera.near = this.radius / 100;
    this.camera.far = this.radius * 100;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.requestRender();
  }

  // One arrow per grasp: a line and an open six-sided head, all lines in one draw call
  // and all heads in another. Software WebGL (headless Chromium's SwiftShader) drew 1000
  // instanced solid arrows at 20 frames/s and 1000 instanced heads at 45 with nothing
  // else; heads baked into one mesh cost about as little as the lines.
  setGrasps(grasps) {
    this.disposeArrows();
    this.grasps = grasps;
    const n = Math.max(grasps.length, 1);
    const lines = new THREE.BufferGeometry();
    lines.setAttribute('position', new THREE.BufferAttribute(new Float32Array(n * 6), 3));
    lines.setAttribute('color', new THREE.BufferAttribute(new Float32Array(n * 6), 3));
    this.arrows = new THREE.LineSegments(lines, new THREE.LineBasicMaterial({ vertexColors: true }));
    this.head = headGeometry();
    const hv = this.head.attributes.position.count;
    const hi = this.head.index.array;
    const index = new Uint32Array(n * hi.length);
    for (let i = 0; i < n; i++) {
      for (let k = 0; k < hi.length; k++) index[i * hi.length + k] = hi[k] + i * hv;
    }
    const heads = new THREE.BufferGeometry();
    heads.setAttribute('position', new THREE.BufferAttribute(new Float32Array(n * hv * 3), 3));
    heads.setAttribute('color', new THREE.BufferAttribute(new Float32Array(n * hv * 3), 3));
    heads.setIndex(new THREE.BufferAttribute(index, 1));
    this.heads = new THREE.Mesh(heads, new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide }));
    this.content.add(this.arrows, this.heads);
  }

  disposeArrows() {
    for (const o of [this.arrows, this.heads]) {
      if (!o) continue;
      this.content.remove(o);
      o.geometry.dispose();
      o.material.dispose();
    }
    this.arrows = null;
    this.heads = null;
  }

  // Places and colours the arrows: hidden ones shrink to nothing, the selected are longer.
  updateArrows(visible, colorOf) {
    if (!this.arrows) return;
    const length = this.radius * 0.35;
    const line = this.arrows.geometry.attributes;
    const head = this.heads.geometry.attributes;
    const template = this.head.attributes.position;
    const hv = template.count;
    const X = new THREE.Matrix4();
    const v = new THREE.Vector3();
    this.grasps.forEach((g, i) => {
      const selected = g.id === this.selected.A?.id || g.id === this.selected.B?.id;
      const k = visible(g) ? length * (selected ? 1.4 : 1) : 0;
      X.copy(poseMatrix(g.pose));
      const c = selected ? SELECTED_COLOR : g.review === 'rejected' ? REJECTED_COLOR : colorOf(g);
      v.set(0, 0, -k).applyMatrix4(X);
      line.position.setXYZ(2 * i, v.x, v.y, v.z);
      v.set(0, 0, 0).applyMatrix4(X);
      line.position.setXYZ(2 * i + 1, v.x, v.y, v.z);
      line.color.setXYZ(2 * i, c.r, c.g, c.b);
      line.color.setXYZ(2 * i + 1, c.r, c.g, c.b);
      for (let j = 0; j < hv; j++) {
        v.fromBufferAttribute(template, j).multiplyScalar(k).applyMatrix4(X);
        head.position.setXYZ(i * hv + j, v.x, v.y, v.z);
        head.color.setXYZ(i * hv + j, c.r, c.g, c.b);
      }
    });
    for (const a of [line.position, line.color, head.position, head.color]) a.needsUpdate = true;
    this.arrows.geometry.computeBoundingSphere();
    this.heads.geometry.computeBoundingSphere();
    this.requestRender();
  }

  // The grasp under the pointer (client coordinates), or null.
  pick(clientX, clientY) {
    if (!this.arrows) return null;
    const rect = this.canvas.getBoundingClientRect();
    let x = (clientX - rect.left) / rect.width;
    const camera = this.camera;
    if (this.compare) x = (x % 0.5) * 2;
    const ndc = new THREE.Vector2(x * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    ray.params.Line.threshold = this.radius * 0.02;
    ray.setFromCamera(ndc, camera);
    const head = ray.intersectObject(this.heads, false)[0];
    if (head) return this.grasps[Math.floor(head.face.a / this.head.attributes.position.count)];
    const line = ray.intersectObject(this.arrows, false)[0];
    return line ? this.grasps[Math.floor(line.index / 2)] : null;
  }

  // Shows grasp `g` in slot A or B: its gripper (`detail.links`, in O) half transparent,
  // each contact of `detail.grasp` a dot and its friction cone (half-angle atan mu)
  // opening out of the surface against the inward normal.
  showGrasp(slot, g, detail, mu) {
    const old = this.selected[slot];
    if (old?.group) {
      this.content.remove(old.group);
      disposeGroup(old.group);
    }
    if (!g) {
      this.selected[slot] = null;
      this.requestRender();
      return;
    }
    const group = new THREE.Group();
    if (detail?.links.length) group.add(mergedParts(detail.links, 0.55));
    const contacts = detail?.grasp.contacts ?? [];
    if (contacts.length) group.add(...contactMeshes(contacts, this.radius, mu));
    this.content.add(group);
    this.selected[slot] = { id: g.id, group };
    this.requestRender();
  }

  setCompare(on) {
    this.compare = on;
    if (!on) this.showGrasp('B', null);
    this.requestRender();
  }

  render() {
    this.resize();
    const w = this.canvas.width;
    const h = this.canvas.height;
    const groups = ['A', 'B'].map((k) => this.selected[k]?.group);
    if (!this.compare) {
      this.camera.aspect = w / Math.max(h, 1);
      this.camera.updateProjectionMatrix();
      this.renderer.setScissorTest(false);
      this.renderer.setViewport(0, 0, w, h);
      this.renderer.render(this.scene, this.camera);
      return;
    }
    const half = Math.floor(w / 2);
    this.camera.aspect = half / Math.max(h, 1);
    this.camera.updateProjectionMatrix();
    this.renderer.setScissorTest(true);
    [0, 1].forEach((side) => {
      groups.forEach((g, k) => {
        if (g) g.visible = k === side;
      });
      this.renderer.setViewport(side * half, 0, half, h);
      this.renderer.setScissor(side * half, 0, half, h);
      this.renderer.render(this.scene, this.camera);
    });
    groups.forEach((g) => {
      if (g) g.visible = true;
    });
  }
}
