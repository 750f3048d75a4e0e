import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, statSync } from 'node:fs';
import { createServer } from 'node:net';
import { join } from 'node:path';
import type { TestProject } from 'vitest/node';
import { preview } from 'vite';

/**
 * Once per e2e run: build the app when dist/ is missing or older than its sources (scripts/test.mjs has
 * usually just built it), then serve dist/ with `vite preview` on a free port. Tests read the URL with
 * inject('appUrl'). DECORUM_E2E_URL points them at an already running server instead.
 */
const root = new URL('../../..', import.meta.url).pathname;

declare module 'vitest' {
  export interface ProvidedContext {
    appUrl: string;
  }
}

function newestMtime(path: string): number {
  if (!existsSync(path)) return 0;
  const st = statSync(path);
  if (!st.isDirectory()) return st.mtimeMs;
  let newest = st.mtimeMs;
  for (const name of readdirSync(path)) newest = Math.max(newest, newestMtime(join(path, name)));
  return newest;
}

function buildIfStale(): void {
  const built = join(root, 'dist/index.html');
  const sources = ['index.html', 'src', 'public', 'models', 'vite.config.ts'].map((p) => newestMtime(join(root, p)));
  if (existsSync(built) && statSync(built).mtimeMs >= Math.max(...sources)) return;
  const r = spawnSync('npx', ['vite', 'build', '--logLevel', 'warn'], { cwd: root, stdio: 'inherit' });
  if (r.status !== 0) throw new Error('vite build failed; the browser tests need the built app in dist/');
}

function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const srv = createServer();
    srv.once('error', reject);
    srv.listen(0, '127.0.0.1', () => {
      const addr = srv.address();
      const port = typeof addr === 'object' && addr ? addr.port : 0;
      srv.close(() => resolve(port));
    });
  });
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  if (!existsSync('/usr/bin/chromium')) {
    throw new Error('The browser tests need Debian\'s Chromium: sudo apt-get install -y chromium');
  }
  // DECORUM_E2E_URL=http://127.0.0.1:5173/ runs the tests against a server you started yourself.
  const given = process.env.DECORUM_E2E_URL;
  if (given) {
    project.provide('appUrl', given.endsWith('/') ? given : `${given}/`);
    return async () => {};
  }
  buildIfStale();
  const port = await freePort();
  const server = await preview({
    root,
    logLevel: 'warn',
    preview: { host: '127.0.0.1', port, strictPort: true, open: false },
  });
  project.provide('appUrl', `http://127.0.0.1:${port}/`);
  return async () => {
    await new Promise<void>((resolve) => server.httpServer.close(() => resolve()));
  };
}
