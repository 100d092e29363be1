// Messages have one place of their own: at every window size, with the settings and the teaching panels open,
// no toolbar, panel, badge or banner covers them, they never overlap one another, and each × closes its own.
// Info messages stay readable for at least 4 s after the first frame is drawn; errors stay until closed.
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { FIRST_FRAME_MARK } from '../../web/app/TestHook';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { linkTo, reopen, sharedDocument, storedDocument, toastText } from './share-helpers';

const browser = useBrowser();

const SIZES = [[360, 640], [640, 480], [1024, 768], [1280, 800], [1920, 1080]] as const;
/** Window sizes whose screenshots are kept in /tmp for a person to look at. */
const SHOWN_SIZES = new Set(['1024x768', '640x480', '360x640']);
const BROKEN_LINK = '#d=garbage';
const BROKEN_LINK_MESSAGE = 'The shared link could not be opened';
/** Everything else on screen that could cover a message or be covered by it. */
const SURROUNDINGS = '.brand, .tool-group, .method-badge, .lil-gui.menu, .timeline, .slot-banner, .teach-panel, .compare-panel, .preset-caption';

/**
 * What is wrong with the messages on screen, each as a sentence (none when their layout is right): a message
 * outside the window, two messages that overlap, a point of a message (corners, edge middles, centre, its ×)
 * where something else is on top, a message that overlaps a toolbar, panel, badge, banner or the timeline.
 */
function messageProblems(page: Page): Promise<string[]> {
  return page.evaluate((surroundings) => {
    const problems: string[] = [];
    const name = (e: Element | null): string => (e ? `<${e.tagName.toLowerCase()} class="${e.className}">` : 'nothing');
    const box = (r: DOMRect): string => `(${Math.round(r.left)}, ${Math.round(r.top)})–(${Math.round(r.right)}, ${Math.round(r.bottom)})`;
    const overlap = (a: DOMRect, b: DOMRect): boolean => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
    /** What is seen of `e`: its box cut by every scrolling or clipping box around it. */
    const seen = (e: Element): DOMRect => {
      let r = e.getBoundingClientRect();
      for (let a = e.parentElement; a; a = a.parentElement) {
        if (getComputedStyle(a).overflow === 'visible') continue;
        const c = a.getBoundingClientRect();
        const [left, top] = [Math.max(r.left, c.left), Math.max(r.top, c.top)];
        r = new DOMRect(left, top, Math.max(0, Math.min(r.right, c.right) - left), Math.max(0, Math.min(r.bottom, c.bottom) - top));
      }
      return r;
    };
    const messages = [...document.querySelectorAll('.toast')];
    const boxes = messages.map((m) => m.getBoundingClientRect());
    const others = [...document.querySelectorAll(surroundings)].filter((e) => e.getClientRects().length > 0);
    messages.forEach((message, i) => {
      const r = boxes[i];
      const what = `message “${(message.querySelector('.toast-text')?.textContent ?? '').slice(0, 40)}…” at ${box(r)}`;
      if (r.width < 40 || r.height < 20) problems.push(`${what} is not shown`);
      if (r.left < 0 || r.top < 0 || r.right > innerWidth || r.bottom > innerHeight) problems.push(`${what} is not inside the ${innerWidth}×${innerHeight} window`);
      for (let j = 0; j < i; j++) if (overlap(r, boxes[j])) problems.push(`${what} overlaps the message at ${box(boxes[j])}`);
      for (const other of others) if (overlap(r, seen(other))) problems.push(`${what} overlaps ${name(other)} at ${box(seen(other))}`);
      // Corners 2 px in (and as far again as the rounded corner takes away), the edges' middles, the centre.
      const corner = 2 + 0.3 * parseFloat(getComputedStyle(message).borderTopLeftRadius);
      const [x0, x1, y0, y1] = [r.left + corner, r.right - corner, r.top + corner, r.bottom - corner];
      const [xm, ym] = [(r.left + r.right) / 2, (r.top + r.bottom) / 2];
      const points: [string, number, number][] = [
        ['top left', x0, y0], ['top right', x1, y0], ['bottom left', x0, y1], ['bottom right', x1, y1],
        ['start', r.left + 2, ym], ['end', r.right - 2, ym], ['top', xm, r.top + 2], ['bottom', xm, r.bottom - 2], ['centre', xm, ym],
      ];
      const close = message.querySelector('.toast-close');
      if (close) {
        const c = close.getBoundingClientRect();
        points.push(['×', (c.left + c.right) / 2, (c.top + c.bottom) / 2]);
        if (c.width < 24 || c.height < 24) problems.push(`${what}: its × is only ${Math.round(c.width)}×${Math.round(c.height)} px`);
      } else problems.push(`${what} has no ×`);
      for (const [where, x, y] of points) {
        const top = document.elementFromPoint(x, y);
        if (!top || !message.contains(top)) problems.push(`${what}: at its ${where} (${Math.round(x)}, ${Math.round(y)}) ${name(top)} is on top`);
      }
    });
    return problems;
  }, SURROUNDINGS);
}

