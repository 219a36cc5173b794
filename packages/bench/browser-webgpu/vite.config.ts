import { defineConfig } from 'vite';

// The benchmark's WebGPU page (WebGPURenderer), built by the bench CLI into a temporary folder.
export default defineConfig({ root: import.meta.dirname, base: './', build: { emptyOutDir: true, chunkSizeWarningLimit: 4000 }, logLevel: 'warn' });
