import * as THREE from 'three';
import { BONES, J, JOINT_COUNT } from '../../core/index.js';

/**
 * The raw input as a translucent mannequin: a sphere per joint and a tapered rod per bone, drawn from
 * joint positions already placed in stage space. Cool blue so it never reads as part of the avatar; no
 * shadows, no depth writes, so it overlays the avatar and only shows where the two differ.
 */
export class Ghost {
  readonly object = new THREE.Group();
  private readonly joints: THREE.Mesh[] = [];
  private readonly rods: THREE.Mesh[] = [];
  private readonly material: THREE.MeshStandardMaterial;
  private readonly geometries: THREE.BufferGeometry[];
  private readonly a = new THREE.Vector3();
  private readonly b = new THREE.Vector3();
  private readonly up = new THREE.Vector3(0, 1, 0);

  constructor() {
    this.object.name = 'decorum-ghost';
    this.material = new THREE.MeshStandardMaterial({
      color: 0x5aa9ff,
      emissive: 0x1d4f8f,
      emissiveIntensity: 0.6,
      roughness: 0.35,
      metalness: 0,
      transparent: true,
      opacity: 0.42,
      depthWrite: false,
    });
    const sphere = new THREE.SphereGeometry(1, 20, 14);
    const rod = new THREE.CylinderGeometry(0.7, 1, 1, 14, 1, false).translate(0, 0.5, 0);
    this.geometries = [sphere, rod];
    for (let j = 0; j < JOINT_COUNT; j++) {
      const m = new THREE.Mesh(sphere, this.material);
      m.scale.setScalar(j === J.Head ? 0.095 : j === J.SpineBase || j === J.SpineShoulder ? 0.045 : 0.032);
      m.renderOrder = 3;
      this.joints.push(m);
      this.object.add(m);
    }
    for (let i = 0; i < BONES.length; i++) {
      const m = new THREE.Mesh(rod, this.material);
      m.renderOrder = 3;
      this.rods.push(m);
      this.object.add(m);
    }
    this.object.visible = false;
  }

  /** `p`: 25 joint positions in stage space; `scale` sizes the joints to the avatar. */
  update(p: ArrayLike<number>, scale: number): void {
    for (let j = 0; j < JOINT_COUNT; j++) {
      const m = this.joints[j]!;
      m.position.set(p[j * 3]!, p[j * 3 + 1]!, p[j * 3 + 2]!);
      m.scale.setScalar((j === J.Head ? 0.095 : j === J.SpineBase || j === J.SpineShoulder ? 0.045 : 0.032) * scale);
    }
    BONES.forEach(([pa, c], i) => {
      const m = this.rods[i]!;
      this.a.set(p[pa * 3]!, p[pa * 3 + 1]!, p[pa * 3 + 2]!);
      this.b.set(p[c * 3]!, p[c * 3 + 1]!, p[c * 3 + 2]!);
      const d = this.b.sub(this.a);
      const len = d.length();
      m.visible = len > 1e-4;
      if (!m.visible) return;
      m.position.copy(this.a);
      m.quaternion.setFromUnitVectors(this.up, d.multiplyScalar(1 / len));
      const r = (c === J.Head ? 0.03 : 0.022) * scale;
      m.scale.set(r, len, r);
    });
  }

  dispose(): void {
    this.object.removeFromParent();
    this.geometries.forEach((g) => g.dispose());
    this.material.dispose();
  }
}
