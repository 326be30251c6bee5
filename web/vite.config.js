// Fixed output names (no content hashes): the Rust server embeds dist/ by these names.
import { defineConfig } from 'vite';

export default defineConfig({
  base: '/',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    sourcemap: false,
    chunkSizeWarningLimit: 1000, // three.js is one bundle on purpose: the server embeds it
    rollupOptions: {
      output: {
        entryFileNames: 'assets/editor.js',
        chunkFileNames: 'assets/editor-[name].js',
        assetFileNames: 'assets/editor[extname]',
      },
    },
  },
});
