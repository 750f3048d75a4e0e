import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { VRM, VRMHumanBoneName } from '@pixiv/three-vrm';
import { VRMLoaderPlugin, VRMUtils } from '@pixiv/three-vrm';
import { type BoneFrames, DecorumError, PART_NAMES, type PartName, Random } from '../../core/index.js';
import { PartOutline } from './part-outline.js';
import type { Avatar, BoneInspection } from './avatar-types.js';
import type { RigBone } from './vrm-retarget.js';
import { BONE_MAP, FINGER_CURL, partOfBone, REQUIRED_BONES, retarget } from './vrm-retarget.js';

/**
 * A VRM avatar (0.x or 1.0) loaded with @pixiv/three-vrm and driven through its normalized humanoid bones.
 * Anything wrong with the file becomes one DecorumError naming the file; nothing is added to the scene
 * until the avatar is complete, so the caller's current avatar stays when loading fails.
 */
export async function loadVrmAvatar(data: ArrayBuffer, file = 'avatar.vrm'): Promise<Avatar> {
  if (data.byteLength < 12 || new TextDecoder().decode(new Uint8Array(data, 0, 4)) !== 'glTF') {
    throw new DecorumError('not a VRM avatar: a .vrm file is a binary glTF (it starts with "glTF")', { file });
  }
  const loader = new GLTFLoader();
  loader.register((parser) => new VRMLoaderPlugin(parser));
  let gltf: Awaited<ReturnType<GLTFLoader['parseAsync']>>;
  try {
    gltf = await loader.parseAsync(data, '');
  } catch (e) {
    throw new DecorumError(`could not read the VRM: ${(e as Error).message ?? String(e)}`, { file });
  }
  const vrm = gltf.userData.vrm as VRM | undefined;
  if (!vrm) {
    VRMUtils.deepDispose(gltf.scene);
    throw new DecorumError('a glTF model but not a VRM avatar (no VRM 0.x "VRM" or VRM 1.0 "VRMC_vrm" extension)', {
      file,
    });
  }
  const missing = REQUIRED_BONES.filter((b) => !vrm.humanoid.getNormalizedBoneNode(b));
  if (missing.length) {
    VRMUtils.deepDispose(gltf.scene);
    throw new DecorumError(`the VRM lacks required humanoid bones: ${missing.join(', ')}`, { file, field: 'humanoid' });
  }
  return new VrmAvatar(vrm, file);
}

class VrmAvatar implements Avatar {
  readonly kind = 'vrm' as const;
  readonly name: string;
  readonly object = new THREE.Group();
  readonly height: number;
  readonly legLength: number;
  private readonly rig: RigBone[] = [];
  private readonly world: THREE.Quaternion[] = [];
  private readonly toModel = new THREE.Quaternion();
  private readonly contacts: { node: THREE.Object3D; local: THREE.Vector3 }[] = [];
  private outlines: PartOutline[] | null = null;
  private settle = true;
  private blinkIn = 3;
  private blinkT = -1;
  private readonly rng = new Random(11);
  private readonly v = new THREE.Vector3();

  constructor(
    private readonly vrm: VRM,
    file: string,
  ) {
    const meta = vrm.meta as { metaVersion: string; name?: string; title?: string };
    this.name = (meta.metaVersion === '0' ? meta.title : meta.name) || file;
    if (meta.metaVersion === '0') VRMUtils.rotateVRM0(vrm);
    VRMUtils.removeUnnecessaryVertices(vrm.scene);
    VRMUtils.combineSkeletons(vrm.scene);
    vrm.scene.traverse((o) => {
      if ((o as THREE.Mesh).isMesh) {
        o.castShadow = true;
        o.receiveShadow = true;
        o.frustumCulled = false;
      }
    });
    this.object.name = 'decorum-vrm';
    this.object.add(vrm.scene);
    this.toModel.copy(vrm.scene.quaternion);
    const h = vrm.humanoid;
    h.resetNormalizedPose();
    h.update();
    this.object.updateMatrixWorld(true);

    // Rest measurements, in world space with the avatar facing +Z.
    const box = new THREE.Box3().setFromObject(vrm.scene, true);
    const soleY = box.min.y;
    this.height = box.max.y - soleY;
    const pos = (b: VRMHumanBoneName): THREE.Vector3 | null =>
      h.getNormalizedBoneNode(b)?.getWorldPosition(new THREE.Vector3()) ?? null;
    const hipY = ((pos('leftUpperLeg')?.y ?? 0) + (pos('rightUpperLeg')?.y ?? 0)) / 2;
    this.legLength = Math.max(0.1, hipY - soleY);

    const nodes = new Map<THREE.Object3D, number>();
    for (const mapping of BONE_MAP) {
      const node = h.getNormalizedBoneNode(mapping.bone);
      if (!node) continue;
      let restDir: THREE.Vector3 | null = null;
      if (mapping.aimAt) {
        const a = pos(mapping.bone)!;
        const b = pos(mapping.aimAt);
        if (b && b.distanceTo(a) > 1e-4) restDir = b.sub(a).normalize();
      }
      nodes.set(node, this.rig.length);
      this.rig.push({ mapping, node, restDir, parent: node.parent ? (nodes.get(node.parent) ?? -1) : -1 });
      this.world.push(new THREE.Quaternion());
    }
    for (const { bone, angle } of FINGER_CURL) {
      const node = h.getNormalizedBoneNode(bone);
      if (!node) continue;
      // Curl towards the palm (down in the T-pose): about -Z on the left, +Z on the right.
      const q = new THREE.Quaternion().setFromAxisAngle(
        new THREE.Vector3(0, 0, bone.startsWith('left') ? -1 : 1),
        angle,
      );
      node.quaternion.copy(q.premultiply(this.toModel.clone().invert()).multiply(this.toModel));
    }
    // Heel and toe of each foot at sole height, fixed to the foot bone.
    for (const side of ['left', 'right'] as const) {
      const foot = h.getNormalizedBoneNode(`${side}Foot`)!;
      const a = pos(`${side}Foot`)!;
      const toe = pos(`${side}Toes`) ?? a.clone().add(new THREE.Vector3(0, 0, 0.09 * this.legLength));
      for (const p of [
        new THREE.Vector3(a.x, soleY, a.z - 0.03 * this.legLength),
        new THREE.Vector3(toe.x, soleY, toe.z + 0.02 * this.legLength),
      ]) {
        this.contacts.push({ node: foot, local: foot.worldToLocal(p) });
      }
    }
  }

