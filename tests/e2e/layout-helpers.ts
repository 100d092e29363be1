// Helpers of the layout tests: a page at a given size (touch, zoom), and the geometry checks run in it.
import type { Browser, Page } from 'playwright-core';
import { inject } from 'vitest';

/** A window as the tests open it: CSS size, device pixel ratio (browser zoom), touch. */
export interface Screen {
  readonly name: string;
  readonly width: number;
  readonly height: number;
  /** 2 with half the CSS size: a 1920 × 1080 screen at 200 % browser zoom. */
  readonly scale?: number;
  readonly touch?: boolean;
  /** A phone: the timeline's markers must be a finger apart. */
  readonly phone?: boolean;
}

/** Opens the editor still (reduced motion) at `screen`, in a context of its own, and waits until it is ready. */
export async function openAt(browser: Browser, screen: Screen, suffix = ''): Promise<{ page: Page; errors: string[] }> {
  const context = await browser.newContext({
    viewport: { width: screen.width, height: screen.height },
    deviceScaleFactor: screen.scale ?? 1,
    hasTouch: screen.touch ?? false,
    isMobile: screen.phone ?? false,
    locale: 'en-US',
    reducedMotion: 'reduce',
    serviceWorkers: 'block',
  });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${inject('appUrl')}${suffix}`);
  await page.waitForFunction(() => window.__keyframeStudio?.ready === true, null, { timeout: 60_000 });
  return { page, errors };
}

/** Waits until the teaching views' code is in, no Settings folder is mid-fold, and two more frames are drawn (the dock and the camera have followed). */
export async function settle(page: Page): Promise<void> {
  await page.waitForFunction(() => !window.__keyframeStudio!.teachingLoading(), null, { timeout: 30_000 });
  // A Settings folder folds or unfolds over 300 ms (lil-gui's transition): measure the layout it ends in.
  await page.waitForFunction(() => !document.querySelector('.lil-gui.lil-transition'), null, { timeout: 30_000 });
  for (let i = 0; i < 2; i++) await page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
}

/** The Settings' fold (or unfold) under way: lil-gui's transitions of the folder's contents. */
const FOLDING = '.lil-gui.menu > .lil-children';

/**
 * What `measure` finds half-way through the Settings' fold (or unfold) that `toggle` starts, held `ms` into its
 * 300 ms as a slow frame under load sees it: the page's animations stand still meanwhile (DevTools' Animation
 * domain), so the fold cannot end before it is measured. Then the fold ends and the page settles.
 */
export async function duringFold<T>(page: Page, toggle: () => Promise<void>, measure: () => Promise<T>, ms = 40): Promise<T> {
  const devtools = await page.context().newCDPSession(page);
  await devtools.send('Animation.enable');
  await devtools.send('Animation.setPlaybackRate', { playbackRate: 0 });
  try {
    await toggle();
    await page.waitForFunction(({ folding, ms }) => {
      const fold = document.getAnimations().filter((a) => a.effect instanceof KeyframeEffect && a.effect.target?.matches(folding));
      // The height's transition starts a frame after the others (lil-gui sets the height to go to then).
      if (!fold.some((a) => a instanceof CSSTransition && a.transitionProperty === 'height')) return false;
      for (const a of fold) a.currentTime = ms;
      return true;
    }, { folding: FOLDING, ms }, { polling: 'raf', timeout: 10_000 });
    await page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
    return await measure();
  } finally {
    await page.evaluate((folding) => {
      for (const a of document.getAnimations()) if (a.effect instanceof KeyframeEffect && a.effect.target?.matches(folding)) a.finish();
    }, FOLDING);
    await devtools.send('Animation.setPlaybackRate', { playbackRate: 1 });
    await devtools.detach();
    await settle(page);
  }
}

/** The panels open now and whether the settings are unfolded. */
export async function panelsOpen(page: Page): Promise<{ compare: boolean; plots: boolean; construction: boolean; settings: boolean }> {
  return page.evaluate(() => {
    const t = window.__keyframeStudio!.teaching()?.fields;
    const gui = document.querySelector('.lil-gui.menu');
    return { compare: t?.compare ?? false, plots: t?.plots ?? false, construction: t?.construction ?? false, settings: !!gui && !gui.classList.contains('lil-closed') };
  });
}

/**
 * What is wrong with the layout, each as a sentence: a toolbar, panel, note or the timeline over the free area of
 * the 3D view; a key of the document whose point on screen is not in the 3D
 * view (another element on top, or inside the box of a toolbar, panel, note or the timeline, or off the window); a
 * toolbar button outside the window or under another element at its centre; a panel's heading in view under
 * another element at its centre; a compare legend shown whose first row is not in view; a compare tag out of the
 * free area; a note cut to a sliver; with `phone`, timeline markers closer than 24 px or a track narrower than 90 %
 * of the window.
 */
export function layoutProblems(page: Page, phone: boolean): Promise<string[]> {
  return page.evaluate((phone) => {
    const hook = window.__keyframeStudio!;
    const problems: string[] = [];
    const name = (e: Element | null): string => (e ? `<${e.tagName.toLowerCase()} class="${e.getAttribute('class') ?? ''}">` : 'nothing');
    const inside = (r: DOMRect, x: number, y: number): boolean => x >= r.left && x <= r.right && y >= r.top && y <= r.bottom;
    const shown = (e: Element): boolean => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden';
    /** What is seen of `e`: inside the dock or the notes (they scroll), only the part within their box. */
    const seen = (e: Element): DOMRect => {
      const r = e.getBoundingClientRect();
      const scroller = e.parentElement?.closest('.dock, .dock-info');
      if (!scroller) return r;
      const box = scroller.getBoundingClientRect();
      const top = Math.max(r.top, box.top);
      return new DOMRect(r.left, top, r.width, Math.max(0, Math.min(r.bottom, box.bottom) - top));
    };
    const ui = [...document.querySelectorAll('.toolbar, .dock > *, .dock-column > .dock-pinned, .dock-info > *, .timeline, .toast, .popup-menu')]
      .filter(shown).map((e) => [e, seen(e)] as const).filter(([, r]) => r.width > 0 && r.height > 0);
    const free = document.querySelector('.scene-free')!.getBoundingClientRect();
    for (const [e, r] of ui) {
      if (Math.min(r.right, free.right) - Math.max(r.left, free.left) > 0.5 && Math.min(r.bottom, free.bottom) - Math.max(r.top, free.top) > 0.5) problems.push(`${name(e)} is over the free area of the 3D view`);
    }
    // The compare legend's entries are never under a panel (the legend stays on top while the column scrolls).
    for (const chip of document.querySelectorAll('.compare-chip')) {
      if (!shown(chip)) continue;
      // Only the part in view of a legend that scrolls (sideways on a sheet, with the notes or the column).
      const box = seen(chip.closest('.compare-panel')!);
      const r = chip.getBoundingClientRect();
      const [x, y] = [(r.left + r.right) / 2, (r.top + r.bottom) / 2];
      if (!inside(box, x, y) || x > innerWidth) continue;
      const top = document.elementFromPoint(x, y);
      if (!chip.contains(top)) problems.push(`the legend's ${chip.textContent}: ${name(top)} is on top`);
    }
    // A legend shown is in view: its first row whole where the notes or the column show it (unless the user
    // unfolded the caption's words, which the notes scroll to).
    const legend = document.querySelector('.compare-panel');
    const unfolded = document.querySelector('.preset-caption-more[aria-expanded="true"]');
    const firstChip = legend && [...legend.querySelectorAll('.compare-chip')].find(shown);
    if (legend && firstChip && shown(legend) && !(unfolded && shown(unfolded))) {
      const [box, r] = [seen(legend), firstChip.getBoundingClientRect()];
      if (r.top < box.top - 0.5 || r.bottom > box.bottom + 0.5) problems.push(`the compare legend's first row (${Math.round(r.top)} to ${Math.round(r.bottom)}) is not in view (${Math.round(box.top)} to ${Math.round(box.bottom)})`);
    }
    // Compare mode's method tags stay in the free view (not under the notes, a panel or off the side).
    for (const tag of document.querySelectorAll('.compare-tag')) {
      if (!shown(tag) || parseFloat(getComputedStyle(tag).opacity) === 0) continue;
      const r = tag.getBoundingClientRect();
      if (r.left < free.left - 0.5 || r.right > free.right + 0.5 || r.top < free.top - 0.5) problems.push(`the tag ${tag.textContent} (${Math.round(r.left)} to ${Math.round(r.right)}, top ${Math.round(r.top)}) is out of the free view (${Math.round(free.left)} to ${Math.round(free.right)}, top ${Math.round(free.top)})`);
    }
    // No note is cut to a sliver where the notes end (a bit of a border under the legend reads as a fault).
    for (const note of document.querySelectorAll('.dock-info > *')) {
      if (!shown(note) || (unfolded && shown(unfolded))) continue;
      const [part, whole] = [seen(note).height, note.getBoundingClientRect().height];
      if (part > 0 && part < Math.min(whole - 0.5, 24)) problems.push(`only ${part.toFixed(1)} px of ${name(note)} (${Math.round(whole)} high) is in view in the notes`);
    }
    // Nothing covers a panel's heading (nor the settings' title bar) where the dock shows it.
    const dock = document.querySelector('.dock')!.getBoundingClientRect();
    for (const heading of document.querySelectorAll('.dock h2, .dock .lil-gui.menu > .lil-title')) {
      if (!shown(heading)) continue;
      const r = heading.getBoundingClientRect();
      const [x, y] = [(r.left + r.right) / 2, (r.top + r.bottom) / 2];
      if (!inside(dock, x, y) || x > innerWidth || y > innerHeight) continue;
      const top = document.elementFromPoint(x, y);
      if (!heading.contains(top)) problems.push(`the heading "${heading.textContent}": ${name(top)} is on top`);
    }
    const keys = hook.document().track.keys;
    keys.forEach((_, i) => {
      const p = hook.keyScreenPosition(i)!;
      const what = `key ${i + 1} at (${Math.round(p.x)}, ${Math.round(p.y)})`;
      if (p.x < 0 || p.y < 0 || p.x > innerWidth || p.y > innerHeight) return void problems.push(`${what} is off the ${innerWidth}×${innerHeight} window`);
      const top = document.elementFromPoint(p.x, p.y);
      if (top?.tagName !== 'CANVAS') problems.push(`${what}: ${name(top)} is on top`);
      for (const [e, r] of ui) if (inside(r, p.x, p.y)) problems.push(`${what} is inside ${name(e)}`);
    });
    for (const b of document.querySelectorAll('.toolbar button')) {
      if (!shown(b)) continue;
      const r = b.getBoundingClientRect();
      const what = `toolbar button ${b.getAttribute('aria-label') ?? b.className}`;
      if (r.left < 0 || r.top < 0 || r.right > innerWidth + 0.5 || r.bottom > innerHeight + 0.5) problems.push(`${what} is outside the window`);
      const top = document.elementFromPoint((r.left + r.right) / 2, (r.top + r.bottom) / 2);
      if (!top || !b.contains(top)) problems.push(`${what}: ${name(top)} is on top at its centre`);
      for (const [e, o] of ui) {
        if (e.contains(b)) continue;
        if (r.left < o.right && o.left < r.right && r.top < o.bottom && o.top < r.bottom) problems.push(`${what} overlaps ${name(e)}`);
      }
    }
    if (phone) {
      const track = document.querySelector('.tl-track')!.getBoundingClientRect();
      if (track.width < 0.9 * innerWidth) problems.push(`the timeline's track is ${Math.round(track.width)} px of ${innerWidth}`);
      const xs = keys.map((_, i) => hook.timelineKeyScreenPosition(i)!.x);
      for (let i = 1; i < xs.length; i++) if (xs[i] - xs[i - 1] < 24) problems.push(`timeline markers ${i} and ${i + 1} are ${(xs[i] - xs[i - 1]).toFixed(1)} px apart`);
    }
    return problems;
  }, phone);
}

