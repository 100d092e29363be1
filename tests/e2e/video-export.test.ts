// Video and GIF for the slides, in headless Chromium under the app's Content Security Policy: M opens the dialog,
// a half-second document is rendered frame by frame and downloaded, and the file is read back here (mediabunny in
// Node for MP4/WebM, the GIF's own blocks): duration, frame count, size, delays. Cancel leaves no download.
import { readFile, writeFile } from 'node:fs/promises';
import { ALL_FORMATS, BufferSource, EncodedPacketSink, Input } from 'mediabunny';
import type { Download } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { gifInfo } from '../support/gifInfo';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { cspViolations, linkTo, RECORD_CSP_VIOLATIONS, sharedDocument } from './share-helpers';

const browser = useBrowser();

/** The shared test document with its keys evenly from 0 to ½ s (short: a software GPU on a loaded machine draws slowly). */
function halfSecond(): string {
  const doc = sharedDocument();
  const keys = doc.track.keys.map((k, i) => ({ ...k, time: (0.5 * i) / (doc.track.keys.length - 1) }));
  return new URL(linkTo(inject('appUrl'), { ...doc, track: { ...doc.track, keys } })).hash;
}

/** The downloaded file's bytes (a copy kept in /tmp to look at). */
async function bytesOf(download: Download): Promise<Uint8Array> {
  const bytes = await readFile(await download.path());
  await writeFile(`/tmp/video-export-${download.suggestedFilename()}`, bytes);
  return new Uint8Array(bytes);
}

/** Duration, frame count (packets, every frame is one) and size of an MP4 or WebM, read by mediabunny in Node. */
async function videoInfo(bytes: Uint8Array): Promise<{ duration: number; frames: number; width: number; height: number; codec: string | null }> {
  const input = new Input({ source: new BufferSource(bytes), formats: ALL_FORMATS });
  const track = (await input.getPrimaryVideoTrack())!;
  let frames = 0;
  for await (const packet of new EncodedPacketSink(track).packets()) if (packet) frames++;
  return { duration: await input.computeDuration(), frames, width: track.displayWidth, height: track.displayHeight, codec: track.codec };
}

