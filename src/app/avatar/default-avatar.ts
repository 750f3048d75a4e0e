import * as THREE from 'three';
import {
  type BoneFrames,
  J,
  JOINT_COUNT,
  JOINT_NAMES,
  PARENT,
  PART_NAMES,
  type PartName,
  Random,
} from '../../core/index.js';
import { buildBody, HEAD_CENTER, HEAD_RADII, PALETTE, REST_POSITION, soleContacts } from './default-body.js';
import { HIGHLIGHT_COLOR, PartOutline } from './part-outline.js';
import type { V3 } from './skin-builder.js';
import type { Avatar } from './avatar-types.js';

/**
 * The built-in avatar. Its skeleton is our own (bone j = segment PARENT[j] -> j), so our bone frames drive
 * it directly: bone j's local rotation is conj(F[PARENT[j]]) * F[j], the root's is F[SpineBase]. Only
 * rotations are applied; the avatar keeps its own proportions.
 */
export function createDefaultAvatar(): Avatar {
  const object = new THREE.Group();
  object.name = 'decorum-avatar';
  const bones: THREE.Bone[] = [];
  for (let j = 0; j < JOINT_COUNT; j++) {
    const b = new THREE.Bone();
    b.name = JOINT_NAMES[j]!;
    bones.push(b);
  }
  for (let j = 0; j < JOINT_COUNT; j++) {
    const p = PARENT[j]!;
    const bone = bones[j]!;
    if (p < 0) {
      bone.position.fromArray(REST_POSITION[j]!);
      object.add(bone);
    } else {
      // Bone j sits at joint PARENT[j]; its parent bone sits at PARENT[PARENT[j]] (the pelvis for SpineBase).
      const here = REST_POSITION[p]!;
      const gp = PARENT[p]!;
      const there = gp < 0 ? here : REST_POSITION[gp]!;
      bone.position.set(here[0] - there[0], here[1] - there[1], here[2] - there[2]);
      bones[p]!.add(bone);
    }
  }
  object.updateMatrixWorld(true);
  const skeleton = new THREE.Skeleton(bones);

  const meshes: {
    part: PartName;
    mesh: THREE.SkinnedMesh;
    material: THREE.MeshPhysicalMaterial;
    outline: PartOutline;
  }[] = [];
  for (const { part, geometry } of buildBody()) {
    // A little sheen reads as fabric; the head is skin and hair, so none there.
    const material = new THREE.MeshPhysicalMaterial({
      vertexColors: true,
      roughness: 0.62,
      metalness: 0,
      sheen: part === 'head' ? 0 : 0.25,
      sheenRoughness: 0.8,
      specularIntensity: part === 'head' ? 0.5 : 1,
      // The hair is an open shell: its inside must not show the background through the hairline.
      side: part === 'head' ? THREE.DoubleSide : THREE.FrontSide,
      sheenColor: new THREE.Color(0x8899bb),
      emissive: HIGHLIGHT_COLOR,
      emissiveIntensity: 0,
    });
    const mesh = new THREE.SkinnedMesh(geometry, material);
    mesh.name = `decorum-${part}`;
    mesh.castShadow = true;
    mesh.receiveShadow = true;
    mesh.frustumCulled = false; // skinned bounds do not follow the pose
    object.add(mesh);
    mesh.bind(skeleton);
    const outline = new PartOutline(
      mesh,
      new Float32Array(geometry.getAttribute('position').count).fill(PART_NAMES.indexOf(part)),
    );
    meshes.push({ part, mesh, material, outline });
  }
  const face = buildFace(bones[J.Head]!);

  const contacts = soleContacts().map(({ bone, point }) => {
    const origin = REST_POSITION[PARENT[bone]!]!;
    return {
      bone: bones[bone]!,
      local: new THREE.Vector3(point[0] - origin[0], point[1] - origin[1], point[2] - origin[2]),
    };
  });
  const headTop = HEAD_CENTER[1] + HEAD_RADII[1] + 0.012;
  const legLength = REST_POSITION[J.HipLeft]![1];

  const qParent = new THREE.Quaternion();
  const qChild = new THREE.Quaternion();
  const v = new THREE.Vector3();
  let blinkIn = 2.5;
  let blinkT = -1;
  const rng = new Random(7);

  return {
    kind: 'default',
    name: 'Decorum receptionist',
    object,
    height: headTop,
    legLength,
    applyFrames(F: BoneFrames) {
      for (let j = 0; j < JOINT_COUNT; j++) {
        const f = F[j];
        if (!f) continue;
        const p = PARENT[j]!;
        qChild.fromArray(f);
        if (p < 0) bones[j]!.quaternion.copy(qChild);
        else bones[j]!.quaternion.copy(qParent.fromArray(F[p]!).invert().multiply(qChild));
      }
      object.updateMatrixWorld(true);
    },
    lowestSole() {
      let y = Infinity;
      for (const c of contacts) y = Math.min(y, v.copy(c.local).applyMatrix4(c.bone.matrixWorld).y);
      return y;
    },
    update(dt: number) {
      for (const m of meshes) m.outline.update(dt);
      // An occasional blink keeps the figure from looking frozen.
      blinkIn -= dt;
      if (blinkIn <= 0 && blinkT < 0) blinkT = 0;
      if (blinkT >= 0) {
        blinkT += dt;
        const closed = Math.sin(Math.min(1, blinkT / 0.16) * Math.PI);
        for (const e of face.eyes) e.scale.y = 1 - 0.9 * closed;
        if (blinkT >= 0.16) {
          blinkT = -1;
          blinkIn = rng.uniform(2.5, 5.5);
          for (const e of face.eyes) e.scale.y = 1;
        }
      }
    },
    highlight(parts: readonly PartName[]) {
      for (const m of meshes) {
        const on = parts.includes(m.part);
        m.material.emissiveIntensity = on ? 0.07 : 0;
        m.outline.set(on ? [m.part] : []);
      }
    },
    inspectBones() {
      const rotations: Record<string, [number, number, number, number]> = {};
      const positions: Record<string, [number, number, number]> = {};
      const q = new THREE.Quaternion();
      for (let j = 0; j < JOINT_COUNT; j++) {
        const b = bones[j]!;
        rotations[b.name] = b.getWorldQuaternion(q).toArray() as [number, number, number, number];
        // Bone j sits at joint PARENT[j]; joint j is the far end of its segment.
        const p = PARENT[j]!;
        const local =
          p < 0
            ? new THREE.Vector3()
            : new THREE.Vector3(...REST_POSITION[j]!).sub(new THREE.Vector3(...REST_POSITION[p]!));
        positions[b.name] = local.applyMatrix4(b.matrixWorld).toArray() as [number, number, number];
      }
      return { rotations, positions };
    },
    dispose() {
      for (const m of meshes) {
        m.outline.dispose();
        m.mesh.geometry.dispose();
        m.material.dispose();
      }
      face.dispose();
      skeleton.dispose();
      object.removeFromParent();
    },
  };
}

