/*
 * The kiosk soak in the browser: `npm run bench -- kiosk-soak [--minutes=30] [--interval=5]` (or
 * KIOSK_SOAK_MINUTES / KIOSK_SOAK_INTERVAL). The built app in kiosk mode in headless Chromium, the fake
 * camera looping a clip of a man who steps in and out (tests/fixtures/camera/person-video.ts,
 * personInOutVideo), for 30 minutes by default. Every interval (5 minutes) it prints, after a full
 * garbage collection in the page and its workers (tests/e2e/helpers/counters.ts): the page's JS heap
 * and, from a heap snapshot, what its JS objects hold without V8's compiled code (the figure judged:
 * compiled code tiers up for tens of minutes under headless Chromium's slow software rendering),
 * DOM nodes and event listeners (Memory.getDOMCounters), what three's renderer holds on the GPU
 * (textures, geometries = vertex/index buffers, programs; ?debug=1's read-only hook), each worker's JS
 * heap, frames shown, pose fps, the person's comings and goings, errors. Then the verdict: flat when
 * each figure grew by less than 2% of its 5-minute value over the last 10 minutes (short runs: over
 * the last two intervals). Prints numbers and the verdict, asserts nothing; bench/results/kiosk-soak.json.
 * Its 2-minute smoke version with assertions is tests/e2e/kiosk-soak.test.ts.
 */
import { flatness, formatSample, openKioskSoak, type SoakSample } from '../tests/e2e/helpers/kiosk-soak.js';
import { buildIfStale, serveDist } from '../tests/e2e/helpers/serve.js';
import { recordResult, type Json } from './result.js';

const arg = (name: string): string | undefined => process.argv.find((a) => a.startsWith(`--${name}=`))?.split('=')[1];
const minutes = Number(arg('minutes') ?? process.env.KIOSK_SOAK_MINUTES ?? 30);
const interval = Number(arg('interval') ?? process.env.KIOSK_SOAK_INTERVAL ?? Math.min(5, minutes / 4));
if (!(minutes > 0) || !(interval > 0) || interval > minutes)
  throw new Error(`kiosk soak: --minutes=${minutes} --interval=${interval} make no sense`);
// The verdict's window: the last 10 minutes of 30; of a short run, its last two intervals.
const windowMinutes = Math.min(10, 2 * interval, minutes - interval);

buildIfStale();
const server = await serveDist();
console.log(
  `# kiosk soak: ${minutes} min, a reading every ${interval} min, flat = the last ${windowMinutes} min grow < 2% of the ${interval}-min figures`,
);
const soak = await openKioskSoak(server.url);
const samples: SoakSample[] = [];
try {
  const t0 = Date.now();
  const now = (): number => (Date.now() - t0) / 60_000;
  for (let k = 0; ; k++) {
    const due = Math.min(minutes, k * interval);
    const wait = due * 60_000 - (Date.now() - t0);
    if (wait > 0) await soak.session.page.waitForTimeout(wait);
    const s = await soak.sample(Number(now().toFixed(2)));
    console.log(formatSample(s, samples[samples.length - 1] ?? null));
    samples.push(s);
    if (due >= minutes) break;
  }
} finally {
  await soak.close();
  await server.close();
}

const checks = flatness(samples, interval, windowMinutes);
for (const c of checks) {
  console.log(
    `  ${c.figure.padEnd(22)} ${c.base.toFixed(2).padStart(9)} at ${interval} min, ${c.growth >= 0 ? '+' : ''}${c.growth.toFixed(2)} over the last ${windowMinutes} min (${(100 * c.share).toFixed(2)}%) ${c.flat ? 'flat' : 'GROWS'}`,
  );
}
const flat = checks.every((c) => c.flat);
const end = samples[samples.length - 1]!;
const first = samples[0]!;
console.log(
  `verdict: ${flat ? 'FLAT' : 'NOT FLAT'} (${
    checks
      .filter((c) => !c.flat)
      .map((c) => c.figure)
      .join(', ') || 'every figure under 2%'
  }); ` +
    `${end.framesShown - first.framesShown} frames shown, person in ${end.personIn} / out ${end.personOut} times, errors ${end.errors}`,
);
recordResult(
  'kiosk-soak',
  {
    flat,
    checks: checks as unknown as Json,
    samples: samples as unknown as Json,
  },
  {
    minutes,
    intervalMinutes: interval,
    windowMinutes,
    viewport: '800x500',
    delegate: 'cpu',
    clip: 'personInOutVideo 480x360 15 fps 16 s',
  },
);
