/*
 * The 3D stage: the avatar (built-in or VRM), the ghost of the raw input, lights, floor and camera.
 *
 *   createStage(canvas: HTMLCanvasElement, opts?: StageOptions): Stage
 *   interface Stage {
 *     setPose(pose: AvatarPose): void;             // output pose, drives the avatar
 *     setGhost(pose: AvatarPose | null): void;      // raw input as a ghost (null hides it)
 *     setGhostMode(mode: 'overlay' | 'side' | 'off'): void;
 *     loadVrm(data: ArrayBuffer, name?: string): Promise<void>;  // throws DecorumError on bad files;
 *                                                               // the previous avatar stays
 *     useDefaultAvatar(): void;
 *     highlightParts(flagged: PartName[]): void;    // outline + tint of the replaced parts ([] clears)
 *     setOutlines(on: boolean): void;               // whether that outline + tint is drawn at all (staff
 *                                                   // see it; a store's customers never: kiosk mode)
 *     resize(w: number, h: number): void;           // CSS pixels; the stage applies devicePixelRatio
 *     render(): void;                               // call from requestAnimationFrame
 *     dispose(): void;
 *     inspect(): StageInspection;                   // for tests and debugging
 *   }
 *   interface AvatarPose { features: Float32Array(75); root: RootTransform; boneLengths?: ArrayLike<number> }
 *
 * Poses arrive at 30 fps; interpolate between them with interpolatePose (./interpolate.ts) and call
 * setPose every display frame. Before the first pose the avatar stands relaxed.
 */
import * as THREE from 'three';
import {
  type BoneFrames,
  decodePose,
  DEFAULT_BONE_LENGTH,
  FEATURE_SIZE,
  JOINT_COUNT,
  type PartName,
} from '../../core/index.js';
import { createDefaultAvatar } from '../avatar/default-avatar.js';
import type { Avatar, AvatarPose } from '../avatar/avatar-types.js';
import { loadVrmAvatar } from '../avatar/vrm-avatar.js';
import { buildEnvironment } from './environment.js';
import { Ghost } from './ghost.js';
import { Anchor, FloorTracker, flattenPlantedFeet, lowestFootJoint, performerLegLength } from './placement.js';
import { armsDownPose } from './poses.js';

export type { AvatarPose } from '../avatar/avatar-types.js';
export { interpolatePose } from './interpolate.js';

export type GhostMode = 'overlay' | 'side' | 'off';

export interface StageOptions {
  /** Follow the performer's steps around the stage's mark (scaled to the avatar). Default true. */
  followRoot?: boolean;
  /** Upper bound on the device pixel ratio used (default 2). */
  maxPixelRatio?: number;
  /** Keep the drawing buffer after compositing, for reading pixels back (tests). Default false. */
  preserveDrawingBuffer?: boolean;
  /** Time constant of the camera's easing into a new framing, seconds (0 snaps). Default 0.35. */
  cameraEase?: number;
}

export interface StageInspection {
  avatar: { kind: 'default' | 'vrm'; name: string; height: number; legLength: number };
  /** World rotations [x, y, z, w] of the avatar's humanoid bones (our joint names or VRM bone names). */
  bones: Record<string, [number, number, number, number]>;
  /** World positions of the same joints, metres. */
  joints: Record<string, [number, number, number]>;
  /** Lowest sole of the avatar, world Y (0 is the floor). */
  soleY: number;
  avatarPosition: [number, number, number];
  ghostVisible: boolean;
  ghostMode: GhostMode;
  highlighted: PartName[];
  /** Whether replaced parts are outlined and tinted (setOutlines). */
  outlines: boolean;
  /** The parts the avatar draws outlined and tinted now: `highlighted`, or none with outlines off. */
  outlined: PartName[];
}

export interface Stage {
  setPose(pose: AvatarPose): void;
  setGhost(pose: AvatarPose | null): void;
  setGhostMode(mode: GhostMode): void;
  loadVrm(data: ArrayBuffer, name?: string): Promise<void>;
  useDefaultAvatar(): void;
  highlightParts(flagged: readonly PartName[]): void;
  setOutlines(on: boolean): void;
  resize(w: number, h: number): void;
  render(): void;
  dispose(): void;
  inspect(): StageInspection;
  /** What three's renderer holds on the GPU now (a copy of renderer.info; read-only, for soak checks). */
  renderInfo(): StageRenderInfo;
}

/** three's renderer.info: GPU objects in use (geometries own the vertex and index buffers). */
export interface StageRenderInfo {
  textures: number;
  geometries: number;
  programs: number;
  /** Draw calls and triangles of the last frame drawn. */
  calls: number;
  triangles: number;
}

