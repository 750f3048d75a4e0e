import { existsSync } from 'node:fs';
import type { TestProject } from 'vitest/node';
import { buildIfStale, serveDist } from './serve.js';

/**
 * Once per e2e run: build the app when dist/ is missing or older than its sources (scripts/test.mjs has
 * usually just built it), then serve dist/ with `vite preview` on a free port. Tests read the URL with
 * inject('appUrl'). DECORUM_E2E_URL points them at an already running server instead.
 */
declare module 'vitest' {
  export interface ProvidedContext {
    appUrl: string;
  }
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  if (!existsSync('/usr/bin/chromium')) {
    throw new Error("The browser tests need Debian's Chromium: sudo apt-get install -y chromium");
  }
  // DECORUM_E2E_URL=http://127.0.0.1:5173/ runs the tests against a server you started yourself.
  const given = process.env.DECORUM_E2E_URL;
  if (given) {
    project.provide('appUrl', given.endsWith('/') ? given : `${given}/`);
    return async () => {};
  }
  buildIfStale();
  const server = await serveDist();
  project.provide('appUrl', server.url);
  return server.close;
}
