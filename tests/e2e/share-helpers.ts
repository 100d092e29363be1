// Helpers of the sharing, autosave, undo and embed tests (share-*.test.ts, embed-*.test.ts): opening
// documents by link, reading the address bar, the messages, and edits made with real input.
import { expect } from 'vitest';
import type { Key } from '../../web/core/types';
import { decodeHash, encodeToHash } from '../../web/state/persistence/DocumentCodec';
import type { SavedDocument } from '../../web/state/persistence/savedDocument';
import { toSavedDocument } from '../../web/state/persistence/documentIo';
import { defaultDocument } from '../../web/state/document/StudioDocument';
import type { App } from './appDriver';
import { distance } from './appDriver';

/** Records Content-Security-Policy violations in `window.__cspViolations` (an init script, before the app runs). */
export const RECORD_CSP_VIOLATIONS = `(() => {
  window.__cspViolations = [];
  document.addEventListener('securitypolicyviolation', (e) => window.__cspViolations.push(e.violatedDirective + ' ' + e.blockedURI + ' ' + (e.sample || '')));
})();`;

/** The CSP violations seen so far in the page. */
export function cspViolations(app: App): Promise<string[]> {
  return app.page.evaluate(() => (window as unknown as { __cspViolations?: string[] }).__cspViolations ?? ['(not recorded)']);
}

/** The default document with its work changed (`playbackSpeed`, the track's methods), as a link would carry it. */
export function sharedDocument(patch: Partial<SavedDocument> = {}): SavedDocument {
  const doc = toSavedDocument(defaultDocument(), { camera: { position: [-6, 5, 11], target: [0, 1.5, 0] }, model: { kind: 'builtin', name: 'airplane' } });
  return { ...doc, track: { ...doc.track, position: 'bspline', orientation: 'euler', eulerOrder: 'ZXY' }, view: { ...doc.view, playbackSpeed: 0.5 }, ...patch };
}

/** The app's address with `doc` in the hash. */
export function linkTo(base: string, doc: SavedDocument): string {
  return `${base}${encodeToHash(doc)}`;
}

/** Loads `url` as a new page in the same tab (same storage): via about:blank, so a changed hash is a new load too. */
export async function reopen(app: App, url: string): Promise<void> {
  await app.page.goto('about:blank');
  await app.page.goto(url);
  await app.page.waitForFunction(() => (window as unknown as { __keyframeStudio?: { ready?: unknown } }).__keyframeStudio?.ready === true, null, { timeout: 30_000 });
}

/** The document in the page's address bar (decoded here, by the same codec). */
export async function addressDocument(app: App): Promise<SavedDocument | null> {
  const result = decodeHash(await app.page.evaluate(() => location.hash));
  return result.ok ? result.document : null;
}

/**
 * Whether two saved cameras are the same to within rounding: the orbit controls clamp the target's length at each
 * frame, which moves it by an ulp without telling (no 'change', so nothing is saved for it).
 */
export function sameCamera(a: SavedDocument['camera'], b: SavedDocument['camera']): boolean {
  if (!a || !b) return a === b;
  const close = (x: readonly number[], y: readonly number[]): boolean => x.every((v, i) => Math.abs(v - y[i]) <= 1e-9 * Math.max(1, Math.abs(v)));
  return close(a.position, b.position) && close(a.target, b.target);
}

/** Waits until the address bar holds the current document (it follows edits after a short delay). */
export async function waitForAddress(app: App): Promise<SavedDocument> {
  const same = (k: keyof SavedDocument, a: SavedDocument, b: SavedDocument): boolean =>
    k === 'camera' ? sameCamera(a.camera, b.camera) : JSON.stringify(a[k]) === JSON.stringify(b[k]);
  const differences = async (): Promise<string[]> => {
    const [inAddress, current] = [await addressDocument(app), await app.read((h) => h.savedDocument())];
    if (!inAddress) return ['the address holds no document'];
    const keys = new Set([...Object.keys(inAddress), ...Object.keys(current)]) as Set<keyof SavedDocument>;
    return [...keys].filter((k) => !same(k, inAddress, current))
      .map((k) => `${String(k)}: address ${JSON.stringify(inAddress[k])} / current ${JSON.stringify(current[k])}`);
  };
  // On failure the message says which fields differ (a camera moved by the app after the last write, for one).
  await expect.poll(differences, { timeout: 20_000 }).toEqual([]);
  return (await addressDocument(app))!;
}