describe('video and GIF export', () => {
  it('M exports a ½ s clip at 24 fps and 1280 × 720 frame by frame, a GIF at 25 fps; Cancel leaves no download', async () => {
    const app = await App.open(browser(), { suffix: halfSecond(), initScript: RECORD_CSP_VIOLATIONS });
    const { page } = app;
    const canvasBefore = await page.evaluate(() => { const c = document.querySelector('canvas')!; return [c.width, c.height]; });
    await app.press('m');
    const dialog = page.locator('dialog.video-dialog');
    await dialog.waitFor({ state: 'visible', timeout: 60_000 });
    await dialog.getByLabel('Frame rate').selectOption('24');
    await dialog.getByLabel('Size').selectOption({ label: '1280 × 720' });
    await expect.poll(() => dialog.locator('.video-summary').textContent()).toBe('13 frames, 0.50 s (first key to last)');
    const status = dialog.locator('.video-status');

    const began = Date.now();
    const [video] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), dialog.getByRole('button', { name: 'Export' }).click()]);
    const encodeMs = Date.now() - began;
    const bytes = await bytesOf(video);
    await expect.poll(() => status.textContent(), { timeout: 10_000 }).toMatch(/Downloaded “keyframes\.(mp4|webm)”/);
    const codec = await status.getAttribute('data-codec');
    const info = await videoInfo(bytes);
    console.log(`video: ${video.suggestedFilename()}, codec ${codec} (${info.codec}), ${bytes.length} bytes, ${encodeMs} ms for 13 frames; ${await status.textContent()}`);
    expect(video.suggestedFilename()).toBe(codec === 'avc' ? 'keyframes.mp4' : 'keyframes.webm');
    expect(info.frames).toBe(13); // ½ s · 24 fps, both ends
    expect({ width: info.width, height: info.height }).toEqual({ width: 1280, height: 720 });
    expect(Math.abs(info.duration - 0.5), `duration ${info.duration} s`).toBeLessThanOrEqual(1 / 24 + 1e-3);
    await page.screenshot({ path: '/tmp/video-export-dialog.png' });

    // The user's view is as it was: the canvas's size and the playhead at the first key.
    expect(await page.evaluate(() => { const c = document.querySelector('canvas')!; return [c.width, c.height]; })).toEqual(canvasBefore);
    expect(await app.read((h) => h.time())).toBe(0);

    // A GIF at its defaults: 480 px wide, 25 fps, delays of 4 cs, looping.
    await dialog.getByRole('radio', { name: 'GIF (short loops)' }).check();
    expect(await dialog.getByLabel('Frame rate').inputValue()).toBe('25');
    const [gif] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), dialog.getByRole('button', { name: 'Export' }).click()]);
    const gifBytes = await bytesOf(gif);
    const g = gifInfo(gifBytes);
    console.log(`gif: ${gif.suggestedFilename()}, ${gifBytes.length} bytes, ${g.delays.length} frames; ${await status.textContent()}`);
    expect(gif.suggestedFilename()).toBe('keyframes.gif');
    expect({ width: g.width, height: g.height, frames: g.delays.length, loops: g.loops }).toEqual({ width: 480, height: 270, frames: 13, loops: true });
    expect(g.delays.every((d) => d === 4)).toBe(true);
    // A look at the files as a browser shows them (a page of their own, outside the app's policy).
    const viewer = await page.context().newPage();
    await viewer.setContent(`<body style="margin:0;background:#000"><img src="data:image/gif;base64,${Buffer.from(gifBytes).toString('base64')}"><video src="data:${codec === 'avc' ? 'video/mp4' : 'video/webm'};base64,${Buffer.from(bytes).toString('base64')}#t=0.25" style="width:640px"></video></body>`);
    await viewer.evaluate(() => new Promise((done) => {
      const v = document.querySelector('video')!;
      if (v.readyState >= 2) done(null);
      v.onloadeddata = v.onerror = () => done(null); // a browser without the codec shows no picture: only a look
    }));
    await viewer.screenshot({ path: '/tmp/video-export-files.png' });
    await viewer.close();

    // Cancel part way: no download, the dialog says so, and the editor still answers its keys.
    let downloads = 0;
    page.on('download', () => downloads++);
    await dialog.getByRole('radio', { name: 'MP4 (H.264)' }).check();
    await dialog.getByLabel('Frame rate').selectOption('60');
    await dialog.getByLabel('Size').selectOption({ label: '1920 × 1080' });
    await dialog.getByRole('button', { name: 'Export' }).click();
    await expect.poll(() => status.textContent(), { timeout: 30_000 }).toMatch(/^Frame [2-9] of 31$/);
    expect(await dialog.getByRole('progressbar', { name: 'Export progress' }).isVisible()).toBe(true);
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await expect.poll(() => status.textContent(), { timeout: 10_000 }).toBe('Export cancelled; nothing was downloaded.');
    expect(await dialog.getByRole('button', { name: 'Export' }).isEnabled()).toBe(true);
    await page.keyboard.press('Escape');
    await dialog.waitFor({ state: 'hidden', timeout: 10_000 });
    await app.press('3');
    await app.waitFor((h) => h.document().track.position === 'bezier');
    expect(downloads).toBe(0);
    expect(await cspViolations(app)).toEqual([]);
    await app.finish();
  }, 90_000);

  it('where the browser encodes no H.264, MP4 gives WebM (VP9) and says so', async () => {
    const noH264 = `(() => {
      const ask = VideoEncoder.isConfigSupported.bind(VideoEncoder);
      VideoEncoder.isConfigSupported = (config) => config.codec.startsWith('avc') ? Promise.resolve({ supported: false, config }) : ask(config);
    })();`;
    const app = await App.open(browser(), { suffix: halfSecond(), initScript: `${RECORD_CSP_VIOLATIONS}\n${noH264}` });
    await app.press('m');
    const dialog = app.page.locator('dialog.video-dialog');
    await dialog.waitFor({ state: 'visible', timeout: 60_000 });
    await dialog.getByLabel('Frame rate').selectOption('24');
    const [video] = await Promise.all([app.page.waitForEvent('download', { timeout: 60_000 }), dialog.getByRole('button', { name: 'Export' }).click()]);
    const info = await videoInfo(await bytesOf(video));
    const status = await dialog.locator('.video-status').textContent();
    console.log(`fallback: ${video.suggestedFilename()}, ${info.codec}; ${status}`);
    expect(video.suggestedFilename()).toBe('keyframes.webm');
    expect(status).toMatch(/^This browser cannot encode H\.264, so the video is WebM \((VP9|VP8)\)\. Downloaded “keyframes\.webm”: VP[89], 13 frames, 1280 × 720, /);
    expect({ frames: info.frames, width: info.width, height: info.height, codec: info.codec }).toMatchObject({ frames: 13, width: 1280, height: 720 });
    expect(['vp9', 'vp8']).toContain(info.codec);
    expect(await cspViolations(app)).toEqual([]);
    await app.finish();
  }, 90_000);
});