/** The badge or the banner where it overlaps a toolbar group (the messages' row makes the room above it smaller). */
function crowdedToolbar(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const overlap = (a: DOMRect, b: DOMRect): boolean => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
    const tools = [...document.querySelectorAll('.brand, .tool-group')].map((e) => [e.className, e.getBoundingClientRect()] as const);
    return [...document.querySelectorAll('.method-badge, .slot-banner')].filter((e) => e.getClientRects().length > 0).flatMap((e) =>
      tools.filter(([, r]) => overlap(e.getBoundingClientRect(), r)).map(([name]) => `${e.className} overlaps ${name}`));
  });
}

/** The texts of the messages on screen, oldest first. */
function shownMessages(app: App): Promise<string[]> {
  return app.page.locator('.toast .toast-text').allTextContents();
}

/** How many messages wait behind the count (0 when it is not shown). */
async function collapsedCount(app: App): Promise<number> {
  const more = app.page.locator('.toast-more');
  if (!(await more.isVisible())) return 0;
  return Number((await more.textContent())?.match(/\d+/)?.[0]);
}

/** Pages whose file choosers are caught. Playwright starts catching them only when asked, a moment later. */
const catching = new WeakSet<Page>();

/** Opens a .json file that is not a document with Ctrl+O (as a person picks one): an error message. */
async function openBrokenFile(app: App, name: string): Promise<void> {
  if (!catching.has(app.page)) {
    catching.add(app.page);
    app.page.on('filechooser', () => {});
    await app.page.evaluate(() => 0); // the request to catch them has gone through before the key is pressed
  }
  const [chooser] = await Promise.all([app.page.waitForEvent('filechooser', { timeout: 15_000 }), app.press('Control+o')]);
  await chooser.setFiles({ name, mimeType: 'application/json', buffer: Buffer.from('not json') });
  await toastText(app, 'error', `“${name}” could not be opened`);
}

/** Clicks the × of the message that holds `text` (with the mouse, at its centre) and checks that just that one went. */
async function closeByMouse(app: App, text: string): Promise<void> {
  const close = app.page.locator('.toast', { hasText: text }).locator('.toast-close');
  const c = (await close.boundingBox())!;
  await app.page.mouse.click(c.x + c.width / 2, c.y + c.height / 2);
  await expect.poll(async () => (await shownMessages(app)).some((m) => m.includes(text)), { timeout: 2000 }).toBe(false);
}

/** A broken link, a broken file and an info message, checked at `width` × `height`; then each × closes its message. */
async function checkStack(width: number, height: number, prepare?: (app: App) => Promise<void>): Promise<void> {
  const size = `${width}x${height}`;
  const app = await App.open(browser(), { width, height, suffix: BROKEN_LINK });
  await toastText(app, 'error', BROKEN_LINK_MESSAGE);
  await prepare?.(app);
  await openBrokenFile(app, 'notes.json');
  await app.press('s'); // snapping on: an info message
  await toastText(app, 'info', 'Snapping: on');
  await app.frame();
  // All three, or on a small screen the newest that fit and a count of the others.
  const shown = await shownMessages(app);
  const more = await collapsedCount(app);
  expect(shown.length + more, `${size}: ${JSON.stringify(shown)} and ${more} more`).toBe(3);
  if (width >= 1024) expect(more, `${size}: all three fit`).toBe(0);
  expect(shown.at(-1), 'the newest is shown').toContain('Snapping');
  if (SHOWN_SIZES.has(size)) await app.page.screenshot({ path: `/tmp/messages-${size}${prepare ? '-panels' : ''}.png` });
  expect(await messageProblems(app.page), size).toEqual([]);
  for (const text of ['Snapping', 'notes.json', BROKEN_LINK_MESSAGE]) {
    await closeByMouse(app, text);
    expect(await messageProblems(app.page), `${size}, after closing “${text}”`).toEqual([]);
  }
  expect(await shownMessages(app)).toEqual([]);
  expect(await collapsedCount(app)).toBe(0);
  await app.finish();
}

