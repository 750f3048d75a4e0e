import { readFileSync } from 'node:fs';
import { mkdtempSync, rmSync } from 'node:fs';
import { createServer as netServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium, type BrowserContext, type Page } from 'playwright-core';
import { createServer, type ViteDevServer } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePose } from '../../src/core/features/pose-features.js';
import type { Quat } from '../../src/core/math/quat.js';
import { angleBetween, fromRotationVector } from '../../src/core/math/quat.js';
import { FEATURE_SIZE, J } from '../../src/core/skeleton/joints.js';
import { DEFAULT_BONE_LENGTH } from '../../src/core/skeleton/rest.js';
import type { AvatarPose } from '../../src/app/avatar/avatar-types.js';
import { interpolatePose } from '../../src/app/stage/interpolate.js';
import { armsDownPose, bowPose, kneeUpPose, tPose, wavePose } from '../../src/app/stage/poses.js';
import type { StageInspection } from '../../src/app/stage/stage.js';
import { CHROMIUM_FLAGS } from './helpers/app.js';
import { decodePng, type Image } from './helpers/png.js';

/**
 * The stage on its own, in real Chromium: the dev page (src/app/stage/dev.html) served by a vite dev
 * server started here, driven through window.decorumDev. Checks what a person would see (pixels), that
 * VRM avatars of other proportions follow our bone directions, stand on the floor and survive bad files.
 */
const root = new URL('../..', import.meta.url).pathname;
const fixture = (name: string): Buffer => readFileSync(join(root, 'tests/fixtures/vrm', name));

let server: ViteDevServer;
let context: BrowserContext;
let page: Page;
let userDir: string;
let origin: string;
const offOrigin: string[] = [];
const pageErrors: string[] = [];

function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const s = netServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const a = s.address();
      const port = typeof a === 'object' && a ? a.port : 0;
      s.close(() => resolve(port));
    });
  });
}

beforeAll(async () => {
  const port = await freePort();
  // Its own dependency cache, so another dev server on this tree cannot re-optimise under our feet; no
  // HMR, so edits elsewhere in the tree do not reload the page mid-test.
  server = await createServer({
    root,
    logLevel: 'warn',
    cacheDir: join(root, 'node_modules/.vite-avatar-e2e'),
    server: { host: '127.0.0.1', port, strictPort: true, hmr: false, watch: null },
  });
  await server.listen();
  origin = `http://127.0.0.1:${port}`;
  userDir = mkdtempSync(join(tmpdir(), 'decorum-stage-'));
  context = await chromium.launchPersistentContext(userDir, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: CHROMIUM_FLAGS,
    viewport: { width: 480, height: 540 },
  });
  await context.route('**/*', async (route) => {
    const u = route.request().url();
    if (u.startsWith(origin) || u.startsWith('data:') || u.startsWith('blob:')) await route.continue();
    else {
      offOrigin.push(u);
      await route.abort('blockedbyclient');
    }
  });
  page = context.pages()[0] ?? (await context.newPage());
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await page.goto(`${origin}/src/app/stage/dev.html?clean=1&ease=0&pose=armsdown`, { timeout: 180_000 });
  await page.waitForFunction(() => window.decorumDev !== undefined, null, { timeout: 120_000 });
  await page.evaluate(() => window.decorumDev.ready);
  await frames(3);
});

afterAll(async () => {
  await context?.close();
  await server?.close();
  if (userDir) rmSync(userDir, { recursive: true, force: true });
});

/** Lets the page's requestAnimationFrame loop draw n frames. */
async function frames(n: number): Promise<void> {
  await page.evaluate(async (k) => {
    for (let i = 0; i < k; i++) await new Promise((r) => requestAnimationFrame(() => r(null)));
  }, n);
}

async function show(pose: AvatarPose): Promise<StageInspection> {
  await page.evaluate(
    ([features, position, heading]) => {
      window.decorumDev.stage.setPose({ features: new Float32Array(features), root: { position, heading } });
    },
    [Array.from(pose.features), pose.root.position, pose.root.heading] as const,
  );
  await frames(2);
  return page.evaluate(() => window.decorumDev.stage.inspect());
}

async function loadVrm(name: string): Promise<void> {
  const bytes = [...fixture(name)];
  await page.evaluate(async ([b, n]) => window.decorumDev.stage.loadVrm(new Uint8Array(b).buffer, n), [
    bytes,
    name,
  ] as const);
  await frames(2);
}

async function canvasImage(): Promise<Image> {
  return decodePng(await page.screenshot());
}

