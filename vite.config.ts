import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { defineConfig, type Plugin } from 'vite';

// The app is fully self-hosted: models, WASM and samples are served from this origin, never a CDN.
export default defineConfig({
  base: './',
  publicDir: 'public',
  plugins: [serveModels()],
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
    const named = ['reliability', 'selector', 'library'].map((k) => card[k]?.file).filter((f): f is string => typeof f === 'string');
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
      for (const f of list) this.emitFile({ type: 'asset', fileName: `models/${f}`, source: readFileSync(join(dir, f)) });
    },
  };
}
