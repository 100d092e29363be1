// A course page for the embed tests: served by its own server on another port, so the player's iframe
// is cross-origin as on a real course website. It records what the player posts and can post to it.
import type { Server } from 'node:http';
import { tmpdir } from 'node:os';
import type { Frame, Page } from 'playwright-core';
import { afterAll, beforeAll, expect } from 'vitest';
import type { PlayerEvent } from '../../web/ui/embed/EmbedApi';
import { startStaticServer } from './staticServer';

/** The host page: `?src=` the player's address (in an iframe of `w` × `h`), or `?html=` a snippet to paste. */
const HOST_PAGE = `<!doctype html>
<html><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>CG lecture 5</title></head>
<body style="margin:0;padding:20px;background:#f4f1ea;font:16px serif">
<h1 style="margin:0 0 12px">Lecture 5: keyframes</h1>
<div id="slot"></div>
<script>
  const params = new URLSearchParams(location.search);
  const slot = document.getElementById('slot');
  if (params.has('html')) slot.innerHTML = params.get('html');
  else {
    const frame = document.createElement('iframe');
    frame.width = params.get('w') || '480';
    frame.height = params.get('h') || '270';
    frame.style.border = '0';
    frame.src = params.get('src');
    slot.append(frame);
  }
  window.received = [];
  window.addEventListener('message', (e) => {
    if (e.source === slot.querySelector('iframe').contentWindow) window.received.push({ origin: e.origin, data: e.data });
  });
  window.send = (message) => slot.querySelector('iframe').contentWindow.postMessage(message, '*');
</script>
</body></html>`;

/** Starts the course page's server; returns its page address and the server. */
export async function startHost(): Promise<{ url: string; server: Server }> {
  const { url, server } = await startStaticServer(tmpdir(), [], { '/lecture.html': HOST_PAGE });
  return { url: `${url}/lecture.html`, server };
}

/** The course page's server for the calling test file: started before its tests, closed after; call the result for its address. */
export function useCourseHost(): () => string {
  let host: { url: string; server: Server } | undefined;
  beforeAll(async () => {
    host = await startHost();
  });
  afterAll(async () => {
    await new Promise((resolve) => host?.server.close(resolve));
  });
  return () => {
    if (!host) throw new Error('useCourseHost: the page is served only inside the tests of the file');
    return host.url;
  };
}

/** What the player posted to the host page so far. */
export function received(page: Page): Promise<{ origin: string; data: PlayerEvent }[]> {
  return page.evaluate(() => (window as unknown as { received: { origin: string; data: PlayerEvent }[] }).received);
}

/** Posts `message` to the player from the host page and returns the player's answer (the next message after it). */
export async function ask(page: Page, message: unknown): Promise<PlayerEvent> {
  const count = (await received(page)).length;
  await page.evaluate((m) => (window as unknown as { send: (m: unknown) => void }).send(m), message);
  await expect.poll(async () => (await received(page)).length, { timeout: 5000 }).toBeGreaterThan(count);
  return (await received(page))[count].data;
}

/** The player's frame, once its app is ready. */
export async function playerFrame(page: Page): Promise<Frame> {
  const frame = await (await page.waitForSelector('iframe')).contentFrame();
  await frame!.waitForFunction(() => window.__keyframeStudio?.ready === true, null, { timeout: 30_000 });
  return frame!;
}