/** Share of pixels matching a colour test. */
function share(img: Image, test: (r: number, g: number, b: number) => boolean, x0 = 0, x1 = img.width): number {
  let n = 0;
  let all = 0;
  for (let y = 0; y < img.height; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * img.width + x) * 4;
      all++;
      if (test(img.data[i]!, img.data[i + 1]!, img.data[i + 2]!)) n++;
    }
  }
  return n / all;
}

/** Our bone direction (world, unit) for the segment PARENT[j] -> j of a pose. */
function ourDirection(pose: AvatarPose, parent: number, child: number): number[] {
  const p = decodePose(pose.features, pose.root, DEFAULT_BONE_LENGTH);
  const d = [0, 1, 2].map((k) => p[child * 3 + k]! - p[parent * 3 + k]!);
  const l = Math.hypot(d[0]!, d[1]!, d[2]!);
  return d.map((x) => x / l);
}

function direction(joints: StageInspection['joints'], from: string, to: string): number[] {
  const a = joints[from]!;
  const b = joints[to]!;
  const d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  const l = Math.hypot(d[0]!, d[1]!, d[2]!);
  return d.map((x) => x / l);
}

const degreesBetween = (a: number[], b: number[]): number =>
  (Math.acos(Math.min(1, a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!)) * 180) / Math.PI;

const rotationChange = (a: StageInspection, b: StageInspection, bone: string): number =>
  angleBetween(a.bones[bone]! as Quat, b.bones[bone]! as Quat);

