import { defineConfig } from 'vite';

// The app is fully self-hosted: models, WASM and samples are served from this origin, never a CDN.
export default defineConfig({
  base: './',
  publicDir: 'public',
  build: {
    outDir: 'dist',
    target: 'es2022',
    chunkSizeWarningLimit: 4000,
  },
  worker: { format: 'es' },
  optimizeDeps: { exclude: ['onnxruntime-web'] },
  server: { fs: { allow: ['.'] } },
});