/** The stored document of `slot` (parsed JSON), or null. */
export function storedDocument(app: App, slot: 'mine' | 'link'): Promise<SavedDocument | null> {
  return app.page.evaluate((key) => {
    const text = localStorage.getItem(key);
    return text === null ? null : (JSON.parse(text) as SavedDocument);
  }, `keyframe-studio:${slot}`);
}

/** Waits for a message of `kind` containing `text`; returns its whole text. */
export async function toastText(app: App, kind: 'error' | 'info', text: string, timeout = 10_000): Promise<string> {
  const toast = app.page.locator(`.toast.${kind}`).filter({ hasText: text }).first();
  await toast.waitFor({ state: 'visible', timeout });
  return (await toast.locator('.toast-text').textContent()) ?? '';
}

/** Closes every message on screen (so the next one is seen alone). */
export async function closeToasts(app: App): Promise<void> {
  for (const close of await app.page.locator('.toast-close').all()) await close.click().catch(() => {});
}

/** The samples of the core at `times` (each a 16-number pose). */
export function posesAt(app: App, times: readonly number[]): Promise<number[][]> {
  return app.read((h, ts) => ts.map((t) => h.sampleCore(t)), times);
}

/** Times over the default track and beyond its ends. */
export const SAMPLE_TIMES = Array.from({ length: 41 }, (_, i) => 0.5 + i * 0.125);

/**
 * Drags the selected key's translate arrow `axis` by `pixels` along the axis on screen, in `steps`
 * moves; resolves once the key moved. The key must be selected and the gizmo translating.
 */
export async function dragGizmo(app: App, index: number, axis: 'X' | 'Y' | 'Z', pixels: number, steps = 12): Promise<void> {
  await app.frame();
  const handle = await app.read((h, a) => h.gizmoHandleScreenPosition(a), axis);
  expect(handle, `the ${axis} arrow of the gizmo`).not.toBeNull();
  const before: Key = (await app.keys())[index];
  const [x, y, z] = before.position;
  const from = await app.worldOnScreen([x, y, z]);
  const unit = await app.worldOnScreen([x + (axis === 'X' ? 1 : 0), y + (axis === 'Y' ? 1 : 0), z + (axis === 'Z' ? 1 : 0)]);
  const length = distance(from, unit);
  const to = { x: handle!.x + ((unit.x - from.x) / length) * pixels, y: handle!.y + ((unit.y - from.y) / length) * pixels };
  await app.drag(handle!, to, steps);
  await app.waitFor((h, [i, p]) => JSON.stringify(h.document().track.keys[i].position) !== JSON.stringify(p), [index, before.position] as const);
}

/** Drags key `index`'s timeline marker to `time` (in several moves: one continuous edit). */
export async function dragMarker(app: App, index: number, time: number): Promise<void> {
  const marker = await app.timelineKey(index);
  await app.drag(marker, await app.timelinePoint(time), 10);
}

/** Orbits the camera by dragging over an empty part of the floor (a drag, so no key is added), and waits until it settles. */
export async function orbit(app: App, dx: number, dy: number): Promise<void> {
  const before = await app.read((h) => h.camera());
  await app.drag({ x: 880, y: 620 }, { x: 880 + dx, y: 620 + dy }, 10);
  await app.waitFor((h, c) => JSON.stringify(h.camera()) !== JSON.stringify(c), before);
  await settleCamera(app);
}

/** Waits until the camera stops moving (the orbit controls glide on for a moment after a drag). */
export async function settleCamera(app: App): Promise<void> {
  let last: number[] = [];
  await expect.poll(async () => {
    await app.frame();
    const camera = await app.read((h) => h.camera());
    const now = camera ? [...camera.position, ...camera.target] : [];
    const still = now.length === last.length && now.every((x, i) => Math.abs(x - last[i]) < 1e-7);
    last = now;
    return still;
  }, { timeout: 10_000, interval: 50 }).toBe(true);
}
