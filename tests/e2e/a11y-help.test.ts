// The help, task by task (add keys, move and rotate, choose methods, play, look, share), each with mouse and
// touch first and then its keys, written for touch as well; on a phone it fits the width (no sideways scroll).
import { describe, expect, it } from 'vitest';
import { App } from './appDriver';
import { useBrowser } from './browser';

const browser = useBrowser();

/** Each section of the open help: its heading and its lists, in order, as "gestures" or "keys" with their rows. */
function helpSections(app: App) {
  return app.page.evaluate(() => [...document.querySelectorAll('.help-panel section')].map((s) => ({
    heading: s.querySelector('h3')!.textContent!,
    lists: [...s.querySelectorAll('dl')].map((dl) => ({
      kind: dl.classList.contains('help-gestures') ? 'gestures' : dl.querySelector('kbd') ? 'keys' : 'other',
      rows: [...dl.querySelectorAll('dt')].map((dt) => `${dt.textContent} = ${dt.nextElementSibling?.tagName === 'DD' ? dt.nextElementSibling.textContent : '(no dd)'}`),
    })),
  })));
}

describe('help', () => {
  it('is ordered by task, mouse and touch first, then keys, and every dt has its dd', async () => {
    const app = await App.open(browser());
    await app.openHelp('button');
    await app.screenshot('help-1280x800');
    const sections = await helpSections(app);
    expect(sections.map((s) => s.heading)).toEqual([
      'Add keys', 'Move and rotate keys', 'Choose the methods', 'Play', 'Look and learn', 'Save and share', 'More keys', 'Reading the trajectory',
    ]);
    for (const s of sections.slice(0, 6)) expect(s.lists.map((l) => l.kind), s.heading).toEqual(['gestures', 'keys']);
    expect(sections[0].lists[0].rows[0]).toBe('Click or tap the ground = adds a key there (after the selected key, else at the end)');
    expect(sections[0].lists[1].rows[0]).toBe('I = Add a key (after the selected key, else at the end)');
    expect(sections[2].lists[0].rows[0]).toBe('Settings → Interpolation = picks the position and the orientation method');
    const all = sections.flatMap((s) => s.lists.flatMap((l) => l.rows)).join('\n');
    expect(all).not.toContain('(no dd)');
    for (const word of ['tap', 'pinch', 'two fingers', 'Drag']) expect(all, word).toContain(word);
    // Every action with keys is there once: Space, the digits, Ctrl+Z…
    for (const keys of ['Space', '1', '0', 'W', 'C', 'Ctrl+Z', '?H']) expect(all.split('\n').filter((r) => r.startsWith(`${keys} = `)), keys).toHaveLength(1);
    await app.finish();
  });

  it('in Japanese, the same order in the slides’ words', async () => {
    const app = await App.open(browser(), { locale: 'ja-JP' });
    await app.openHelp();
    const sections = await helpSections(app);
    expect(sections.map((s) => s.heading).slice(0, 6)).toEqual(['キーを置く', 'キーを動かす・回す', '補間方法を選ぶ', '再生する', '見る・学ぶ', '保存・共有する']);
    expect(sections[0].lists[0].rows[0]).toBe('地面をクリック / タップ = そこにキーを追加 (選択中のキーの次、なければ最後)');
    await app.finish();
  });

  it('fits a 390 × 844 phone: nothing runs off to the side', async () => {
    const app = await App.open(browser(), { width: 390, height: 844 });
    await app.openHelp();
    await app.frame();
    const overflow = await app.page.evaluate(() => {
      const panel = document.querySelector('.help-panel')!;
      const right = panel.getBoundingClientRect().right;
      const out = [...panel.querySelectorAll('*')].filter((e) => e.getBoundingClientRect().right > right + 0.5).map((e) => e.outerHTML.slice(0, 60));
      return { panel: panel.scrollWidth - panel.clientWidth, page: document.documentElement.scrollWidth - innerWidth, right: right <= innerWidth, out };
    });
    expect(overflow).toEqual({ panel: 0, page: 0, right: true, out: [] });
    await app.screenshot('help-390x844');
    await app.finish();
  });
});