/** The smallest font size on screen (CSS pixels, zoom included) among the elements that match `selector`; Infinity if none. */
export function smallestFont(page: Page, selector: string): Promise<number> {
  return page.evaluate((selector) => {
    let least = Infinity;
    for (const e of document.querySelectorAll(selector)) {
      if (e.getClientRects().length === 0 || !e.textContent?.trim()) continue;
      least = Math.min(least, parseFloat(getComputedStyle(e).fontSize) * (e.currentCSSZoom || 1));
    }
    return least;
  }, selector);
}

/**
 * What is wrong with the layout of the example open now, each as a sentence: more than one panel in view (the
 * settings apart, which only a column keeps open beside a panel), a free area for the 3D view under a third of the
 * width or a fifth of the height, a compare legend that is not in view or whose words are under 13 px; on a sheet, a
 * caption not in view in the notes or showing its words unasked.
 */
export function exampleProblems(page: Page, compare: boolean): Promise<string[]> {
  return page.evaluate((compare) => {
    const problems: string[] = [];
    const shown = (e: Element): boolean => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden';
    const dock = document.querySelector('.dock')!;
    const panels = [...dock.children].filter((e) => shown(e) && !e.matches('.dock-tabs, .dock-settings, .dock-pinned'));
    if (panels.length > 1) problems.push(`${panels.length} panels in view: ${panels.map((e) => e.className).join(', ')}`);
    const settings = document.querySelector('.lil-gui.menu');
    const sheet = document.querySelector('#overlay')!.classList.contains('dock-sheet');
    if (sheet && panels.length > 0 && settings && !settings.classList.contains('lil-closed')) problems.push('the settings are open on the sheet beside a panel');
    // On a sheet the example's caption is its title, in view in the notes without scrolling them; its words wait behind More.
    const caption = document.querySelector('.preset-caption');
    if (sheet && caption && shown(caption)) {
      const notes = document.querySelector('.dock-info')!.getBoundingClientRect();
      const r = caption.getBoundingClientRect();
      if (r.top < notes.top - 0.5 || r.bottom > notes.bottom + 0.5) problems.push(`the caption (${Math.round(r.top)} to ${Math.round(r.bottom)}) is not in view in the notes (${Math.round(notes.top)} to ${Math.round(notes.bottom)})`);
      if (shown(caption.querySelector('.preset-caption-text')!)) problems.push("the caption's words take the sheet's notes before More");
    }
    const free = document.querySelector('.scene-free')!.getBoundingClientRect();
    if (free.width < 0.3 * innerWidth || free.height < 0.2 * innerHeight) problems.push(`the free area is ${Math.round(free.width)}×${Math.round(free.height)}`);
    const legend = document.querySelector('.compare-panel');
    if (compare) {
      if (!legend || !shown(legend)) return [...problems, 'the compare legend is not shown'];
      const r = legend.getBoundingClientRect();
      if (r.top < 0 || r.left < 0 || r.right > innerWidth + 0.5 || r.bottom > innerHeight + 0.5) problems.push('the compare legend is outside the window');
      for (const e of legend.querySelectorAll('*')) {
        if (!shown(e) || ![...e.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && n.textContent!.trim())) continue;
        const size = parseFloat(getComputedStyle(e).fontSize) * ((e as HTMLElement).currentCSSZoom || 1);
        if (size < 13) problems.push(`the legend's "${e.textContent}" is ${size} px`);
      }
    } else if (legend && shown(legend)) problems.push('a compare legend is shown without compare mode');
    return problems;
  }, compare);
}
