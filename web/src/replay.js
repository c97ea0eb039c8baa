// Replay of a recorded run (graspkit.trajectory/1): the object and the gripper's links
// moved along the recorded poses (X_WO, X_WL, frame W), with play, pause and scrub.

import * as THREE from 'three';
import { meshGeometry, partsGroup, poseMatrix } from './scene.js';

export class Replay {
  constructor(view, data) {
    this.view = view;
    this.data = data;
    this.frames = data.trajectory.frames;
    this.index = 0;
    this.playing = false;
    this.group = new THREE.Group();
    this.object = null;
    if (data.object_mesh) {
      this.object = new THREE.Mesh(
        meshGeometry(data.object_mesh),
        new THREE.MeshStandardMaterial({ color: 0xc0b8a6, roughness: 0.8 }),
      );
      this.object.matrixAutoUpdate = false;
      this.group.add(this.object);
    }
    this.links = partsGroup(data.links, 1).children.slice();
    for (const l of this.links) {
      l.matrixAutoUpdate = false;
      this.group.add(l);
    }
    this.startTime = 0;
    this.startT = 0;
  }

  // Puts the group in the view and frames the camera on the first frame.
  attach() {
    this.view.clear();
    this.view.content.add(this.group);
    // Frame what the run sweeps: the scene at its first, middle and last frames.
    const box = new THREE.Box3();
    for (const i of [this.frames.length - 1, this.frames.length >> 1, 0]) {
      this.show(Math.max(i, 0));
      box.union(new THREE.Box3().setFromObject(this.group));
    }
    const sphere = box.isEmpty() ? new THREE.Sphere(new THREE.Vector3(), 0.1) : box.getBoundingSphere(new THREE.Sphere());
    this.view.radius = Math.max(sphere.radius, 0.01);
    this.view.frame(sphere.center);
  }

  get duration() {
    const f = this.frames;
    return f.length ? f[f.length - 1].t - f[0].t : 0;
  }

  show(index) {
    const f = this.frames[index];
    if (!f) return;
    this.index = index;
    if (this.object) this.object.matrix.copy(poseMatrix(f.object));
    f.links.forEach((p, k) => {
      if (this.links[k]) this.links[k].matrix.copy(poseMatrix(p));
    });
    this.group.updateMatrixWorld(true);
    this.view.requestRender();
  }

  play(now) {
    if (!this.frames.length) return;
    if (this.index >= this.frames.length - 1) this.index = 0;
    this.playing = true;
    this.startTime = now;
    this.startT = this.frames[this.index].t;
  }

  pause() {
    this.playing = false;
  }

  // Advances to the frame at the wall-clock time `now` (ms); false once at the end.
  tick(now) {
    if (!this.playing) return false;
    const t = this.startT + (now - this.startTime) / 1000;
    let i = this.index;
    while (i + 1 < this.frames.length && this.frames[i + 1].t <= t) i += 1;
    if (i !== this.index) this.show(i);
    if (i >= this.frames.length - 1) {
      this.playing = false;
    }
    return true;
  }
}