describe('where messages go', () => {
  for (const [width, height] of SIZES) {
    it(`at ${width}×${height} they stack clear of every toolbar, the settings, the badge and the timeline; each × closes its own`, async () => {
      await checkStack(width, height);
    });
  }

  for (const [width, height] of [[1280, 800], [1024, 768]] as const) {
    it(`at ${width}×${height} with the settings and every teaching panel open (C, P, B) nothing covers them`, async () => {
      await checkStack(width, height, async (app) => {
        for (const key of ['c', 'p', 'b']) await app.press(key);
        await app.waitFor((h) => !h.teachingLoading());
        await app.frame();
        const open = await app.page.locator('.lil-gui.menu').evaluate((menu) => !menu.classList.contains('lil-closed'));
        expect(open, 'the settings are open').toBe(true);
        const snapshot = await app.read((h) => h.teaching()!.fields);
        expect([snapshot.compare, snapshot.plots, snapshot.construction]).toEqual([true, true, true]);
      });
    });
  }

  for (const [width, height] of [[360, 640], [640, 480]] as const) {
    it(`at ${width}×${height} many messages with the “Back to my work” banner collapse to the newest with a count; none is lost`, async () => {
      const app = await App.open(browser(), { width, height });
      await app.press('1'); // the user's own work: linear
      await expect.poll(() => storedDocument(app, 'mine').then((d) => d?.track.position)).toBe('linear');
      await reopen(app, linkTo(inject('appUrl'), sharedDocument()));
      await toastText(app, 'info', 'Opened a shared document');
      expect(await app.page.locator('.slot-banner').isVisible(), 'the banner').toBe(true);
      const files = ['a.json', 'b.json', 'c.json', 'd.json', 'e.json'];
      for (const file of files) await openBrokenFile(app, file);
      await app.frame();
      const shown = await shownMessages(app);
      const more = await collapsedCount(app);
      expect(shown.length + more, `${JSON.stringify(shown)} and ${more} more`).toBe(6);
      expect(more, 'some are collapsed behind the count').toBeGreaterThan(0);
      expect(shown.at(-1), 'the newest is shown').toContain('e.json');
      await app.page.screenshot({ path: `/tmp/messages-${width}x${height}-many.png` });
      expect(await messageProblems(app.page)).toEqual([]);
      expect(await crowdedToolbar(app.page), 'the room the messages take leaves the badge and the banner clear of the toolbars').toEqual([]);
      // Closing the shown ones brings the collapsed ones back, newest first; every error comes round to be closed.
      const closed: string[] = [];
      for (let n = 0; n < 8 && (await shownMessages(app)).length > 0; n++) {
        const newest = (await shownMessages(app)).at(-1)!;
        await closeByMouse(app, newest);
        closed.push(newest);
        expect(await messageProblems(app.page), `after closing “${newest}”`).toEqual([]);
      }
      for (const file of files) expect(closed.some((m) => m.includes(file)), `${file}'s error was shown and closed`).toBe(true);
      expect(await collapsedCount(app)).toBe(0);
      await app.finish();
    });
  }
});

/** Holds back the first frame for `ms` (as a large document does). */
const slowFirstFrame = (ms: number): string => `(() => {
  const raf = window.requestAnimationFrame.bind(window);
  const until = performance.now() + ${ms};
  window.requestAnimationFrame = (cb) => performance.now() < until ? setTimeout(() => window.requestAnimationFrame(cb), 20) : raf(cb);
})();`;

/**
 * Waits until `ms` after the app's first drawn frame, as its performance mark says: the messages' time counts from
 * there, and the editor's `ready` comes later (it waits for the gizmo's code), later still under load.
 */
async function untilAfterFirstFrame(page: Page, ms: number): Promise<void> {
  const wait = await page.evaluate(({ mark, t }) => performance.getEntriesByName(mark)[0].startTime + t - performance.now(), { mark: FIRST_FRAME_MARK, t: ms });
  await page.waitForTimeout(Math.max(0, wait));
}

describe('how long messages stay', () => {
  it('a message shown before a slow first frame is readable 4 s after it; an error stays until its × closes it', async () => {
    const app = await App.open(browser(), { suffix: linkTo('', sharedDocument()), initScript: slowFirstFrame(3000) });
    const opened = app.page.locator('.toast.info', { hasText: 'Opened a shared document.' });
    expect(await opened.isVisible(), 'shown before the first frame').toBe(true);
    await openBrokenFile(app, 'notes.json');
    await untilAfterFirstFrame(app.page, 4100);
    expect(await opened.isVisible(), 'the info message 4 s after the first frame').toBe(true);
    expect(await opened.evaluate((e) => getComputedStyle(e).opacity), 'not fading yet').toBe('1');
    await untilAfterFirstFrame(app.page, 8500);
    expect(await opened.count(), 'the info message goes by itself').toBe(0);
    expect(await app.page.locator('.toast.error', { hasText: 'notes.json' }).isVisible(), 'the error 8.5 s after the first frame').toBe(true);
    await closeByMouse(app, 'notes.json');
    await app.finish();
  });

  it('errors are alerts, info messages a status; the × has a name and works from the keyboard', async () => {
    const app = await App.open(browser(), { suffix: BROKEN_LINK });
    await app.press('s');
    await toastText(app, 'info', 'Snapping: on');
    expect(await app.page.getByRole('alert').filter({ hasText: BROKEN_LINK_MESSAGE }).count()).toBe(1);
    expect(await app.page.getByRole('status').filter({ hasText: 'Snapping: on' }).count()).toBeGreaterThan(0);
    const error = app.page.locator('.toast.error');
    expect(await error.getByRole('button', { name: 'Close' }).count(), 'the × is a button named “Close”').toBe(1);
    // Backwards from the end of the page (past the timeline), as a keyboard user goes.
    let reached = false;
    for (let n = 0; n < 30 && !reached; n++) {
      await app.press('Shift+Tab');
      reached = await error.locator('.toast-close').evaluate((b) => b === document.activeElement);
    }
    expect(reached, 'the error’s × is reached with Shift+Tab').toBe(true);
    await app.press('Enter');
    await expect.poll(() => error.count()).toBe(0);
    await app.finish();
  });
});
