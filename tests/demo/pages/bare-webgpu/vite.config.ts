import { defineConfig } from 'vite';

// A page for tests/demo/webgpu.test.ts, built into a temporary folder by the test.
export default defineConfig({ root: import.meta.dirname, base: './', build: { emptyOutDir: true, chunkSizeWarningLimit: 4000 }, logLevel: 'warn' });
