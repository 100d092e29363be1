// The selected key's TCB values in a real browser: shown with the TCB tangents only, a slider's drag is one
// undo step, a typed value is one edit.
import { describe, expect, it } from 'vitest';
import { App } from './appDriver';
import { useBrowser } from './browser';

const browser = useBrowser();

describe('the TCB fields', () => {
  it('appear with TCB tangents; dragging tension is one undo step; a typed continuity is one edit', async () => {
    const app = await App.open(browser());
    await app.press('2'); // Hermite
    for (let i = 0; i < 5; i++) await app.press('6'); // … → clamped → tcb
    await app.waitFor((h) => h.document().track.tangents === 'tcb');
    await app.press(']');
    await app.press(']');
    await app.waitFor((h) => h.selectedKey() === 1);
    await app.press('n');
    const section = app.page.locator('.tcb-fields');
    await section.waitFor({ state: 'visible', timeout: 20_000 });

    const slider = app.page.getByRole('slider', { name: 'Tension', exact: true });
    const box = (await slider.boundingBox())!;
    const y = box.y + box.height / 2;
    await app.page.mouse.move(box.x + box.width / 2, y);
    await app.page.mouse.down();
    for (let k = 1; k <= 8; k++) await app.page.mouse.move(box.x + box.width / 2 + (k * box.width) / 20, y);
    await app.page.mouse.up();
    await app.waitFor((h) => (h.document().track.keys[1].tcb?.[0] ?? 0) > 0.5);
    await app.page.screenshot({ path: '/tmp/tcb-fields.png' });
    await app.press('Control+z');
    await app.waitFor((h) => h.document().track.keys[1].tcb === undefined);

    const continuity = app.page.getByLabel('Continuity, number', { exact: true });
    await continuity.click();
    await continuity.fill('-0.5');
    await continuity.press('Enter');
    await app.waitFor((h) => h.document().track.keys[1].tcb?.[1] === -0.5);
    expect((await app.keys())[1].tcb).toEqual([0, -0.5, 0]);

    await continuity.evaluate((e) => (e as HTMLElement).blur());
    await app.press('1'); // linear: no tangents, no TCB fields
    await app.waitFor((h) => h.document().track.position === 'linear');
    await section.waitFor({ state: 'hidden' });
  });
});
