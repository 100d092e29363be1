// Undo and redo in a real browser: through a sequence of every kind of edit, made with clicks, drags
// and keys, Ctrl+Z (and the toolbar button) returns each earlier document in turn, Ctrl+Shift+Z and
// Ctrl+Y go forward again, and a whole gizmo drag or timeline drag is one step.
import { describe, expect, it } from 'vitest';
import type { StudioDocument } from '../../web/state/document/StudioDocument';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { dragGizmo, dragMarker } from './share-helpers';

const browser = useBrowser();

/** Waits until the document differs from `before`; returns it. */
async function changedFrom(app: App, before: StudioDocument, what: string): Promise<StudioDocument> {
  await app.waitFor((h, b) => JSON.stringify(h.document()) !== b, JSON.stringify(before)).catch(() => {
    throw new Error(`${what}: the document did not change`);
  });
  return app.document();
}

/** Each edit, made as a person makes it; each must change the document. */
const EDITS: readonly { what: string; run: (app: App) => Promise<void> }[] = [
  { what: 'add a key by clicking the floor', run: (app) => app.clickGround(1, 3.5) },
  { what: 'move it with the gizmo (one drag of 12 moves)', run: (app) => dragGizmo(app, 5, 'X', 100, 12) },
  {
    what: 'rotate it with the gizmo', run: async (app) => {
      await app.press('e');
      await app.frame();
      const key = await app.keyOnScreen(5);
      await app.drag(key, { x: key.x + 70, y: key.y - 30 }, 10);
    },
  },
  { what: 'retime key 3 by dragging its timeline marker', run: (app) => dragMarker(app, 2, 3.5) },
  {
    what: 'type a time for key 2', run: async (app) => {
      await app.selectKeyOnTimeline(1);
      const field = app.page.locator('#key-time-field');
      await field.fill('1.6');
      await field.press('Enter');
    },
  },
  { what: 'delete key 4 with the Delete key', run: async (app) => { await app.selectKeyOnTimeline(3); await app.press('Delete'); } },
  { what: 'position method: Bézier (key 3)', run: (app) => app.press('3') },
  { what: 'position method: Hermite from the menu', run: (app) => app.chooseInMenu('Position', 'Hermite') },
  { what: 'Hermite tangents (key 6)', run: (app) => app.press('6') },
  { what: 'orientation: Euler angles (key 8)', run: (app) => app.press('8') },
  { what: 'Euler order (key 0)', run: (app) => app.press('0') },
  {
    what: 'drag the speed slider in the menu (one step however far)', run: async (app) => {
      const box = (await app.page.locator('.lil-controller', { hasText: 'Speed' }).locator('.lil-slider').boundingBox())!;
      await app.drag({ x: box.x + box.width * 0.2, y: box.y + box.height / 2 }, { x: box.x + box.width * 0.7, y: box.y + box.height / 2 }, 10);
    },
  },
  { what: 'hide the trajectory (key T)', run: (app) => app.press('t') },
  { what: 'hide the labels from the menu', run: (app) => app.page.getByLabel('Labels', { exact: true }).click() },
];

describe('undo and redo', () => {
  it('step back through every kind of edit and forward again, one edit at a time', async () => {
    const app = await App.open(browser());
    const undo = app.toolButton('undo');
    const redo = app.toolButton('redo');
    expect(await undo.isDisabled(), 'nothing to undo at first').toBe(true);
    expect(await redo.isDisabled()).toBe(true);

    const states = [await app.document()];
    for (const { what, run } of EDITS) {
      await run(app);
      states.push(await changedFrom(app, states.at(-1)!, what));
    }
    expect(await undo.isDisabled()).toBe(false);
    await app.press('Escape');
    // The drags did what they say (so undoing each in one step undoes a whole drag).
    expect(states[2].track.keys[5].position, 'the gizmo moved key 6').not.toEqual(states[1].track.keys[5].position);
    expect(states[3].track.keys[5].rotation, 'the gizmo rotated key 6').not.toEqual(states[2].track.keys[5].rotation);
    expect(states[3].track.keys[5].position).toEqual(states[2].track.keys[5].position);
    expect(states[4].track.keys[2].time, 'the marker drag retimed key 3').toBeCloseTo(3.5, 1);

    // Back, one step per Ctrl+Z (the last few with the toolbar button).
    for (let i = states.length - 2; i >= 0; i--) {
      if (i < 3) await undo.click();
      else await app.press('Control+z');
      await app.waitFor((h, s) => JSON.stringify(h.document()) === s, JSON.stringify(states[i])).catch(() => {});
      expect(await app.document(), `undo "${EDITS[i].what}"`).toEqual(states[i]);
    }
    expect(await undo.isDisabled(), 'nothing left to undo').toBe(true);
    await app.press('Control+z');
    expect(await app.document()).toEqual(states[0]);

    // Forward again: Ctrl+Shift+Z, Ctrl+Y and the toolbar button in turn.
    const forward = ['Control+Shift+z', 'Control+y', 'button'];
    for (let i = 1; i < states.length; i++) {
      const how = forward[i % 3];
      if (how === 'button') await redo.click();
      else await app.press(how);
      await app.waitFor((h, s) => JSON.stringify(h.document()) === s, JSON.stringify(states[i])).catch(() => {});
      expect(await app.document(), `redo "${EDITS[i - 1].what}" (${how})`).toEqual(states[i]);
    }
    expect(await redo.isDisabled(), 'nothing left to redo').toBe(true);
    await app.screenshot('share-5-undo-toolbar');
    await app.finish();
  });

  it('Ctrl+Z in the key-time field undoes the typing, not the document', async () => {
    const app = await App.open(browser());
    await app.press('2');
    await app.press('4');
    await app.selectKeyOnTimeline(2);
    const field = app.page.locator('#key-time-field');
    await field.click();
    await field.fill('3.3');
    const before = await app.document();
    await field.press('Control+z');
    expect(await app.document(), 'the document is untouched while typing').toEqual(before);
    await field.press('Escape');
    await app.press('Control+z');
    expect((await app.document()).track.position, 'outside the field Ctrl+Z undoes the last edit').toBe('hermite');
    await app.finish();
  });
});
