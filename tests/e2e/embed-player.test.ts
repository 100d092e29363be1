// The embedded player on a course page (cross-origin iframe, 480 × 270) in a real browser: it fits the
// frame, plays without any editing, and answers the postMessage API (play, pause, seek, setMethods,
// getState) while ignoring messages of any other shape.
import type { Frame, Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { FIRST_FRAME_MARK } from '../../web/app/TestHook';
import type { PlayerEvent } from '../../web/ui/embed/EmbedApi';
import { openPage, useBrowser } from './browser';
import { ask, playerFrame, received, useCourseHost } from './embed-helpers';
import { linkTo, sharedDocument } from './share-helpers';

const browser = useBrowser();
const hostUrl = useCourseHost();

/** Opens the course page with the player of `suffix` ('?embed#d=…') in a `w` × `h` iframe. */
async function openCoursePage(suffix: string, w = 480, h = 270): Promise<{ page: Page; frame: Frame; errors: string[] }> {
  const { page, errors } = await openPage(browser(), { width: 1000, height: 700, reducedMotion: 'reduce' });
  await page.goto(`${hostUrl()}?w=${w}&h=${h}&src=${encodeURIComponent(`${inject('appUrl')}${suffix}`)}`);
  const frame = await playerFrame(page);
  await expect.poll(async () => (await received(page)).length).toBeGreaterThan(0);
  return { page, frame, errors };
}

const read = <R>(frame: Frame, fn: string): Promise<R> => frame.evaluate(`window.__keyframeStudio.${fn}`) as Promise<R>;
const origin = (url: string) => new URL(url).origin;

describe('embedded player', () => {
  it('fits a 480 × 270 frame with the canvas, play/pause and the timeline, and nothing to edit', async () => {
    const doc = sharedDocument();
    const { page, frame, errors } = await openCoursePage(`?embed${new URL(linkTo(inject('appUrl'), doc)).hash}`);
    const [ready] = await received(page);
    expect(ready.origin, 'posted by the player\'s site').toBe(origin(inject('appUrl')));
    expect(ready.data).toEqual({
      type: 'keyframe-studio', event: 'ready', version: 1, time: 1, playing: false, start: 1, end: 5, loop: true,
      position: 'bspline', orientation: 'euler', tangents: 'catmull-rom', eulerOrder: 'ZXY',
    });
    // The first frame is marked when it is drawn, before the host API's code (fetched after it) says 'ready'.
    const marks = await frame.evaluate((mark) => ({ frame: performance.getEntriesByName(mark).length, api: performance.getEntriesByType('resource').some((r) => /\/EmbedApi-[^/]*\.js$/.test(r.name)) }), FIRST_FRAME_MARK);
    expect(marks).toEqual({ frame: 1, api: true });
    const layout = await frame.evaluate(() => {
      const box = (selector: string) => document.querySelector(selector)?.getBoundingClientRect().toJSON() ?? null;
      return {
        canvas: box('canvas'), timeline: box('.timeline'), play: box('.tl-button.play'),
        editing: document.querySelectorAll('.toolbar, .lil-gui, dialog, .slot-banner').length,
        keyFields: document.querySelectorAll('.tl-key-field, .tl-field').length,
      };
    });
    expect(layout.timeline!.bottom).toBe(270);
    expect(layout.canvas, 'the canvas ends where the timeline begins').toMatchObject({ x: 0, y: 0, width: 480, height: layout.timeline!.top });
    expect(layout.timeline!.height).toBeLessThanOrEqual(56);
    expect(layout.play!.width).toBeGreaterThan(24);
    expect(layout.editing, 'no toolbar, no menu, no dialogs').toBe(0);
    expect(layout.keyFields, 'no field to type a key\'s time').toBe(0);
    expect(await frame.evaluate(() => localStorage.length), 'the player stores nothing (the user\'s work stays untouched)').toBe(0);
    expect(await read(frame, 'document()')).toEqual({ track: doc.track, view: doc.view });
    // The document's camera gives the direction of view; the path is framed from there.
    const camera = await read<{ position: number[]; target: number[] }>(frame, 'camera()');
    const direction = (v: { position: number[]; target: number[] }) => {
      const d = v.position.map((x, i) => x - v.target[i]);
      const length = Math.hypot(...d);
      return d.map((x) => x / length);
    };
    expect(direction(camera).map((x) => x.toFixed(6)), 'the document\'s direction of view').toEqual(direction(doc.camera!).map((x) => x.toFixed(6)));

    // A click on the floor adds no key; a click on a key selects nothing (there is no gizmo to show).
    const frameBox = (await (await page.$('iframe'))!.boundingBox())!;
    const floor = await read<{ x: number; y: number }>(frame, 'groundToScreen(0, 3)');
    await page.mouse.click(frameBox.x + floor.x, frameBox.y + floor.y);
    const key = await read<{ x: number; y: number }>(frame, 'keyScreenPosition(2)');
    await page.mouse.click(frameBox.x + key.x, frameBox.y + key.y);
    await page.waitForTimeout(200);
    expect((await read<{ track: { keys: unknown[] } }>(frame, 'document()')).track.keys).toHaveLength(5);
    expect(await read(frame, 'selectedKey()')).toBeNull();

    // The play button plays; the player announces it to the page.
    const play = (await frame.$('.tl-button.play'))!;
    await play.click();
    await expect.poll(async () => (await received(page)).at(-1)?.data).toMatchObject({ event: 'state', playing: true });
    await page.waitForTimeout(400);
    expect(await read<number>(frame, 'time()')).toBeGreaterThan(1);
    await page.screenshot({ path: 'test-results/e2e/embed-0-course-page.png' });
    // "Open in the editor" leads to the editor with this document.
    const href = await frame.locator('.embed-open').getAttribute('href');
    expect(href).toMatch(new RegExp(`^${inject('appUrl').replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}#d=`));
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('answers play, pause, seek, setMethods and getState, and ignores junk', async () => {
    const { page, frame, errors } = await openCoursePage(`?embed${new URL(linkTo(inject('appUrl'), sharedDocument())).hash}`);
    const expectState = (answer: PlayerEvent, state: Partial<PlayerEvent>) => expect(answer).toMatchObject({ type: 'keyframe-studio', event: 'state', version: 1, ...state });

    expectState(await ask(page, { type: 'keyframe-studio', action: 'play' }), { playing: true });
    // Played: the playhead moves on (however slowly a loaded machine draws its frames).
    await expect.poll(async () => (await ask(page, { type: 'keyframe-studio', action: 'getState' })).time, { timeout: 10_000 }).toBeGreaterThan(1);
    const paused = await ask(page, { type: 'keyframe-studio', action: 'pause' });
    expectState(paused, { playing: false });
    expect(paused.time, 'it played').toBeGreaterThan(1);
    await page.waitForTimeout(300);
    expect(await read(frame, 'time()'), 'paused: the time stands').toBe(paused.time);

    const seek = await ask(page, { type: 'keyframe-studio', action: 'seek', time: 2.5, id: 7 });
    expectState(seek, { time: 2.5, playing: false, id: 7 });
    expect(await read(frame, 'animatedMatrix()'), 'the shown pose is the core\'s at 2.5 s').toEqual(await read(frame, 'sampleCore(2.5)'));
    expectState(await ask(page, { type: 'keyframe-studio', action: 'seek', time: 99 }), { time: 5 });
    expectState(await ask(page, { type: 'keyframe-studio', action: 'seek', time: -3 }), { time: 1 });

    await ask(page, { type: 'keyframe-studio', action: 'seek', time: 2.5 });
    const before = await read<number[]>(frame, 'animatedMatrix()');
    expectState(await ask(page, { type: 'keyframe-studio', action: 'setMethods', position: 'linear', orientation: 'slerp', id: 'm1' }),
      { position: 'linear', orientation: 'slerp', tangents: 'catmull-rom', eulerOrder: 'ZXY', id: 'm1', time: 2.5 });
    const after = await read<number[]>(frame, 'animatedMatrix()');
    expect(after, 'the pose at 2.5 s changed with the methods').not.toEqual(before);
    expect(after).toEqual(await read(frame, 'sampleCore(2.5)'));
    expectState(await ask(page, { type: 'keyframe-studio', action: 'setMethods', tangents: 'forward-axis', eulerOrder: 'XYZ' }), { tangents: 'forward-axis', eulerOrder: 'XYZ' });
    expectState(await ask(page, { type: 'keyframe-studio', action: 'getState', id: 'x' }), { id: 'x', position: 'linear', time: 2.5 });
    for (const tangents of ['next-difference', 'sample-code-axis'] as const) {
      expectState(await ask(page, { type: 'keyframe-studio', action: 'setMethods', position: 'hermite', tangents }), { position: 'hermite', tangents });
      expect(await read(frame, 'animatedMatrix()'), `the lecture's ${tangents} tangents, as the core poses them`).toEqual(await read(frame, 'sampleCore(2.5)'));
    }

    // Junk: none of these is answered or changes anything.
    const { id: _, ...state } = await ask(page, { type: 'keyframe-studio', action: 'getState', id: 'before' });
    const junk: unknown[] = [
      null, 'play', 42, [], { action: 'play' }, { type: 'keyframe-studio' }, { type: 'other', action: 'play' },
      { type: 'keyframe-studio', action: 'explode' }, { type: 'keyframe-studio', action: 'play', extra: 1 },
      { type: 'keyframe-studio', action: 'seek' }, { type: 'keyframe-studio', action: 'seek', time: '2' },
      { type: 'keyframe-studio', action: 'seek', time: Number.NaN }, { type: 'keyframe-studio', action: 'seek', time: Infinity },
      { type: 'keyframe-studio', action: 'setMethods' }, { type: 'keyframe-studio', action: 'setMethods', position: 'spline9' },
      { type: 'keyframe-studio', action: 'setMethods', position: 'bezier', orientation: 3 },
      { type: 'keyframe-studio', action: 'play', id: { nested: true } }, { type: 'keyframe-studio', action: 'play', id: 'x'.repeat(101) },
      { type: 'keyframe-studio', event: 'state', time: 1, playing: true },
    ];
    const count = (await received(page)).length;
    for (const message of junk) await page.evaluate((m) => (window as unknown as { send: (m: unknown) => void }).send(m), message);
    await page.waitForTimeout(500);
    expect((await received(page)).length, 'no answer to junk').toBe(count);
    expect(await ask(page, { type: 'keyframe-studio', action: 'getState' }), 'the same state, and no id').toEqual(state);
    expect(await read(frame, 'playing()')).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('with ?embed=menu viewers switch the methods; a broken link says so in the frame', async () => {
    const { page, frame } = await openCoursePage(`?embed=menu${new URL(linkTo(inject('appUrl'), sharedDocument())).hash}`, 640, 360);
    const selects = frame.locator('.embed-method');
    expect(await selects.count()).toBe(2);
    await selects.first().selectOption({ label: 'Hermite' });
    await expect.poll(() => read<{ track: { position: string } }>(frame, 'document()').then((d) => d.track.position)).toBe('hermite');
    await page.screenshot({ path: 'test-results/e2e/embed-1-course-page-menu.png' });
    await page.context().close();

    const broken = await openCoursePage('?embed#d=AAAA');
    expect((await received(broken.page))[0].data).toMatchObject({ event: 'ready', error: 'badLink' });
    expect(await broken.frame.locator('.embed-notice').textContent()).toBe('This animation could not be loaded: the link is cut off or damaged (was it copied completely?).');
    await broken.page.screenshot({ path: 'test-results/e2e/embed-2-broken-link.png' });
    await broken.page.context().close();
  });
});
