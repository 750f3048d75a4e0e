/*
 * Dev page for the stage: `npx vite`, then /src/app/stage/dev.html?pose=bow&avatar=vrm1&ghost=side&
 * ghostPose=laban&highlight=right_arm&clean=1. Poses: tpose, armsdown, bow, wave, laban (a frame of a
 * real Labanotation recording, &frame=N), play (loops the recording). Exposes window.decorumDev for
 * the browser tests.
 */
import {
  encodePose,
  FEATURE_SIZE,
  JOINT_COUNT,
  medianBoneLengths,
  PART_NAMES,
  type PartName,
  type Recording,
} from '../../core/index.js';
import { readKinectReaderCsvText } from '../../io/index.js';
import type { AvatarPose } from '../avatar/avatar-types.js';
import { interpolatePose } from './interpolate.js';
import { armsDownPose, bowPose, kneeUpPose, tPose, wavePose } from './poses.js';
import type { GhostMode } from './stage.js';
import { createStage } from './stage.js';

const q = new URLSearchParams(location.search);
if (q.get('clean')) document.body.classList.add('clean');
const canvas = document.getElementById('stage') as HTMLCanvasElement;
const stage = createStage(canvas, {
  preserveDrawingBuffer: true,
  ...(q.get('ease') ? { cameraEase: Number(q.get('ease')) } : {}),
});
const fitCanvas = (): void => stage.resize(canvas.clientWidth, canvas.clientHeight);
fitCanvas();
addEventListener('resize', fitCanvas);

const SAMPLE = q.get('sample') ?? 'Ges01_wavehand';
let recording: Recording | null = null;
let recLengths: Float64Array | null = null;
async function loadRecording(): Promise<void> {
  if (recording) return;
  const text = await (await fetch(`/samples/labanotation/${SAMPLE}.csv`)).text();
  recording = readKinectReaderCsvText(text, `${SAMPLE}.csv`);
  recLengths = medianBoneLengths(recording.positions, recording.present, recording.frameCount);
}
function recordingPose(i: number): AvatarPose {
  const rec = recording!;
  const f = Math.max(0, Math.min(rec.frameCount - 1, i));
  const features = new Float32Array(FEATURE_SIZE);
  const root = encodePose(rec.positions.subarray(f * JOINT_COUNT * 3, (f + 1) * JOINT_COUNT * 3), features);
  return { features, root, boneLengths: recLengths! };
}

async function poseByName(name: string): Promise<AvatarPose> {
  switch (name) {
    case 'tpose':
      return tPose();
    case 'bow':
      return bowPose();
    case 'wave':
      return wavePose();
    case 'kneeup':
      return kneeUpPose();
    case 'laban':
      await loadRecording();
      return recordingPose(Number(q.get('frame') ?? 60));
    default:
      return armsDownPose();
  }
}

let playing = false;
let playStart = 0;
async function setPose(name: string): Promise<void> {
  playing = name === 'play';
  if (playing) {
    await loadRecording();
    playStart = performance.now();
    return;
  }
  const p = await poseByName(name);
  p.root.heading += Number(q.get('heading') ?? 0);
  stage.setPose(p);
}

async function setAvatar(name: string): Promise<void> {
  const msg = document.getElementById('msg')!;
  msg.textContent = '';
  if (name === 'default') return stage.useDefaultAvatar();
  const file = name === 'vrm0' ? 'test-avatar-0.x.vrm' : 'test-avatar-1.0.vrm';
  try {
    await stage.loadVrm(await (await fetch(`/tests/fixtures/vrm/${file}`)).arrayBuffer(), file);
  } catch (e) {
    msg.textContent = (e as Error).message;
    throw e;
  }
}

let lastFrameTime = 0;
function loop(t: number): void {
  if (playing && recording) {
    const pos = ((t - playStart) / 1000) * 30;
    const n = recording.frameCount;
    const i = Math.floor(pos) % n;
    const p = interpolatePose(recordingPose(i), recordingPose((i + 1) % n), pos - Math.floor(pos));
    stage.setPose(p);
    if (ghostFromPlay) stage.setGhost(p);
  }
  stage.render();
  lastFrameTime = t;
  requestAnimationFrame(loop);
}
let ghostFromPlay = false;

const bar = document.getElementById('bar')!;
const button = (label: string, fn: () => unknown): void => {
  const b = document.createElement('button');
  b.textContent = label;
  b.onclick = () => void fn();
  bar.append(b);
};
for (const p of ['tpose', 'armsdown', 'bow', 'wave', 'kneeup', 'laban', 'play']) button(p, () => setPose(p));
for (const a of ['default', 'vrm1', 'vrm0']) button(a, () => setAvatar(a));
for (const g of ['overlay', 'side', 'off'] as GhostMode[]) button(`ghost ${g}`, () => stage.setGhostMode(g));
button('highlight right arm', () => stage.highlightParts(['right_arm']));
button('clear highlight', () => stage.highlightParts([]));

async function start(): Promise<void> {
  if (q.get('avatar') && q.get('avatar') !== 'default') await setAvatar(q.get('avatar')!);
  await setPose(q.get('pose') ?? 'armsdown');
  const gp = q.get('ghostPose');
  if (gp) {
    ghostFromPlay = gp === 'play';
    if (!ghostFromPlay) stage.setGhost(await poseByName(gp));
  }
  stage.setGhostMode((q.get('ghost') as GhostMode | null) ?? 'overlay');
  const hl = (q.get('highlight') ?? '')
    .split(',')
    .filter((p): p is PartName => (PART_NAMES as readonly string[]).includes(p));
  stage.highlightParts(hl);
  requestAnimationFrame(loop);
}

declare global {
  interface Window {
    decorumDev: {
      stage: typeof stage;
      ready: Promise<void>;
      poses: {
        tPose: typeof tPose;
        armsDownPose: typeof armsDownPose;
        bowPose: typeof bowPose;
        wavePose: typeof wavePose;
      };
      lastFrameTime: () => number;
      setAvatar: typeof setAvatar;
      setPose: typeof setPose;
    };
  }
}
window.decorumDev = {
  stage,
  ready: start(),
  poses: { tPose, armsDownPose, bowPose, wavePose },
  lastFrameTime: () => lastFrameTime,
  setAvatar,
  setPose,
};
