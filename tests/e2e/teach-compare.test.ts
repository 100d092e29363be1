// Compare mode in a real browser: the C key shows a path and a ghost per method (poses from the core), the
// legend hides a method, the orientation ghosts line up without overlapping, no method's tag covers a key label,
// another tag or a construction value, nor a key label or a value another value (a laptop with every view open,
// presenting too, a phone), C again puts the editor back.
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { ORIENTATION_METHODS, POSITION_METHODS } from '../../web/core/types';
import { useBrowser } from './browser';
import { openAt, panelsOpen, settle, type Screen } from './layout-helpers';
import { changedFraction, clickTime, frames, openStill, read, SCENE, teaching } from './teach-helpers';

const browser = useBrowser();

const translation = (m: readonly number[]) => [m[12], m[13], m[14]];
const distance = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

type Box = { left: number; top: number; right: number; bottom: number };

/**
 * The construction's values as drawn (each point's text is its ::after, which the page's DOM cannot measure: the
 * DevTools protocol's box model can), with the text.
 */
async function constructionTexts(page: Page): Promise<{ r: Box; text: string }[]> {
  type DomNode = { nodeId: number; attributes?: string[]; children?: DomNode[]; pseudoElements?: (DomNode & { pseudoType?: string })[] };
  const devtools = await page.context().newCDPSession(page);
  try {
    const { root } = await devtools.send('DOM.getDocument', { depth: -1 }) as { root: DomNode };
    const texts: { nodeId: number; text: string }[] = [];
    const walk = (node: DomNode): void => {
      const attributes = new Map<string, string>();
      for (let k = 0; k + 1 < (node.attributes?.length ?? 0); k += 2) attributes.set(node.attributes![k], node.attributes![k + 1]);
      const after = node.pseudoElements?.find((e) => e.pseudoType === 'after');
      if (after && attributes.get('class')?.split(' ').includes('cpoint') && attributes.get('data-label')) texts.push({ nodeId: after.nodeId, text: attributes.get('data-label')! });
      node.children?.forEach(walk);
    };
    walk(root);
    const found: { r: Box; text: string }[] = [];
    for (const { nodeId, text } of texts) {
      // A point the label renderer hides (display none) has no box.
      const box = await devtools.send('DOM.getBoxModel', { nodeId }).catch(() => null) as { model: { border: number[] } } | null;
      if (!box) continue;
      const xs = [0, 2, 4, 6].map((k) => box.model.border[k]);
      const ys = [1, 3, 5, 7].map((k) => box.model.border[k]);
      found.push({ r: { left: Math.min(...xs), top: Math.min(...ys), right: Math.max(...xs), bottom: Math.max(...ys) }, text });
    }
    return found;
  } finally {
    await devtools.detach();
  }
}

/**
 * Each shown method tag that meets a shown key label, another tag or a construction value, or is not wholly in the
 * free view (off the window's side, under a panel or the notes),
 * each key label but the selected one (placed first) that meets a construction value, and each two values that
 * meet, as "tag / label" (boxes as drawn, hidden or transparent ones apart).
 */
async function tagsOverLabels(page: Page): Promise<string[]> {
  const values = await constructionTexts(page);
  return page.evaluate((values) => {
    const boxes = (selector: string) => [...document.querySelectorAll<HTMLElement>(selector)].filter((e) => {
      if (!e.isConnected || e.getClientRects().length === 0) return false;
      const style = getComputedStyle(e);
      return style.visibility !== 'hidden' && parseFloat(style.opacity) > 0;
    }).map((e) => ({ r: e.getBoundingClientRect() as Box, text: e.textContent ?? '' }));
    const meet = (a: Box, b: Box): boolean => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
    const tags = boxes('.compare-tag');
    // The part of the view no toolbar, note or panel covers.
    const free = document.querySelector('.scene-free')!.getBoundingClientRect();
    const found: string[] = [];
    for (const [i, tag] of tags.entries()) {
      for (const other of [...boxes('.key-label'), ...tags.slice(i + 1), ...values]) if (meet(tag.r, other.r)) found.push(`${tag.text} / ${other.text}`);
      if (tag.r.left < free.left - 0.5 || tag.r.right > free.right + 0.5 || tag.r.top < free.top - 0.5) found.push(`${tag.text} (${Math.round(tag.r.left)} to ${Math.round(tag.r.right)}, top ${Math.round(tag.r.top)}) is out of the free view (${Math.round(free.left)} to ${Math.round(free.right)}, top ${Math.round(free.top)})`);
    }
    for (const label of boxes('.key-label:not(.selected)')) for (const value of values) if (meet(label.r, value.r)) found.push(`${label.text} / the value ${value.text}`);
    for (const [i, value] of values.entries()) for (const other of values.slice(i + 1)) if (meet(value.r, other.r)) found.push(`the values ${value.text} / ${other.text}`);
    return found;
  }, values);
}

