import { createHash } from 'node:crypto';
import { existsSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join, relative, resolve, sep } from 'node:path';
import { defineConfig, transformWithOxc, type Plugin } from 'vite';

// The app is fully self-hosted: models, WASM and samples are served from this origin, never a CDN.
export default defineConfig({
  base: './',
  publicDir: 'public',
  plugins: [serveModels(), offlineServiceWorker()],
  build: {
    outDir: 'dist',
    target: 'es2022',
    chunkSizeWarningLimit: 4000,
  },
  worker: { format: 'es' },
  optimizeDeps: { exclude: ['onnxruntime-web'] },
  server: { fs: { allow: ['.'] } },
});

/**
 * The trained models live in models/ (committed beside their training code); the app fetches them from
 * models/ on its own origin. Only the files the model card names are served (dev) and copied (build).
 * DECORUM_MODELS_DIR=<folder> serves another training run's output instead (e.g. `npm run train -- --quick`).
 */
function serveModels(): Plugin {
  const dir = process.env.DECORUM_MODELS_DIR ?? join(import.meta.dirname, 'models');
  const files = (): string[] => {
    const cardPath = join(dir, 'model-card.json');
    if (!existsSync(cardPath)) return [];
    const card = JSON.parse(readFileSync(cardPath, 'utf8')) as Record<string, { file?: unknown }>;
    const named = ['reliability', 'selector', 'library']
      .map((k) => card[k]?.file)
      .filter((f): f is string => typeof f === 'string');
    return ['model-card.json', ...named.filter((f) => /^[\w.-]+$/.test(f))];
  };
  return {
    name: 'decorum-models',
    configureServer(server) {
      server.middlewares.use('/models/', (req, res, next) => {
        const name = decodeURIComponent((req.url ?? '').split('?')[0]!.replace(/^\//, ''));
        if (!files().includes(name)) return next();
        res.setHeader('Content-Type', name.endsWith('.json') ? 'application/json' : 'application/octet-stream');
        res.end(readFileSync(join(dir, name)));
      });
    },
    generateBundle() {
      const list = files();
      if (!list.length) this.warn('models/model-card.json is missing: the app will have no models');
      for (const f of list)
        this.emitFile({ type: 'asset', fileName: `models/${f}`, source: readFileSync(join(dir, f)) });
    },
  };
}

/**
 * The offline service worker (src/app/offline/sw.ts), written as dist/sw.js once the build is out: its
 * precache list is every file of dist/ as served (hashed bundles and wasm, models/, the MediaPipe wasm
 * and pose model, fonts, the samples index and samples, index.html), its version a hash of their paths
 * and contents, so a new build is a new sw.js, a new cache, and the old cache is deleted on activation.
 * Build only: dev mode (`npm start`) has no service worker.
 */
function offlineServiceWorker(): Plugin {
  const SW = 'sw.js';
  let outDir = '';
  const walk = (dir: string): string[] =>
    readdirSync(dir).flatMap((name) => {
      const p = join(dir, name);
      return statSync(p).isDirectory() ? walk(p) : [p];
    });
  return {
    name: 'decorum-offline',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    async closeBundle(error?: Error) {
      if (error || !existsSync(join(outDir, 'index.html'))) return;
      const files = walk(outDir)
        .map((p) => relative(outDir, p).split(sep).join('/'))
        .filter((f) => f !== SW)
        .sort();
      const hash = createHash('sha256');
      for (const f of files)
        hash
          .update(f)
          .update('\0')
          .update(
            createHash('sha256')
              .update(readFileSync(join(outDir, f)))
              .digest(),
          )
          .update('\0');
      const manifest = { version: hash.digest('hex').slice(0, 16), files };
      const srcPath = join(import.meta.dirname, 'src/app/offline/sw.ts');
      const { code } = await transformWithOxc(readFileSync(srcPath, 'utf8'), srcPath, { lang: 'ts', target: 'es2022' });
      if (!code.includes('__DECORUM_PRECACHE__')) throw new Error('sw.ts no longer reads __DECORUM_PRECACHE__');
      writeFileSync(join(outDir, SW), code.replace(/__DECORUM_PRECACHE__/g, JSON.stringify(manifest)));
    },
  };
}
