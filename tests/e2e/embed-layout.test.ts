// The embedded player as a course page shows it: framed tightly on the path, key numbers only (times when
// asked), the method badge (unless hidden), usable at the 358 × 360 a phone's max-width:100% gives; the Embed
// dialog's snippet is responsive; and with reduced motion the player starts still.
import type { Frame, Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { App } from './appDriver';
import { openPage, useBrowser } from './browser';
import { playerFrame, received, useCourseHost } from './embed-helpers';
import { linkTo, sharedDocument } from './share-helpers';

const browser = useBrowser();
const hostUrl = useCourseHost();

const hash = () => new URL(linkTo(inject('appUrl'), sharedDocument())).hash;

/** The course page with the player of `query` in a `w` × `h` iframe (`html`: a pasted snippet instead). */
async function openCoursePage(query: string, w: number, h: number, options: { width?: number; motion?: 'reduce' | 'no-preference' } = {}): Promise<{ page: Page; frame: Frame; errors: string[] }> {
  const { page, errors } = await openPage(browser(), { width: options.width ?? 1000, height: 800, reducedMotion: options.motion ?? 'reduce' });
  await page.goto(`${hostUrl()}?w=${w}&h=${h}&src=${encodeURIComponent(`${inject('appUrl')}${query}${hash()}`)}`);
  const frame = await playerFrame(page);
  await expect.poll(async () => (await received(page)).length).toBeGreaterThan(0);
  return { page, frame, errors };
}

interface Box { x: number; y: number; width: number; height: number; what: string }

/** The player's controls and labels as boxes in the frame, and whether each is the topmost element at its centre. */
function controls(frame: Frame): Promise<{ boxes: Box[]; covered: string[]; viewport: { width: number; height: number } }> {
  return frame.evaluate(() => {
    const selectors = ['.tl-button', '.tl-readout', '.tl-track', '.embed-method', '.embed-open', '.method-badge'];
    const elements = selectors.flatMap((s) => [...document.querySelectorAll<HTMLElement>(s)]).filter((e) => e.checkVisibility());
    const boxes = elements.map((e, i) => ({ ...e.getBoundingClientRect().toJSON(), what: `${e.className.split(' ')[0]}#${i}` }));
    const covered = elements.filter((e) => {
      const r = e.getBoundingClientRect();
      const top = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
      return !top || (!e.contains(top) && !(e.classList.contains('method-badge')));
    }).map((e) => e.className);
    return { boxes, covered, viewport: { width: innerWidth, height: innerHeight } };
  });
}

function overlaps(a: Box, b: Box): boolean {
  return a.x < b.x + b.width - 0.5 && b.x < a.x + a.width - 0.5 && a.y < b.y + b.height - 0.5 && b.y < a.y + a.height - 0.5;
}

/** The keys' screen box in the frame, as a share of the view below the top bar (menu, badge); and what of them the bar covers. */
async function keySpread(frame: Frame): Promise<{ inside: boolean; spanX: number; spanY: number; top: number; underBar: string[] }> {
  return frame.evaluate(() => {
    const hook = window.__keyframeStudio!;
    const canvas = document.querySelector('canvas')!.getBoundingClientRect();
    const bars = [...document.querySelectorAll('.embed-top > *')].map((e) => e.getBoundingClientRect());
    const barBottom = Math.max(canvas.top, ...bars.map((r) => r.bottom));
    const points = hook.document().track.keys.map((_, i) => hook.keyScreenPosition(i)!);
    const xs = points.map((p) => p.x), ys = points.map((p) => p.y);
    const height = canvas.bottom - barBottom;
    const hit = (a: DOMRect, b: DOMRect) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
    const labels = [...document.querySelectorAll<HTMLElement>('.key-label')].filter((l) => l.checkVisibility());
    return {
      inside: points.every((p) => p.x >= canvas.left && p.x <= canvas.right && p.y >= barBottom && p.y <= canvas.bottom),
      spanX: (Math.max(...xs) - Math.min(...xs)) / canvas.width,
      spanY: (Math.max(...ys) - Math.min(...ys)) / height,
      top: (Math.min(...ys) - barBottom) / height,
      underBar: labels.filter((l) => bars.some((b) => hit(l.getBoundingClientRect(), b))).map((l) => l.textContent!),
    };
  });
}

describe('embedded player layout', () => {
  it('at 358 × 360 with the method menu: every control inside the frame, none over another', async () => {
    const { page, frame, errors } = await openCoursePage('?embed=menu', 358, 360);
    await page.screenshot({ path: `${process.cwd()}/test-results/e2e/embed-358x360.png` });
    const { boxes, covered, viewport } = await controls(frame);
    expect(viewport).toEqual({ width: 358, height: 360 });
    expect(boxes.map((b) => b.what.split('#')[0])).toEqual(expect.arrayContaining(['tl-button', 'tl-readout', 'tl-track', 'embed-method', 'embed-open', 'method-badge']));
    for (const b of boxes) {
      expect(b.x >= 0 && b.y >= 0 && b.x + b.width <= 358 + 0.5 && b.y + b.height <= 360 + 0.5, `${b.what} inside the frame: ${JSON.stringify(b)}`).toBe(true);
    }
    const clashes = boxes.flatMap((a, i) => boxes.slice(i + 1).filter((b) => overlaps(a, b)).map((b) => `${a.what} × ${b.what}`));
    expect(clashes, 'controls over each other').toEqual([]);
    expect(covered, 'controls under something else').toEqual([]);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it.each([{ w: 358, h: 360, query: '?embed=menu' }, { w: 640, h: 360, query: '?embed' }, { w: 480, h: 270, query: '?embed' }])('frames the path tightly below the bar at $w × $h ($query)', async ({ w, h, query }) => {
    const { page, frame } = await openCoursePage(query, w, h);
    await frame.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    await page.screenshot({ path: `${process.cwd()}/test-results/e2e/embed-framed-${w}x${h}.png` });
    const spread = await keySpread(frame);
    expect(spread.inside, `every key in the view below the bar: ${JSON.stringify(spread)}`).toBe(true);
    expect(Math.max(spread.spanX, spread.spanY), 'the keys span most of the view one way (labels and the model take the rest; the loose framing: about a fifth)').toBeGreaterThan(0.45);
    expect(spread.top, 'no wide band of sky above the path').toBeLessThan(0.3);
    expect(spread.underBar, 'key labels under the menu or badge').toEqual([]);
    await page.context().close();
  });

  it('labels keys by number only; times and no badge when the address asks', async () => {
    const plain = await openCoursePage('?embed', 640, 360);
    await plain.page.screenshot({ path: `${process.cwd()}/test-results/e2e/embed-640x360.png` });
    expect(await plain.frame.locator('.key-label').allTextContents()).toEqual(['1', '2', '3', '4', '5']);
    expect(await plain.frame.locator('.method-badge').isVisible(), 'the badge by default').toBe(true);
    expect(await plain.frame.locator('.method-badge').textContent()).toContain('B-spline');
    await plain.page.context().close();

    const asked = await openCoursePage('?embed&times&badge=0', 640, 360);
    expect(await asked.frame.locator('.key-label').first().textContent()).toBe('1 · 1.00 s');
    expect(await asked.frame.locator('.method-badge').count()).toBe(0);
    await asked.page.context().close();
  });

  it('starts still with reduced motion, and plays at once without', async () => {
    const still = await openCoursePage('?embed', 480, 270, { motion: 'reduce' });
    expect((await received(still.page))[0].data.playing).toBe(false);
    await still.page.context().close();
    const moving = await openCoursePage('?embed', 480, 270, { motion: 'no-preference' });
    expect((await received(moving.page))[0].data.playing).toBe(true);
    await moving.page.context().close();
  });

  it('the Embed dialog gives a responsive snippet that fills a phone’s column at 16:9, with the chosen options', async () => {
    const app = await App.open(browser());
    await app.useTool('embed');
    const dialog = app.page.locator('.embed-dialog');
    const snippet = () => dialog.locator('textarea').inputValue();
    expect(await snippet()).toMatch(/ style="border:0;width:100%;max-width:640px;height:auto;aspect-ratio:16\/9"/);
    await dialog.getByLabel('Label the keys with their times').check();
    await dialog.getByLabel('Show the method badge').uncheck();
    expect(await snippet()).toMatch(/\?embed&amp;times&amp;badge=0#d=/);
    await dialog.getByLabel('Label the keys with their times').uncheck();
    await dialog.getByLabel('Show the method badge').check();
    const html = await snippet();
    await app.finish();

    const { page, errors } = await openPage(browser(), { width: 390, height: 844, reducedMotion: 'reduce' });
    await page.goto(`${hostUrl()}?html=${encodeURIComponent(html)}`);
    const frame = await playerFrame(page);
    const box = (await (await page.$('iframe'))!.boundingBox())!;
    expect(box.width, 'the column of a 390 px page with 20 px margins').toBe(350);
    expect(Math.abs(box.height - (350 * 9) / 16)).toBeLessThan(1);
    const { boxes } = await controls(frame);
    const clashes = boxes.flatMap((a, i) => boxes.slice(i + 1).filter((b) => overlaps(a, b)).map((b) => `${a.what} × ${b.what}`));
    expect(clashes).toEqual([]);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