describe('compare mode', () => {
  it('the C key shows one path and one ghost per method, each posed by the core, and changes the picture', async () => {
    const { page, errors } = await openStill(browser());
    await clickTime(page, 2.4);
    const before = await page.screenshot();
    expect(await read(page, (h) => h.teaching()), 'the views\' code is not fetched before C').toBeNull();

    await page.keyboard.press('c');
    const on = await teaching(page);
    expect(on.fields.compare).toBe(true);
    expect(on.trajectories.map((t) => t.method)).toEqual(POSITION_METHODS);
    for (const t of on.trajectories) {
      expect(t.visible, t.method).toBe(true);
      expect(t.segments, `${t.method}'s path is drawn`).toBeGreaterThan(100);
    }
    expect(new Set(on.trajectories.map((t) => t.color)).size).toBe(POSITION_METHODS.length);
    // The compared paths stand in for the trajectory; the ghosts (the current one solid) for the object.
    expect(on.mainTrajectoryVisible).toBe(false);
    expect(on.animatedObjectVisible).toBe(false);
    const ghosts = on.ghosts.filter((g) => g.visible);
    expect(ghosts.filter((g) => g.kind === 'position').map((g) => g.method)).toEqual(POSITION_METHODS);
    expect(ghosts.filter((g) => g.kind === 'orientation').map((g) => g.method)).toEqual(ORIENTATION_METHODS);

    // The current method's ghost is exactly the core's pose of the document's track.
    const doc = await read(page, (h) => h.document());
    const time = await read(page, (h) => h.time());
    const pose = await read(page, (h, t) => h.sampleCore(t), time);
    const current = ghosts.find((g) => g.kind === 'position' && g.method === doc.track.position)!;
    current.matrix.forEach((v, k) => expect(v).toBeCloseTo(pose[k], 5));
    // The methods differ in where they are now (Bézier and the B-spline do not pass through key 3, for one).
    const positions = ghosts.filter((g) => g.kind === 'position').map((g) => translation(g.matrix));
    expect(Math.max(...positions.map((p) => distance(p, positions[0])))).toBeGreaterThan(0.2);
    // The orientation ghosts stand side by side, at least a model's length apart: none overlaps another.
    const lineUp = ghosts.filter((g) => g.kind === 'orientation').map((g) => translation(g.matrix));
    for (let i = 0; i < lineUp.length; i++) for (let j = i + 1; j < lineUp.length; j++) expect(distance(lineUp[i], lineUp[j])).toBeGreaterThan(1.6);

    const after = await page.screenshot();
    expect(await changedFraction(page, before, after, SCENE)).toBeGreaterThan(0.02);
    expect(await page.locator('.compare-panel').isVisible()).toBe(true);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a legend toggle hides one method from the comparison (and shows it again)', async () => {
    const { page, errors } = await openStill(browser());
    await clickTime(page, 2.4);
    await page.keyboard.press('c');
    await teaching(page);
    const shown = await page.screenshot();
    const chip = page.locator('.compare-chip[data-method="bspline"]');
    expect(await chip.getAttribute('aria-pressed')).toBe('true');
    await chip.click();
    const hidden = await teaching(page);
    expect(hidden.fields.hiddenPositions).toEqual(['bspline']);
    expect(hidden.trajectories.find((t) => t.method === 'bspline')!.visible).toBe(false);
    expect(hidden.trajectories.filter((t) => t.visible)).toHaveLength(POSITION_METHODS.length - 1);
    expect(hidden.ghosts.find((g) => g.kind === 'position' && g.method === 'bspline')!.visible).toBe(false);
    expect(await chip.getAttribute('aria-pressed')).toBe('false');
    expect(await chip.isVisible(), 'the folded legend names the methods shown').toBe(false);
    expect(await changedFraction(page, shown, await page.screenshot(), SCENE)).toBeGreaterThan(0.001);

    await page.locator('.compare-chip[data-method="euler"]').click();
    const noEuler = await teaching(page);
    expect(noEuler.ghosts.filter((g) => g.kind === 'orientation' && g.visible).map((g) => g.method)).toEqual(ORIENTATION_METHODS.filter((m) => m !== 'euler'));

    // "All methods" unfolds the legend to the hidden ones too, with the hint; a click shows one again.
    const more = page.locator('.compare-more');
    expect(await more.getAttribute('aria-expanded')).toBe('false');
    await more.click();
    expect(await more.getAttribute('aria-expanded')).toBe('true');
    expect(await page.locator('.compare-hint').isVisible()).toBe(true);
    await chip.click();
    expect((await teaching(page)).trajectories.every((t) => t.visible)).toBe(true);
    expect(await chip.getAttribute('aria-pressed')).toBe('true');
    await more.click();
    expect(await page.locator('.compare-hint').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  // Where the tags ran into a key label before they were laid out together: the key named is selected in a second pass.
  // Presenting, the tags' words are larger and the scene smaller: the line-up's tags are wider than its spacing.
  const screens: readonly (Screen & { key: number; present?: boolean })[] = [
    { name: 'laptop 1024×768, every view open', width: 1024, height: 768, key: 2 },
    { name: 'projector 1024×768 presenting, every view open', width: 1024, height: 768, key: 2, present: true },
    { name: 'phone 390×844', width: 390, height: 844, touch: true, phone: true, key: 3 },
  ];
  for (const screen of screens) {
    it(`${screen.name}: no method's tag covers a key label, another tag or a construction value, nor a key label a value, at the keys' times and between, with key ${screen.key} selected or none`, async () => {
      const { page, errors } = await openAt(browser(), screen);
      for (const key of ['c', 'p', 'b', ...screen.present ? ['g'] : []]) await page.keyboard.press(key);
      // The settings too, where they stay open beside the panels (a sheet folds them, and so does presenting).
      if (!screen.phone && !screen.present && !(await panelsOpen(page)).settings) await page.locator('.lil-gui.menu > .lil-title').click();
      await settle(page);
      const shots = join(process.cwd(), 'test-results', 'e2e');
      mkdirSync(shots, { recursive: true });
      const found: string[] = [];
      for (const selected of [null, screen.key]) {
        while (selected !== null && await read(page, (h) => h.selectedKey()) !== selected - 1) await page.keyboard.press(']');
        for (const time of [1, 1.5, 2, 3, 4.5]) {
          await clickTime(page, time);
          const when = `at ${time} s${selected ? `, key ${selected} selected` : ''}`;
          for (const overlap of await tagsOverLabels(page)) found.push(`${when}: ${overlap}`);
          if (selected !== null) {
            const label = await page.locator('.key-label.selected').evaluate((e) => ({ text: e.textContent, shown: getComputedStyle(e).display !== 'none' }));
            if (!label.shown || !label.text?.includes('·')) found.push(`${when}: the selected key's label is ${label.shown ? `"${label.text}"` : 'hidden'}`);
          }
          if (time === screen.key - 1) await page.screenshot({ path: join(shots, `compare-tags-${screen.width}x${screen.height}${screen.present ? '-presenting' : ''}${selected ? '-selected' : ''}.png`) });
        }
      }
      expect(found).toEqual([]);
      expect(errors).toEqual([]);
      await page.context().close();
    }, 60_000);
  }

  it('scrubbing moves every ghost along its own path; C again leaves compare mode and restores the editor', async () => {
    const { page, errors } = await openStill(browser());
    await page.keyboard.press('c');
    await clickTime(page, 1.5);
    const early = await teaching(page);
    await clickTime(page, 3.5);
    const late = await teaching(page);
    for (const method of POSITION_METHODS) {
      const a = early.ghosts.find((g) => g.kind === 'position' && g.method === method)!;
      const b = late.ghosts.find((g) => g.kind === 'position' && g.method === method)!;
      expect(distance(translation(a.matrix), translation(b.matrix)), method).toBeGreaterThan(0.5);
    }
    await page.keyboard.press('c');
    const off = await teaching(page);
    expect(off.fields.compare).toBe(false);
    expect(off.ghosts.every((g) => !g.visible)).toBe(true);
    expect(off.mainTrajectoryVisible).toBe(true);
    expect(off.animatedObjectVisible).toBe(true);
    expect(await page.locator('.compare-panel').isVisible()).toBe(false);
    await frames(page);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