  applyFrames(F: BoneFrames): void {
    retarget(this.rig, F, this.toModel, this.world);
    this.vrm.humanoid.update();
    this.object.updateMatrixWorld(true);
  }

  lowestSole(): number {
    let y = Infinity;
    for (const c of this.contacts) y = Math.min(y, this.v.copy(c.local).applyMatrix4(c.node.matrixWorld).y);
    return y;
  }

  update(dt: number): void {
    const em = this.vrm.expressionManager;
    if (em) {
      this.blinkIn -= dt;
      if (this.blinkIn <= 0 && this.blinkT < 0) this.blinkT = 0;
      if (this.blinkT >= 0) {
        this.blinkT += dt;
        em.setValue('blink', Math.sin(Math.min(1, this.blinkT / 0.16) * Math.PI));
        if (this.blinkT >= 0.16) {
          em.setValue('blink', 0);
          this.blinkT = -1;
          this.blinkIn = this.rng.uniform(2.5, 5.5);
        }
      }
    }
    this.vrm.update(dt);
    // The first placement moves the avatar from the origin to its spot: let hair and cloth start at rest.
    if (this.settle) {
      this.vrm.springBoneManager?.reset();
      this.settle = false;
    }
    if (this.outlines) for (const o of this.outlines) o.update(dt);
  }

  highlight(parts: readonly PartName[]): void {
    if (!this.outlines && parts.length === 0) return;
    this.outlines ??= this.buildOutlines();
    for (const o of this.outlines) o.set(parts);
  }

  /** One outline per skinned mesh; each vertex takes the part of the humanoid bone that moves it most. */
  private buildOutlines(): PartOutline[] {
    const partOfNode = new Map<THREE.Object3D, number>();
    for (const [name, bone] of Object.entries(this.vrm.humanoid.humanBones)) {
      if (bone?.node) partOfNode.set(bone.node, PART_NAMES.indexOf(partOfBone(name)));
    }
    const partOf = (o: THREE.Object3D | null): number => {
      for (let n = o; n; n = n.parent) {
        const p = partOfNode.get(n);
        if (p !== undefined) return p;
      }
      return -1;
    };
    const out: PartOutline[] = [];
    const scale = Math.max(0.5, this.height / 1.7);
    const meshes: THREE.SkinnedMesh[] = [];
    this.vrm.scene.traverse((o) => {
      if ((o as THREE.SkinnedMesh).isSkinnedMesh) meshes.push(o as THREE.SkinnedMesh);
    });
    for (const m of meshes) {
      const si = m.geometry.getAttribute('skinIndex');
      const sw = m.geometry.getAttribute('skinWeight');
      if (!si || !sw) continue;
      const boneParts = m.skeleton.bones.map((b) => partOf(b));
      const vp = new Float32Array(si.count);
      for (let i = 0; i < si.count; i++) {
        let best = 0;
        for (let k = 1; k < 4; k++) if (sw.getComponent(i, k) > sw.getComponent(i, best)) best = k;
        vp[i] = boneParts[si.getComponent(i, best)] ?? -1;
      }
      out.push(new PartOutline(m, vp, 0.013 * scale));
    }
    return out;
  }

  inspectBones(): BoneInspection {
    const rotations: Record<string, [number, number, number, number]> = {};
    const positions: Record<string, [number, number, number]> = {};
    const q = new THREE.Quaternion();
    const p = new THREE.Vector3();
    for (const [name, bone] of Object.entries(this.vrm.humanoid.humanBones)) {
      if (!bone?.node) continue;
      rotations[name] = bone.node.getWorldQuaternion(q).toArray() as [number, number, number, number];
      positions[name] = bone.node.getWorldPosition(p).toArray() as [number, number, number];
    }
    return { rotations, positions };
  }

  dispose(): void {
    this.outlines?.forEach((o) => o.dispose());
    this.object.removeFromParent();
    VRMUtils.deepDispose(this.vrm.scene);
  }
}
