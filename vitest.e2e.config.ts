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
    // No retries, in CI or locally: a test that passes on a second try is a flaky test, a defect to fix
    // (its cause in the commit message), not one to hide.
    retry: 0,
  },
});