describe('the stage in Chromium', () => {
  it('draws the built-in avatar standing on a lit floor, not a blank canvas', async () => {
    const info = await show(armsDownPose());
    expect(info.avatar.kind).toBe('default');
    expect(info.avatar.height).toBeGreaterThan(1.6);
    expect(Math.abs(info.soleY)).toBeLessThan(1e-3);
    const img = await canvasImage();
    const bg = [img.data[0]!, img.data[1]!, img.data[2]!];
    const differs = share(img, (r, g, b) => Math.abs(r - bg[0]!) + Math.abs(g - bg[1]!) + Math.abs(b - bg[2]!) > 60);
    expect(differs).toBeGreaterThan(0.04);
    // The navy uniform jacket is there.
    expect(share(img, (r, _g, b) => b > r + 40 && b > 70 && r < 90)).toBeGreaterThan(0.01);
    // The floor carries a shadow: the lower part of the frame has pixels darker than the background.
    const lower = decodeRows(img, Math.floor(img.height * 0.85), img.height);
    expect(share(lower, (r, g, b) => r + g + b < bg[0]! + bg[1]! + bg[2]! - 90)).toBeGreaterThan(0.005);
  });

  it('moves the built-in avatar between poses and keeps its soles on the floor', async () => {
    const t = await show(tPose());
    const down = await show(armsDownPose());
    const bow = await show(bowPose());
    expect(rotationChange(t, down, 'ElbowLeft')).toBeGreaterThan(1.0);
    expect(rotationChange(down, bow, 'SpineMid')).toBeGreaterThan(0.25);
    for (const s of [t, down, bow]) expect(Math.abs(s.soleY)).toBeLessThan(1e-3);
    // The built-in skeleton is ours, so its bone directions are exactly the pose's.
    const wave = wavePose();
    const w = await show(wave);
    expect(
      degreesBetween(direction(w.joints, 'ElbowRight', 'WristRight'), ourDirection(wave, J.ElbowRight, J.WristRight)),
    ).toBeLessThan(0.5);
  });

  it('sets a foot that stands on the floor flat, and leaves a raised foot as tracked', async () => {
    const p = armsDownPose();
    p.features[J.FootLeft * 3] = 0.45; // toes 26 degrees down, as depth cameras report standing feet
    const planted = await show(p);
    expect(angleBetween(planted.bones.FootLeft! as Quat, [0, 0, 0, 1])).toBeLessThan(0.01);
    const k = kneeUpPose();
    k.features[J.FootRight * 3] = 0.45;
    const raised = await show(k);
    const shin = fromRotationVector([k.features[J.KneeRight * 3]! + k.features[J.AnkleRight * 3]!, 0, 0]);
    const tracked = angleBetween(raised.bones.FootRight! as Quat, shin);
    expect(tracked).toBeCloseTo(0.45, 2);
  });

  it('loads the generated VRM 1.0, retargets our bone directions onto its proportions and moves it', async () => {
    await loadVrm('test-avatar-1.0.vrm');
    const a = await show(armsDownPose());
    expect(a.avatar.kind).toBe('vrm');
    expect(a.avatar.name).toBe('Decorum test robot');
    expect(a.avatar.legLength / a.avatar.height).toBeLessThan(0.42); // shorter legs than ours (0.5)
    const wave = wavePose();
    const b = await show(wave);
    expect(rotationChange(a, b, 'rightUpperArm')).toBeGreaterThan(0.5);
    expect(rotationChange(a, b, 'rightLowerArm')).toBeGreaterThan(1.0);
    expect(
      degreesBetween(direction(b.joints, 'rightLowerArm', 'rightHand'), ourDirection(wave, J.ElbowRight, J.WristRight)),
    ).toBeLessThan(2);
    expect(
      degreesBetween(
        direction(b.joints, 'rightUpperArm', 'rightLowerArm'),
        ourDirection(wave, J.ShoulderRight, J.ElbowRight),
      ),
    ).toBeLessThan(2);
    const knee = kneeUpPose();
    const k = await show(knee);
    expect(
      degreesBetween(
        direction(k.joints, 'rightUpperLeg', 'rightLowerLeg'),
        ourDirection(knee, J.HipRight, J.KneeRight),
      ),
    ).toBeLessThan(2);
    expect(
      degreesBetween(direction(k.joints, 'rightLowerLeg', 'rightFoot'), ourDirection(knee, J.KneeRight, J.AnkleRight)),
    ).toBeLessThan(2);
    for (const s of [a, b, k]) expect(Math.abs(s.soleY)).toBeLessThan(1e-3);
    const img = await canvasImage();
    expect(
      share(img, (r, g, bb) => r > 190 && g > 190 && bb > 190 && Math.abs(r - bb) < 25 && r < 250),
    ).toBeGreaterThan(0.01);
  });

  it('faces VRM 0.x avatars the right way (rotateVRM0) and retargets them the same', async () => {
    await loadVrm('test-avatar-0.x.vrm');
    const wave = wavePose();
    const s = await show(wave);
    expect(s.avatar.name).toBe('Decorum test robot (VRM 0.x)');
    // The avatar's left hand is at +X (our convention) after the half turn.
    const t = await show(tPose());
    expect(t.joints.leftHand![0]).toBeGreaterThan(0.4);
    const w = await show(wave);
    expect(
      degreesBetween(direction(w.joints, 'rightLowerArm', 'rightHand'), ourDirection(wave, J.ElbowRight, J.WristRight)),
    ).toBeLessThan(2);
    expect(Math.abs(w.soleY)).toBeLessThan(1e-3);
  });

  it('lifts the avatar when the performer jumps, scaled to its legs', async () => {
    const p = armsDownPose();
    for (let i = 0; i < 5; i++) await show(p);
    const base = await show(p);
    const up: AvatarPose = {
      ...p,
      root: { position: [p.root.position[0], p.root.position[1] + 0.3, p.root.position[2]], heading: 0 },
    };
    const jump = await show(up);
    const scale =
      jump.avatar.legLength /
      (0.5 * DEFAULT_BONE_LENGTH[J.HipLeft]! +
        DEFAULT_BONE_LENGTH[J.KneeLeft]! +
        DEFAULT_BONE_LENGTH[J.AnkleLeft]! +
        0.08);
    expect(jump.avatarPosition[1] - base.avatarPosition[1]).toBeCloseTo((0.3 - 0.02) * scale, 2);
    const back = await show(p);
    expect(Math.abs(back.soleY)).toBeLessThan(1e-3);
  });

  it('rejects bad files with a clear DecorumError and keeps the current avatar', async () => {
    const before = await page.evaluate(() => window.decorumDev.stage.inspect().avatar.name);
    const garbage = await page.evaluate(async () => {
      try {
        await window.decorumDev.stage.loadVrm(new TextEncoder().encode('hello, not a model').buffer, 'notes.vrm');
        return 'loaded';
      } catch (e) {
        return `${(e as Error).name}: ${(e as Error).message}`;
      }
    });
    expect(garbage).toMatch(/^DecorumError: notes\.vrm: not a VRM avatar/);
    const plain = [...plainGlb(fixture('test-avatar-1.0.vrm'))];
    const noVrm = await page.evaluate(async (b) => {
      try {
        await window.decorumDev.stage.loadVrm(new Uint8Array(b).buffer, 'plain.glb');
        return 'loaded';
      } catch (e) {
        return `${(e as Error).name}: ${(e as Error).message}`;
      }
    }, plain);
    expect(noVrm).toMatch(/^DecorumError: plain\.glb: .*not a VRM avatar/);
    const truncated = [...fixture('test-avatar-1.0.vrm').subarray(0, 4000)];
    const cut = await page.evaluate(async (b) => {
      try {
        await window.decorumDev.stage.loadVrm(new Uint8Array(b).buffer, 'cut.vrm');
        return 'loaded';
      } catch (e) {
        return `${(e as Error).name}: ${(e as Error).message}`;
      }
    }, truncated);
    expect(cut).toMatch(/^DecorumError: cut\.vrm: /);
    await frames(2);
    expect(await page.evaluate(() => window.decorumDev.stage.inspect().avatar.name)).toBe(before);
  });

  it('shows the raw input as a ghost beside the avatar, and outlines flagged parts', async () => {
    await page.evaluate(() => window.decorumDev.stage.useDefaultAvatar());
    await show(armsDownPose());
    const raw = wavePose();
    await page.evaluate(
      ([f, position]) => {
        const s = window.decorumDev.stage;
        s.setGhost({ features: new Float32Array(f), root: { position, heading: 0 } });
        s.setGhostMode('side');
      },
      [Array.from(raw.features), raw.root.position] as const,
    );
    await frames(2);
    const img = await canvasImage();
    const ghostBlue = (r: number, g: number, b: number): boolean => b > r + 45 && b > 170 && g > r + 10;
    const half = Math.floor(img.width / 2);
    expect(share(img, ghostBlue, half, img.width)).toBeGreaterThan(0.008);
    expect(share(img, ghostBlue, 0, half)).toBeLessThan(0.002);
    await page.evaluate(() => window.decorumDev.stage.setGhostMode('off'));
    await frames(2);
    expect(share(await canvasImage(), ghostBlue)).toBeLessThan(0.001);
    expect(await page.evaluate(() => window.decorumDev.stage.inspect().ghostVisible)).toBe(false);

    const amber = (r: number, g: number, b: number): boolean => r > 200 && g > 120 && g < 210 && b < 130;
    const plainShare = share(await canvasImage(), amber);
    await page.evaluate(() => window.decorumDev.stage.highlightParts(['right_arm']));
    await frames(2);
    const lit = share(await canvasImage(), amber);
    expect(lit).toBeGreaterThan(plainShare + 0.001);
    await page.evaluate(() => window.decorumDev.stage.highlightParts([]));
    await frames(2);
    expect(share(await canvasImage(), amber)).toBeLessThanOrEqual(plainShare + 0.0002);
  });

  it('made no request outside its origin and threw no page errors', () => {
    expect(offOrigin).toEqual([]);
    expect(pageErrors).toEqual([]);
  });
});