/** Eyes with a catch-light, brows, a small nose and a smile: plain meshes riding on the head bone. */
function buildFace(headBone: THREE.Bone): { eyes: THREE.Object3D[]; dispose: () => void } {
  const origin = REST_POSITION[J.Neck]!; // the head bone sits at the neck joint
  const c = HEAD_CENTER;
  const r = HEAD_RADII;
  const onSurface = (dx: number, dy: number, lift: number): { pos: THREE.Vector3; normal: THREE.Vector3 } => {
    const z = r[2] * Math.sqrt(Math.max(0, 1 - (dx / r[0]) ** 2 - (dy / r[1]) ** 2));
    const normal = new THREE.Vector3(dx / r[0] ** 2, dy / r[1] ** 2, z / r[2] ** 2).normalize();
    const pos = new THREE.Vector3(c[0] + dx, c[1] + dy, c[2] + z)
      .addScaledVector(normal, lift)
      .sub(new THREE.Vector3(...origin));
    return { pos, normal };
  };
  const disposables: { dispose: () => void }[] = [];
  const mat = (color: THREE.ColorRepresentation, roughness = 0.5): THREE.MeshStandardMaterial => {
    const m = new THREE.MeshStandardMaterial({ color, roughness });
    disposables.push(m);
    return m;
  };
  const place = (
    geo: THREE.BufferGeometry,
    material: THREE.Material,
    dx: number,
    dy: number,
    lift: number,
    roll = 0,
  ): THREE.Mesh => {
    disposables.push(geo);
    const m = new THREE.Mesh(geo, material);
    const { pos, normal } = onSurface(dx, dy, lift);
    m.position.copy(pos);
    m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), normal);
    m.rotateZ(roll);
    m.castShadow = false;
    headBone.add(m);
    return m;
  };
  const eyeMat = mat(0x2a2220, 0.25);
  const lightMat = new THREE.MeshBasicMaterial({ color: 0xffffff });
  disposables.push(lightMat);
  const browMat = mat(new THREE.Color().setRGB(...PALETTE.hair, THREE.LinearSRGBColorSpace));
  const mouthMat = mat(0xb8524c, 0.45);
  const noseMat = mat(0xe8b593, 0.6);
  const eyes: THREE.Object3D[] = [];
  for (const s of [1, -1]) {
    const eye = place(
      new THREE.SphereGeometry(1, 20, 14).scale(0.0105, 0.0145, 0.005),
      eyeMat,
      s * 0.034,
      -0.004,
      -0.001,
    );
    const glint = new THREE.Mesh(new THREE.SphereGeometry(0.0032, 10, 8), lightMat);
    disposables.push(glint.geometry);
    glint.position.set(0.0035, 0.005, 0.004);
    eye.add(glint);
    eyes.push(eye);
    place(
      new THREE.TorusGeometry(0.019, 0.0028, 6, 16, 1.3).rotateZ(Math.PI / 2 - 0.65),
      browMat,
      s * 0.036,
      0.018,
      0.0,
      s * -0.08,
    );
  }
  place(new THREE.SphereGeometry(1, 14, 10).scale(0.011, 0.012, 0.009), noseMat, 0, -0.026, -0.003);
  place(new THREE.TorusGeometry(0.021, 0.0034, 8, 20, 1.9).rotateZ(-Math.PI / 2 - 0.95), mouthMat, 0, -0.036, -0.001);
  return { eyes, dispose: () => disposables.forEach((d) => d.dispose()) };
}

export type { V3 };
