import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { currentFrame, openApp, waitForReady, type AppSession } from './helpers/app.js';
import { decodePng } from './helpers/png.js';

/**
 * Opening recordings: a real Kinect file through the file input plays; a broken file shows one clear
 * message (what and where) while the previous recording keeps playing; drag-and-drop opens files too.
 */
const ROOT = new URL('../../', import.meta.url).pathname;
const CSV = `${ROOT}public/samples/labanotation/Ges04_comehere.csv`;
let s: AppSession;

beforeAll(async () => {
  s = await openApp();
  await waitForReady(s.page, 30);
});

afterAll(async () => {
  await s?.close();
});

const recordingKey = (): Promise<string | null> => s.page.locator('#app').getAttribute('data-recording');

describe('opening files', () => {
  it('scores on a pool of workers: one per core, up to 4 (the scores are the same bits as in one)', async () => {
    const cores = await s.page.evaluate(() => navigator.hardwareConcurrency);
    const want = cores < 2 ? 1 : Math.min(4, cores);
    await expect.poll(() => s.page.locator('#app').getAttribute('data-scoring-threads')).toBe(String(want));
  });

  it('plays a file loaded through the input', async () => {
    await s.page.locator('[data-testid=file-input]').setInputFiles(CSV);
    await expect.poll(recordingKey, { timeout: 30_000 }).toMatch(/^file:Ges04_comehere\.csv:/);
    await expect
      .poll(() => s.page.locator('[data-testid=recording-name]').textContent())
      .toContain('Ges04_comehere.csv');
    await waitForReady(s.page, 30);
    await expect.poll(() => s.page.locator('#app').getAttribute('data-playing')).toBe('true');
    const a = await currentFrame(s.page);
    await expect.poll(() => currentFrame(s.page), { timeout: 10_000 }).not.toBe(a);
    // The file's frame count is the timeline's range (KinectReader CSV at 30 fps, 172 lines).
    const max = Number(await s.page.locator('.strip-canvas').getAttribute('aria-valuemax'));
    expect(max).toBeGreaterThan(150);
    expect(max).toBeLessThan(200);
  });

  it('shows one clear message for a broken file and keeps the current recording playing', async () => {
    const before = await recordingKey();
    // An Azure Kinect body-tracking JSON that ends mid-frame (a copy cut short): the reader says where.
    const joints = Array.from({ length: 32 }, (_, j) => `[${j * 10},${-800 + j},2400]`).join(',');
    const frame = (i: number): string =>
      `{"bodies":[{"body_id":1,"joint_orientations":[],"joint_positions":[${joints}]}],"frame_id":${i},"num_bodies":1,"timestamp_usec":${i * 33333}}`;
    const broken = `{"bone_list":[],"frames":[${[0, 1, 2].map(frame).join(',')},{"bodies":[{"body_id":1,"joint_positions":[[1,2`;
    await s.page
      .locator('[data-testid=file-input]')
      .setInputFiles({ name: 'broken-take.json', mimeType: 'application/json', buffer: Buffer.from(broken) });
    const notice = s.page.locator('[data-testid=error]');
    await notice.waitFor({ state: 'visible', timeout: 20_000 });
    const msg = (await s.page.locator('[data-testid=error-message]').textContent()) ?? '';
    expect(msg).toContain('broken-take.json');
    expect(msg).toMatch(/frame 3/);
    expect(msg).toMatch(/truncated/);
    expect(await notice.textContent()).toContain('keeps playing');
    expect(await s.page.locator('[role=alert]:visible').count()).toBe(1);
    expect(await recordingKey()).toBe(before);
    const a = await currentFrame(s.page);
    await expect.poll(() => currentFrame(s.page), { timeout: 10_000 }).not.toBe(a);
    await s.page.screenshot({ path: '/tmp/decorum-e2e-error.png' });

    // Not a recording at all: still one message, still playing.
    await s.page.locator('[data-testid=file-input]').setInputFiles({
      name: 'holiday.png',
      mimeType: 'image/png',
      buffer: Buffer.from([0x89, 0x50, 0x4e, 0x47, 0, 1, 2, 3]),
    });
    await expect.poll(() => s.page.locator('[data-testid=error-message]').textContent()).toContain('holiday.png');
    expect(await s.page.locator('[role=alert]:visible').count()).toBe(1);
    expect(await recordingKey()).toBe(before);
    await s.page.locator('[data-testid=error] button').click();
    await notice.waitFor({ state: 'hidden' });
  });

  it('opens a file dropped on the page', async () => {
    const text = readFileSync(`${ROOT}public/samples/labanotation/Ges01_wavehand.csv`, 'utf8');
    await s.page.evaluate((content) => {
      const dt = new DataTransfer();
      dt.items.add(new File([content], 'Ges01_wavehand.csv', { type: 'text/csv' }));
      for (const type of ['dragenter', 'dragover', 'drop']) {
        window.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
      }
    }, text);
    await expect.poll(recordingKey, { timeout: 30_000 }).toMatch(/^file:Ges01_wavehand\.csv:/);
    expect(await s.page.locator('.drop-overlay').isHidden()).toBe(true);
  });

  it('wears a generated VRM avatar picked through the avatar button, and it moves', async () => {
    const page = s.page;
    await page.locator('[data-testid=vrm-input]').setInputFiles(`${ROOT}tests/fixtures/vrm/test-avatar-1.0.vrm`);
    await page.getByRole('button', { name: 'Default avatar' }).waitFor({ state: 'visible', timeout: 30_000 });
    if ((await page.locator('#app').getAttribute('data-playing')) !== 'true')
      await page.locator('[data-action=play]').click();
    const canvas = page.locator('[data-testid=stage-canvas]');
    // Two moments a second or more apart, with the stage drawn in between (a software renderer draws it
    // only every few seconds: see StageView.render).
    const draws = async (): Promise<number> => Number(await page.locator('#app').getAttribute('data-stage-draws'));
    const a = decodePng(await canvas.screenshot());
    const d0 = await draws();
    await page.waitForTimeout(1000);
    await expect.poll(draws, { timeout: 60_000 }).toBeGreaterThan(d0 + 1);
    const b = decodePng(await canvas.screenshot());
    let changed = 0;
    for (let i = 0; i < a.data.length; i += 4) {
      if (
        Math.abs(a.data[i]! - b.data[i]!) +
          Math.abs(a.data[i + 1]! - b.data[i + 1]!) +
          Math.abs(a.data[i + 2]! - b.data[i + 2]!) >
        30
      )
        changed++;
    }
    // The avatar moves with the recording: a visible share of the stage changes between two moments.
    expect(changed / (a.width * a.height)).toBeGreaterThan(0.002);
    await page.screenshot({ path: '/tmp/decorum-e2e-vrm.png' });
    // A file that is not an avatar: one message, and the VRM stays.
    await page.locator('[data-testid=vrm-input]').setInputFiles({
      name: 'notes.vrm',
      mimeType: 'application/octet-stream',
      buffer: Buffer.from('hello, not a model'),
    });
    await expect.poll(() => page.locator('[data-testid=error-message]').textContent()).toContain('notes.vrm');
    expect(await page.getByRole('button', { name: 'Default avatar' }).isVisible()).toBe(true);
    await page.getByRole('button', { name: 'Default avatar' }).click();
    await page.getByRole('button', { name: 'Default avatar' }).waitFor({ state: 'hidden' });
  });

  it('made no request outside its origin', () => {
    expect(s.offOrigin).toEqual([]);
  });
});
