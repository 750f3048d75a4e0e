import { defineConfig } from 'vitest/config';

// Browser tests: the built app (dist/) served by `vite preview`, driven by Debian's Chromium through
// playwright-core. One file at a time: each launches a browser, and the machine has few cores.
export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.test.ts'],
    environment: 'node',
    globalSetup: ['tests/e2e/helpers/global-setup.ts'],
    testTimeout: 240_000,
    hookTimeout: 300_000,
    pool: 'forks',
    fileParallelism: false,
    maxWorkers: 1,
    // A loaded CI machine can lose a keypress or a frame of timing; one retry there, none locally, so a
    // real regression still fails twice and is reported.
    retry: process.env.CI ? 1 : 0,
  },
});
