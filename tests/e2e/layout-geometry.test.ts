// The layout never hides the scene: at projector, laptop, tablet and phone sizes (and at 150 % and 200 % browser
// zoom), normal and presenting, with the panels open in turn, every key of the document is in the 3D view (no
// toolbar, panel, note or timeline over it) and every toolbar button is free; on phones the timeline's track is
// the window's width with its markers a finger apart; presenting, key labels and explanations are ≥ 20 px. Every
// example (each as it opens, Page Down after Page Down) opens at most one panel, leaves the 3D view a free area
// that nothing covers, and shows the compare legend's words at 13 px at least.
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { useBrowser } from './browser';
import { PRESETS } from '../../web/state/presets';
import { duringFold, exampleProblems, layoutProblems, openAt, panelsOpen, settle, smallestFont, type Screen } from './layout-helpers';

const browser = useBrowser();

const SCREENS: readonly Screen[] = [
  { name: 'phone 360×640', width: 360, height: 640, touch: true, phone: true },
  { name: 'phone 390×844', width: 390, height: 844, touch: true, phone: true },
  { name: 'tablet 820×1180', width: 820, height: 1180, touch: true },
  { name: 'laptop 1024×768', width: 1024, height: 768 },
  { name: 'laptop 1280×800', width: 1280, height: 800 },
  { name: 'projector 1920×1080', width: 1920, height: 1080 },
  { name: '1920×1080 at 150 % zoom', width: 1280, height: 720, scale: 1.5 },
  { name: '1920×1080 at 200 % zoom', width: 960, height: 540, scale: 2 },
];

/** Screenshots for a person to look at (not tracked); docs/ keeps three, remade by scripts/docs-images.mjs (KF_DOCS_IMAGES=1). */
const SHOTS = join(process.cwd(), 'test-results', 'e2e');
const DOCS = process.env.KF_DOCS_IMAGES === '1' ? join(process.cwd(), 'docs') : SHOTS;

/** Key labels and the explanations that must be readable from the back of the hall while presenting. */
const PRESENTED_WORDS = '.key-label, .preset-caption-text, .explainer-text, .plot-legend, .compare-hint';

/**
 * Switches the views to `want` with their keys (C, P, B) and the settings by their title bar, as a person would;
 * says what is wrong with the layout half-way through the settings' fold (held there, as a slow frame sees it).
 */
async function setPanels(page: Page, want: { compare: boolean; plots: boolean; construction: boolean; settings: boolean }, phone = false): Promise<string[]> {
  const now = await panelsOpen(page);
  for (const [view, key] of [['compare', 'c'], ['plots', 'p'], ['construction', 'b']] as const) {
    if (now[view] !== want[view]) await page.keyboard.press(key);
  }
  await settle(page);
  if (now.settings === want.settings) return [];
  const midway = await duringFold(page, () => page.locator('.lil-gui.menu > .lil-title').click({ timeout: 10_000 }), () => layoutProblems(page, phone));
  return midway.map((p) => `half-way through the settings' fold: ${p}`);
}

/** Steps through every example with Page Down (a presenter's clicker), each checked as it opens. */
async function examplesProblems(page: Page, phone: boolean, label: string): Promise<string[]> {
  const problems: string[] = [];
  for (const preset of PRESETS) {
    await page.keyboard.press('PageDown');
    await page.waitForFunction((id) => window.__keyframeStudio!.teaching()?.caption === id, preset.id, { timeout: 30_000 });
    await settle(page);
    const found = [...await exampleProblems(page, preset.teach.compare), ...await layoutProblems(page, phone)];
    for (const p of found) problems.push(`${label}, example ${preset.id}: ${p}`);
  }
  return problems;
}

/** On a phone the caption's More shows its words in view in the notes (scrolled there), and folds them again. */
async function captionMoreProblems(page: Page): Promise<string[]> {
  const more = page.locator('.preset-caption-more');
  const words = page.locator('.preset-caption-text');
  await more.tap();
  await words.waitFor({ state: 'visible' });
  await settle(page);
  const problems = await page.evaluate(() => {
    const r = document.querySelector('.preset-caption-text')!.getBoundingClientRect();
    const notes = document.querySelector('.dock-info')!.getBoundingClientRect();
    return r.top >= notes.top - 0.5 && r.top + 18 <= notes.bottom + 0.5 ? [] : [`its words (from ${Math.round(r.top)}) are not in view in the notes (${Math.round(notes.top)} to ${Math.round(notes.bottom)})`];
  });
  problems.push(...await layoutProblems(page, true));
  await page.screenshot({ path: join(SHOTS, `layout-${page.viewportSize()!.width}-caption-more.png`) });
  await more.tap();
  await words.waitFor({ state: 'hidden' });
  return problems.map((p) => `the caption unfolded: ${p}`);
}

const NONE = { compare: false, plots: false, construction: false, settings: false };
const ALL = { compare: true, plots: true, construction: true, settings: true };

describe('layout geometry', () => {
  for (const screen of SCREENS) {
    it(`${screen.name}: keys and toolbar clear, normal and presenting, with the panels in turn`, async () => {
      const { page, errors } = await openAt(browser(), screen);
      const states = [{ ...NONE }, { ...NONE, compare: true, construction: true }, { ...ALL }];
      const problems: string[] = [];
      const check = async (label: string): Promise<void> => {
        for (const p of await layoutProblems(page, screen.phone ?? false)) problems.push(`${label}: ${p}`);
      };
      for (const state of states) {
        const midway = await setPanels(page, state, screen.phone).catch((e: Error) => [`switching to ${JSON.stringify(state)}: ${e.message.split('\n')[0]}`]);
        await check(JSON.stringify(await panelsOpen(page)));
        problems.push(...midway);
      }
      expect.soft(problems).toEqual([]);
      if (screen.width === 1280 && !screen.scale) await page.screenshot({ path: join(DOCS, 'layout-panels-1280x800.png') });
      if (screen.width === 390) await page.screenshot({ path: join(DOCS, 'layout-phone-390x844.png') });
      mkdirSync(SHOTS, { recursive: true });
      await page.screenshot({ path: join(SHOTS, `layout-${screen.width}x${screen.height}-all.png`) });
      // Every example at each size without browser zoom, and at 200 % (the projector's zoom) too.
      if (!screen.scale || screen.scale === 2) problems.push(...await examplesProblems(page, screen.phone ?? false, 'examples'));
      if (screen.phone) problems.push(...await captionMoreProblems(page));

      await page.keyboard.press('g');
      problems.push(...await setPanels(page, { ...ALL, settings: false }, screen.phone));
      expect(await page.evaluate(() => document.documentElement.classList.contains('presenting'))).toBe(true);
      await check('presenting, compare + plots + construction');
      expect(await smallestFont(page, PRESENTED_WORDS)).toBeGreaterThanOrEqual(20);
      if (screen.width === 1920) await page.screenshot({ path: join(DOCS, 'layout-presenting-1920x1080.png') });
      await page.screenshot({ path: join(SHOTS, `layout-${screen.width}x${screen.height}-presenting.png`) });
      // The clicker goes on from the last example to the first.
      if (screen.width === 1920) problems.push(...await examplesProblems(page, false, 'presenting'));

      expect(problems).toEqual([]);
      expect(errors).toEqual([]);
      await page.context().close();
    }, 180_000);
  }
});
