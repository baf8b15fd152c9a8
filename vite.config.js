// Vite builds web/ into dist/ (bundles three.js, hashes files, copies the wasm) and previews it with the CSP.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const here = (p) => fileURLToPath(new URL(p, import.meta.url));

// No inline script, no eval, nothing from another origin. 'wasm-unsafe-eval' is what compiling WebAssembly needs.
export const contentSecurityPolicy = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "worker-src 'self'",
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "media-src 'self' blob:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

export default defineConfig({
  root: here('web'),
  base: './',
  publicDir: false,
  resolve: {
    alias: {
      '@wasm': here('build/wasm'),
      '@shared': here('shared'),
    },
  },
  build: {
    outDir: here('dist'),
    emptyOutDir: true,
    target: 'es2022',
    assetsInlineLimit: 0,
    chunkSizeWarningLimit: 1200,
  },
  worker: { format: 'es' },
  preview: {
    host: '127.0.0.1',
    port: 8080,
    strictPort: true,
    headers: { 'Content-Security-Policy': contentSecurityPolicy },
  },
  server: { fs: { allow: [here('.')] } },
});
