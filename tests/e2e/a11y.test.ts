// axe-core over every page and state a person meets: the editor, every teaching view open at once, the help,
// the share and embed dialogs, the embedded player and the crowd page. No critical or serious violation.
// axe is put into the page through DevTools (page.evaluate), which the app's strict CSP does not govern:
// an inline <script> tag would be refused, as it should be.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, it } from 'vitest';
import type { Frame, Page } from 'playwright-core';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { playerFrame, useCourseHost } from './embed-helpers';

const browser = useBrowser();
const courseHost = useCourseHost();
const AXE_SOURCE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

interface Finding {
  id: string;
  impact: string;
  help: string;
  nodes: string[];
}

/** axe's critical and serious violations in `target`, each with (at most three of) the elements it found. */
async function axeViolations(target: Page | Frame): Promise<Finding[]> {
  if (!(await target.evaluate(() => 'axe' in window))) await target.evaluate(AXE_SOURCE);
  const violations = await target.evaluate(async () => {
    const axe = (window as unknown as { axe: { run(context: Document, options: object): Promise<{ violations: { id: string; impact: string; help: string; nodes: { target: string[] }[] }[] }> } }).axe;
    const result = await axe.run(document, { resultTypes: ['violations'] });
    return result.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.slice(0, 3).map((n) => n.target.join(' ')) }));
  });
  return violations.filter((v) => v.impact === 'critical' || v.impact === 'serious');
}

/**
 * axe's findings with every teaching view open, the panels shown one at a time: the one in front, then each
 * waiting one brought to the front by its tab (a panel behind a tab is not shown, so axe does not see it).
 */
async function teachingViolations(page: Page): Promise<Record<string, Finding[]>> {
  const found: Record<string, Finding[]> = { 'in front': await axeViolations(page) };
  for (const name of await page.locator('.dock-tab').allTextContents()) {
    await page.locator('.dock-tab', { hasText: name }).click();
    await page.locator('.dock > :not(.dock-waiting)').getByRole('heading', { name, exact: true }).waitFor({ state: 'visible' });
    found[name] = await axeViolations(page);
  }
  return found;
}

describe('axe finds no critical or serious violation', () => {
  it('in the editor, with every teaching view open, in the help and in the dialogs', async () => {
    const app = await App.open(browser());
    const page = app.page;
    expect(await axeViolations(page), 'the editor').toEqual([]);
    for (const key of ['c', 'p', 'b']) await app.press(key);
    await page.waitForFunction(() => !window.__keyframeStudio!.teachingLoading());
    await page.locator('.explain-panel .katex').first().waitFor({ state: 'visible' }); // KaTeX comes with the first formula
    await app.frame();
    // The construction panel in front (opened last), the plots behind their tab.
    expect(await teachingViolations(page), 'every teaching view open').toEqual({ 'in front': [], 'Motion plots': [] });
    await app.openHelp();
    expect(await axeViolations(page), 'the help').toEqual([]);
    await app.press('Escape');
    for (const tool of ['share', 'embed']) {
      const dialog = await app.openDialog(tool, `dialog.${tool}-dialog`);
      await app.frame();
      expect(await axeViolations(page), `the ${tool} dialog`).toEqual([]);
      await app.escape(dialog);
    }
    await app.finish();
  });

  it('in Japanese too', async () => {
    const app = await App.open(browser(), { locale: 'ja-JP' });
    for (const key of ['c', 'p', 'b']) await app.press(key);
    await app.page.waitForFunction(() => !window.__keyframeStudio!.teachingLoading());
    await app.frame();
    expect(await teachingViolations(app.page)).toEqual({ 'in front': [], '動きのグラフ': [] });
    await app.finish();
  });

  it('in the embedded player on a course page, with its method menu', async () => {
    const app = await App.open(browser());
    const src = `${new URL('?embed=menu', app.page.url()).href}`;
    await app.page.goto(`${courseHost()}?w=640&h=360&src=${encodeURIComponent(src)}`);
    const frame = await playerFrame(app.page);
    expect(await axeViolations(frame)).toEqual([]);
    await app.finish();
  });

  it('in the crowd page', async () => {
    const app = await App.open(browser(), { suffix: '?crowd=500' });
    await app.frame();
    expect(await axeViolations(app.page)).toEqual([]);
    await app.finish();
  });
});
