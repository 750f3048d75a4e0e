import * as THREE from 'three';
import { PART_NAMES, type PartName } from '../../core/index.js';

/**
 * A soft glowing outline around the body parts that are currently replaced: an inverted hull (the mesh's
 * own geometry, back faces, pushed out along the skinned normal) drawn only where the vertex's part is
 * flagged. It works the same on the built-in avatar and on any VRM, whose meshes are not split by part:
 * each vertex gets the part of the bone that moves it most.
 */
export const HIGHLIGHT_COLOR = 0xff9f2e;

export class PartOutline {
  readonly mesh: THREE.SkinnedMesh;
  private readonly mask = new Float32Array(PART_NAMES.length);
  private readonly material: THREE.MeshBasicMaterial;
  private readonly uniforms = { uMask: { value: this.mask }, uThickness: { value: 0.015 }, uTime: { value: 0 } };
  private readonly partsPresent = new Set<number>();

  /** `vertexPart`: part index (PART_NAMES order) of each vertex of `source`, -1 for none. */
  constructor(source: THREE.SkinnedMesh, vertexPart: Float32Array, thickness = 0.015) {
    const geometry = new THREE.BufferGeometry();
    for (const name of ['position', 'normal', 'skinIndex', 'skinWeight']) {
      const a = source.geometry.getAttribute(name);
      if (a) geometry.setAttribute(name, a);
    }
    geometry.setIndex(source.geometry.index);
    geometry.setAttribute('outlinePart', new THREE.BufferAttribute(vertexPart, 1));
    for (const p of vertexPart) if (p >= 0) this.partsPresent.add(p);
    this.uniforms.uThickness.value = thickness;
    this.material = new THREE.MeshBasicMaterial({
      color: HIGHLIGHT_COLOR,
      side: THREE.BackSide,
      transparent: true,
      opacity: 1,
      depthWrite: false,
      toneMapped: false,
    });
    this.material.onBeforeCompile = (shader) => {
      Object.assign(shader.uniforms, this.uniforms);
      shader.vertexShader = shader.vertexShader
        .replace(
          '#include <common>',
          '#include <common>\nattribute float outlinePart;\nuniform float uMask[6];\nuniform float uThickness;\nvarying float vFlag;',
        )
        .replace(
          '#include <skinning_vertex>',
          [
            '#include <skinning_vertex>',
            'vFlag = outlinePart < 0.0 ? 0.0 : uMask[int(outlinePart + 0.5)];',
            'transformed += normalize(objectNormal) * uThickness * vFlag;',
          ].join('\n'),
        );
      shader.fragmentShader = shader.fragmentShader
        .replace('#include <common>', '#include <common>\nvarying float vFlag;\nuniform float uTime;')
        .replace(
          '#include <dithering_fragment>',
          [
            '#include <dithering_fragment>',
            'if (vFlag < 0.5) discard;',
            'gl_FragColor.a *= 0.85 + 0.15 * sin(uTime * 3.0);',
          ].join('\n'),
        );
    };
    this.mesh = new THREE.SkinnedMesh(geometry, this.material);
    this.mesh.name = `${source.name}-outline`;
    this.mesh.bind(source.skeleton, source.bindMatrix);
    this.mesh.bindMode = source.bindMode;
    this.mesh.position.copy(source.position);
    this.mesh.quaternion.copy(source.quaternion);
    this.mesh.scale.copy(source.scale);
    this.mesh.frustumCulled = false;
    this.mesh.castShadow = false;
    this.mesh.receiveShadow = false;
    this.mesh.visible = false;
    this.mesh.renderOrder = 2;
    source.parent?.add(this.mesh);
  }

  set(parts: readonly PartName[]): void {
    this.mask.fill(0);
    let any = false;
    for (const p of parts) {
      const i = PART_NAMES.indexOf(p);
      if (i >= 0) {
        this.mask[i] = 1;
        if (this.partsPresent.has(i)) any = true;
      }
    }
    this.mesh.visible = any;
  }

  update(dt: number): void {
    this.uniforms.uTime.value += dt;
  }

  dispose(): void {
    this.mesh.removeFromParent();
    this.mesh.geometry.dispose();
    this.material.dispose();
  }
}
