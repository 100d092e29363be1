/// <reference lib="webworker" />
// The offline worker, built by vite-plugin-pwa (injectManifest) into sw.js beside index.html: it precaches the
// built site (the app's pages, both .wasm files, the KaTeX fonts) and answers the app's own navigations from
// that cache. A new version waits until the page asks for it (the prompt's Reload), never by itself.
import { clientsClaim } from 'workbox-core';
import { cleanupOutdatedCaches, createHandlerBoundToURL, precacheAndRoute, type PrecacheEntry } from 'workbox-precaching';
import { NavigationRoute, registerRoute } from 'workbox-routing';
import { appPagePattern } from './appPages';

declare let self: ServiceWorkerGlobalScope & { __WB_MANIFEST: (PrecacheEntry | string)[] };

precacheAndRoute(self.__WB_MANIFEST);
cleanupOutdatedCaches();
registerRoute(new NavigationRoute(createHandlerBoundToURL('index.html'), { allowlist: [appPagePattern(self.registration.scope)] }));
// The first version takes the pages already open, so what they load later (the teaching views) is cached too.
clientsClaim();

self.addEventListener('message', (event) => {
  if ((event.data as { type?: unknown } | null)?.type === 'SKIP_WAITING') void self.skipWaiting();
});
