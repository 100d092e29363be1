// Every page's first requests named in index.html itself: the three.js chunk all pages share and the core's .wasm
// are fetched beside the entry script, not only once it has arrived and run (a round trip and the script's time later).
import type { Plugin } from 'vite';

/** Preloads the chunk holding `sharedModule` (an absolute module id) and `wasmFile` (under the site's wasm/). */
export function startPreloads(sharedModule: string, wasmFile: string): Plugin {
  let base = './';
  return {
    name: 'keyframe-studio:start-preloads',
    apply: 'build',
    configResolved(config) {
      base = config.base;
    },
    transformIndexHtml: {
      order: 'post',
      handler(_html, ctx) {
        const chunk = Object.values(ctx.bundle ?? {}).find((c) => c.type === 'chunk' && c.moduleIds.includes(sharedModule));
        if (!chunk) throw new Error(`start preloads: no chunk holds ${sharedModule}`);
        return [
          { tag: 'link', attrs: { rel: 'modulepreload', crossorigin: true, href: `${base}${chunk.fileName}` }, injectTo: 'head' },
          // As fetch() asks for it (CORS mode, same-origin credentials), so the core's loader gets this response.
          { tag: 'link', attrs: { rel: 'preload', as: 'fetch', type: 'application/wasm', crossorigin: true, href: `${base}wasm/${wasmFile}` }, injectTo: 'head' },
        ];
      },
    },
  };
}