const FOV = 26;
const ELEVATION = THREE.MathUtils.degToRad(7);

export function createStage(canvas: HTMLCanvasElement, opts: StageOptions = {}): Stage {
  const followRoot = opts.followRoot ?? true;
  const renderer = new THREE.WebGLRenderer({
    canvas,
    antialias: true,
    powerPreference: 'high-performance',
    preserveDrawingBuffer: opts.preserveDrawingBuffer ?? false,
  });
  renderer.setPixelRatio(Math.min(globalThis.devicePixelRatio || 1, opts.maxPixelRatio ?? 2));
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(FOV, 1, 0.1, 60);
  const env = buildEnvironment(renderer, scene);

  let avatar: Avatar = createDefaultAvatar();
  scene.add(avatar.object);
  const ghost = new Ghost();
  scene.add(ghost.object);
  let ghostMode: GhostMode = 'overlay';
  let pose: AvatarPose = armsDownPose();
  let ghostPose: AvatarPose | null = null;
  let highlighted: PartName[] = [];
  let outlines = true;
  const outlined = (): PartName[] => (outlines ? highlighted : []);
  let loadSeq = 0;
  let disposed = false;

  const frames: BoneFrames = new Array(JOINT_COUNT);
  const positions = new Float64Array(FEATURE_SIZE);
  const ghostPositions = new Float64Array(FEATURE_SIZE);
  const floor = new FloorTracker();
  const ghostFloor = new FloorTracker();
  const anchor = new Anchor();
  const ghostAnchor = new Anchor();
  let lastPoseAt = 0;

  // Camera: a goal computed from the avatar's size and the viewport, approached smoothly.
  const goalTarget = new THREE.Vector3();
  const goalEye = new THREE.Vector3();
  const target = new THREE.Vector3();
  let aspect = 1;
  let cameraSnapped = false;
  let lastRender = 0;

  const sideGap = (): number => 0.62 * avatar.height;
  const baseX = (): number => (ghostMode === 'side' && ghostPose ? -sideGap() / 2 : 0);

  function frame(): void {
    const H = avatar.height;
    const side = ghostMode === 'side' && ghostPose !== null;
    const wFrame = 0.95 * H + (side ? sideGap() : 0);
    const hFrame = 1.24 * H;
    const t = Math.tan(THREE.MathUtils.degToRad(FOV / 2));
    const dist = Math.max(hFrame / 2 / t, wFrame / 2 / (t * aspect));
    goalTarget.set(0, 0.565 * H, 0);
    goalEye.set(0, goalTarget.y + dist * Math.sin(ELEVATION), dist * Math.cos(ELEVATION));
  }

  function placeAvatar(dt: number): void {
    const L = pose.boneLengths ?? DEFAULT_BONE_LENGTH;
    decodePose(pose.features, pose.root, L, positions, frames);
    const lift = (floor.elevation(lowestFootJoint(positions), dt) * avatar.legLength) / performerLegLength(L);
    flattenPlantedFeet(frames, positions, floor.level ?? -Infinity);
    avatar.applyFrames(frames);
    const scale = avatar.legLength / performerLegLength(L);
    const [dx, dz] = followRoot ? anchor.offset(pose.root.position[0], pose.root.position[2], scale) : [0, 0];
    const o = avatar.object;
    o.position.set(baseX() + dx, 0, dz);
    o.updateMatrixWorld(true);
    o.position.y = lift - avatar.lowestSole();
    o.updateMatrixWorld(true);
  }

  function placeGhost(dt: number): void {
    const show = ghostPose !== null && ghostMode !== 'off';
    ghost.object.visible = show;
    if (!show || !ghostPose) return;
    const L = ghostPose.boneLengths ?? DEFAULT_BONE_LENGTH;
    decodePose(ghostPose.features, ghostPose.root, L, ghostPositions);
    const scale = avatar.legLength / performerLegLength(L);
    const r = ghostPose.root.position;
    const [dx, dz] = followRoot ? ghostAnchor.offset(r[0], r[2], scale) : [0, 0];
    const low = lowestFootJoint(ghostPositions);
    const lift = ghostFloor.elevation(low, dt) * scale;
    const bx = (ghostMode === 'side' ? sideGap() / 2 : 0) + dx;
    const by = lift + 0.035 * scale - (low - r[1]) * scale;
    for (let j = 0; j < JOINT_COUNT; j++) {
      ghostPositions[j * 3] = (ghostPositions[j * 3]! - r[0]) * scale + bx;
      ghostPositions[j * 3 + 1] = (ghostPositions[j * 3 + 1]! - r[1]) * scale + by;
      ghostPositions[j * 3 + 2] = (ghostPositions[j * 3 + 2]! - r[2]) * scale + dz;
    }
    ghost.update(ghostPositions, Math.max(0.6, avatar.height / 1.75));
  }

  function swapAvatar(next: Avatar): void {
    avatar.dispose();
    avatar = next;
    scene.add(avatar.object);
    floor.reset();
    placeAvatar(1 / 30);
    placeGhost(1 / 30);
    avatar.highlight(outlined());
    frame();
  }

  const now = (): number => globalThis.performance?.now() ?? 0;
  const sinceLastPose = (): number => {
    const t = now();
    const dt = lastPoseAt ? Math.min(0.1, Math.max(0, (t - lastPoseAt) / 1000)) : 1 / 30;
    lastPoseAt = t;
    return dt;
  };

  placeAvatar(1 / 30);
  frame();

  return {
    setPose(p) {
      pose = p;
      placeAvatar(sinceLastPose());
    },
    setGhost(p) {
      const wasShown = ghostPose !== null;
      ghostPose = p;
      if (p === null) ghostFloor.reset();
      placeGhost(1 / 60);
      if (wasShown !== (p !== null) && ghostMode === 'side') {
        placeAvatar(0);
        frame();
      }
    },
    setGhostMode(mode) {
      ghostMode = mode;
      placeAvatar(0);
      placeGhost(0);
      frame();
    },
    async loadVrm(data, name = 'avatar.vrm') {
      const seq = ++loadSeq;
      const next = await loadVrmAvatar(data, name);
      if (disposed || seq !== loadSeq) {
        next.dispose();
        return;
      }
      swapAvatar(next);
    },
    useDefaultAvatar() {
      loadSeq++;
      if (avatar.kind === 'default') return;
      swapAvatar(createDefaultAvatar());
    },
    highlightParts(flagged) {
      highlighted = [...flagged];
      avatar.highlight(outlined());
    },
    setOutlines(on) {
      outlines = on;
      avatar.highlight(outlined());
    },
    resize(w, h) {
      renderer.setSize(Math.max(1, w), Math.max(1, h), false);
      aspect = Math.max(1, w) / Math.max(1, h);
      camera.aspect = aspect;
      camera.updateProjectionMatrix();
      frame();
    },
    render() {
      if (disposed) return;
      const t = now();
      const dt = lastRender ? Math.min(0.1, (t - lastRender) / 1000) : 0;
      lastRender = t;
      avatar.update(dt);
      // The camera drifts after the avatar when it walks, and eases into a new framing.
      const ease = opts.cameraEase ?? 0.35;
      const k = cameraSnapped && ease > 0 ? 1 - Math.exp(-dt / ease) : 1;
      const follow = avatar.object.position.x - baseX();
      const tgt = goalTarget.clone().add(new THREE.Vector3(followRoot ? follow * 0.6 : 0, 0, 0));
      target.lerp(tgt, k);
      camera.position.lerp(goalEye.clone().add(new THREE.Vector3(tgt.x, 0, 0)), k);
      camera.lookAt(target);
      cameraSnapped = true;
      const center = new THREE.Vector3(avatar.object.position.x, 0, avatar.object.position.z);
      if (ghost.object.visible && ghostMode === 'side') center.x += sideGap() / 2;
      env.follow(
        center,
        avatar.height * (ghostMode === 'side' && ghost.object.visible ? 1.3 : 0.9),
        avatar.object.position,
        avatar.height,
      );
      renderer.render(scene, camera);
    },
    dispose() {
      disposed = true;
      avatar.dispose();
      ghost.dispose();
      env.dispose();
      renderer.dispose();
    },
    renderInfo() {
      const i = renderer.info;
      return {
        textures: i.memory.textures,
        geometries: i.memory.geometries,
        programs: i.programs?.length ?? 0,
        calls: i.render.calls,
        triangles: i.render.triangles,
      };
    },
    inspect() {
      const p = avatar.object.position;
      const b = avatar.inspectBones();
      return {
        avatar: { kind: avatar.kind, name: avatar.name, height: avatar.height, legLength: avatar.legLength },
        bones: b.rotations,
        joints: b.positions,
        soleY: avatar.lowestSole(),
        avatarPosition: [p.x, p.y, p.z],
        ghostVisible: ghost.object.visible,
        ghostMode,
        highlighted: [...highlighted],
        outlines,
        outlined: [...outlined()],
      };
    },
  };
}
