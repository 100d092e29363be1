// Links with keys close in time: keys the smallest gap (1e-6 s) apart, far from the origin (x ≈ 1e6), open and
// show the object where the core poses it, with finite numbers all along; the link of the bug report (keys
// 1e-310 s apart, which once opened and then posed NaN, so that the airplane and its trajectory vanished) is
// refused with a message naming the keys, and the user's own work stays.
import { describe, expect, inject, it } from 'vitest';
import type { Key } from '../../web/core/types';
import { quatFromYawPitchRoll } from '../../web/state/document/StudioDocument';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { around, distinctColours } from './pixels';
import { linkTo, reopen, sharedDocument, storedDocument, toastText } from './share-helpers';

const browser = useBrowser();

/** The link of the bug report: Hermite keys at 0, 1e-310 and 1 s. */
const TOO_CLOSE = '#d=eNqNy7EKwzAMhOF3uVkFq930KsFDKIKKNHGQRaAYv3vpkNAMhXLb8X8NG4QJ4eN9gjRM-qqQoSFsVkgirKVaWFkgQyKmlAleYjyuzzh32gnr5cZnx3-5E7kSE_8g-bvEQ322UBCKmy57jvpUX9H7G9ZJRuA';

const key = (time: number, x: number, y: number, z: number, yaw: number): Key => ({ time, position: [x, y, z], rotation: quatFromYawPitchRoll(yaw) });
/** Pairs of keys 1e-6 s apart, a million units from the origin (whole units: a link keeps 6 significant digits). */
const KEYS: Key[] = [
  key(1, 999994, 1.2, 2, 60), key(1.000001, 999994, 1.2, 2, 70),
  key(2, 999997, 2.4, -1, 100), key(2.000001, 999997, 2.4, -1, 110),
  key(3, 1e6, 1.2, 1, 150),
];
const CAMERA = { position: [999989, 6, 13] as [number, number, number], target: [999997, 1.8, 0] as [number, number, number] };

const finite = (values: readonly number[]) => values.every(Number.isFinite);

describe('keys the smallest gap apart', () => {
  it('open from a link at huge coordinates, and the object is seen where the core poses it', async () => {
    const doc = sharedDocument({ camera: CAMERA });
    const link = linkTo(inject('appUrl'), { ...doc, track: { keys: KEYS, position: 'hermite', orientation: 'slerp', tangents: 'forward-axis' } });
    const app = await App.open(browser(), { suffix: new URL(link).hash });
    expect(await toastText(app, 'info', 'Opened a shared document')).toContain('Opened a shared document');
    expect(await app.page.locator('.toast.error').count(), 'no refusal').toBe(0);
    expect((await app.keys()).map((k) => k.time)).toEqual(KEYS.map((k) => k.time));

    // At the first key (the start), on the way by the arrow key and a click on the timeline, at the end.
    const moves: [string, () => Promise<void>][] = [
      ['the start', () => app.press('Home')],
      ['0.1 s on', () => app.press('ArrowRight')],
      ['t = 1.5 s', async () => app.click(await app.timelinePoint(1.5))],
      ['t = 2.5 s', async () => app.click(await app.timelinePoint(2.5))],
      ['the end', () => app.press('End')],
    ];
    for (const [i, [where, move]] of moves.entries()) {
      await move();
      await app.frame();
      const { pose } = await app.expectShownPoseFromCore();
      expect(finite(pose), `the shown matrix at ${where}`).toBe(true);
      expect(pose[12], `x at ${where}`).toBeGreaterThan(999990);
      const onScreen = await app.objectOnScreen();
      expect(onScreen.x, `the object at ${where} is inside the view`).toBeGreaterThan(0);
      expect(onScreen.y).toBeGreaterThan(0);
      expect(onScreen.x).toBeLessThan(app.page.viewportSize()!.width);
      const shot = await app.screenshot(`share-gap-${i}`);
      expect(distinctColours(shot, around(onScreen, 40)), `the shaded airplane at ${where}`).toBeGreaterThan(40);
    }
    for (let i = 0; i < KEYS.length; i++) {
      const p = await app.keyOnScreen(i);
      expect(finite([p.x, p.y]), `key ${i + 1} on screen`).toBe(true);
    }
    expect(finite((await app.read((h) => [1.0000005, 2.0000005].map((t) => h.sampleCore(t)))).flat()), 'inside the smallest gaps').toBe(true);
    await app.finish(); // no console error: three.js says 'Computed radius is NaN' for a NaN trajectory
  });

  it('closer than that (the bug report\'s link, 1e-310 s) are refused by name, and the user\'s work stays', async () => {
    const app = await App.open(browser());
    await app.press('1'); // the user's own work: linear
    await expect.poll(() => storedDocument(app, 'mine').then((d) => d?.track.position)).toBe('linear');
    const mine = await app.document();

    await reopen(app, `${inject('appUrl')}${TOO_CLOSE}`);
    expect(await toastText(app, 'error', 'could not be opened')).toBe(
      'The shared link could not be opened: track.keys[1].time: key 2’s time must be at least 0.000001 s after key 1’s. Your saved work is shown instead.',
    );
    expect(await app.document(), 'the own work is shown').toEqual(mine);
    expect((await storedDocument(app, 'mine'))?.track.position, 'and still stored').toBe('linear');
    expect(finite(await app.read((h) => h.animatedMatrix())), 'the shown matrix').toBe(true);
    const shot = await app.screenshot('share-gap-refused');
    expect(distinctColours(shot, around(await app.objectOnScreen(), 40)), 'the airplane is there').toBeGreaterThan(40);
    await app.finish();
  });

  it('says so in Japanese for a Japanese browser', async () => {
    const app = await App.open(browser(), { locale: 'ja-JP', suffix: TOO_CLOSE });
    expect(await toastText(app, 'error', '共有リンクを開けませんでした')).toBe(
      '共有リンクを開けませんでした: track.keys[1].time: キー2の時刻はキー1より 0.000001 秒以上後にしてください。 既定のシーンを表示しています。',
    );
    expect(finite(await app.read((h) => h.animatedMatrix()))).toBe(true);
    await app.finish();
  });
});