describe('interpolatePose', () => {
  it('slerps each joint and takes the short way round for the heading', () => {
    const a = armsDownPose();
    const b = tPose();
    a.root.heading = Math.PI - 0.1;
    b.root.heading = -Math.PI + 0.1;
    const m = interpolatePose(a, b, 0.5);
    const qa = fromRotationVector([
      a.features[J.ElbowLeft * 3]!,
      a.features[J.ElbowLeft * 3 + 1]!,
      a.features[J.ElbowLeft * 3 + 2]!,
    ]);
    const qm = fromRotationVector([
      m.features[J.ElbowLeft * 3]!,
      m.features[J.ElbowLeft * 3 + 1]!,
      m.features[J.ElbowLeft * 3 + 2]!,
    ]);
    expect(angleBetween(qa, qm)).toBeCloseTo(angleBetween(qa, [0, 0, 0, 1]) / 2, 6);
    expect(Math.abs(Math.abs(m.root.heading) - Math.PI)).toBeLessThan(1e-9);
    expect(m.features.length).toBe(FEATURE_SIZE);
    const out = interpolatePose(a, b, 0, m);
    expect(out).toBe(m);
    expect(Array.from(out.features)).toEqual(Array.from(a.features));
  });
});

function decodeRows(img: Image, y0: number, y1: number): Image {
  return { width: img.width, height: y1 - y0, data: img.data.subarray(y0 * img.width * 4, y1 * img.width * 4) };
}

/** The fixture with its VRM extensions removed: a valid glTF that is not an avatar. */
function plainGlb(glb: Buffer): Uint8Array {
  const jsonLen = glb.readUInt32LE(12);
  const json = JSON.parse(glb.toString('utf8', 20, 20 + jsonLen)) as Record<string, unknown>;
  delete json.extensions;
  delete json.extensionsUsed;
  let text = JSON.stringify(json);
  text += ' '.repeat((4 - (text.length % 4)) % 4);
  const jsonBytes = Buffer.from(text, 'utf8');
  const bin = glb.subarray(20 + jsonLen);
  const out = Buffer.alloc(20 + jsonBytes.length + bin.length);
  out.write('glTF', 0, 'ascii');
  out.writeUInt32LE(2, 4);
  out.writeUInt32LE(out.length, 8);
  out.writeUInt32LE(jsonBytes.length, 12);
  out.writeUInt32LE(0x4e4f534a, 16);
  jsonBytes.copy(out, 20);
  bin.copy(out, 20 + jsonBytes.length);
  return out;
}
