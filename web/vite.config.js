// One bundle for both uses of the front end: the dashboard dragfleetd serves (web/dashboard.html loads it) and the
// self-contained report pages the CLI writes (services/report inlines it). An IIFE, so that it runs from an inline
// <script> of a page opened from disk; ASCII-only output, so that it embeds byte for byte.
// `npm run dev` serves web/index.html with the API proxied to a local dragfleetd (DRAGFLEET_API, default
// http://127.0.0.1:8080).
import { defineConfig } from 'vite';

export default defineConfig({
  // Library mode leaves process.env.NODE_ENV to the consumer; ECharts reads it (development warnings).
  define: { 'process.env.NODE_ENV': JSON.stringify('production') },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2020',
    cssCodeSplit: false,
    reportCompressedSize: false,
    lib: {
      entry: 'src/main.js',
      name: 'dragfleet',
      formats: ['iife'],
      fileName: () => 'dragfleet.js',
    },
  },
  esbuild: { charset: 'ascii', legalComments: 'none' },
  server: {
    proxy: {
      '/api': process.env.DRAGFLEET_API || 'http://127.0.0.1:8080',
    },
  },
});
