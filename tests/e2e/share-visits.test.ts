// What opens next is what was shown last: after a refused link the app shows the user's own work (and
// says so), and the next visit without a link, a reload or another tab resumes that work, not the
// shared document shown before the bad link. Orders of good links, bad links, plain visits and "Back to my
// work" are checked, with a reload after the last step (after every step in the first and last orders);
// tests/unit/autosave-slots.test.ts takes every order and reloads after every step, without a browser.
import { describe, expect, inject, it } from 'vitest';
import { encodeToHash } from '../../web/state/persistence/DocumentCodec';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { closeToasts, reopen, sharedDocument, storedDocument, toastText } from './share-helpers';

const browser = useBrowser();

/** The shared link (B-spline positions), and the same link cut short, as a bad copy of it would be. */
const good = encodeToHash(sharedDocument());
const bad = good.slice(0, 3 + 4 * Math.floor((good.length - 3) / 8));
/** A sequence loads the app a dozen times (each step, then a reload of it). */
const SLOW = 150_000;
const READY = () => (window as unknown as { __keyframeStudio?: { ready?: unknown } }).__keyframeStudio?.ready === true;

/** The documents told apart by their position method: the user's own, the shared one, the default scene. */
const POSITIONS = { mine: 'linear', shared: 'bspline', default: 'hermite' } as const;
type Shown = keyof typeof POSITIONS;
/** A step: how the app is opened ('own' is a link to the user's own work; 'back' clicks "Back to my work"), then what it must show and whether the banner is up. */
type Step = readonly ['good' | 'bad' | 'plain' | 'own' | 'back', Shown, boolean];

async function shown(app: App): Promise<string> {
  const position = (await app.document()).track.position;
  return (Object.keys(POSITIONS) as Shown[]).find((name) => POSITIONS[name] === position) ?? `another document (${position})`;
}

async function expectShown(app: App, what: string, [, doc, banner]: Step): Promise<void> {
  expect(await shown(app), what).toBe(doc);
  expect(await app.page.locator('.slot-banner').isVisible(), `${what}: the banner`).toBe(banner);
}

/** Opens the app as `step` says, in the same tab, as a new load. */
async function take(app: App, [action, doc]: Step, ownLink: string): Promise<void> {
  await closeToasts(app);
  if (action === 'back') {
    await app.page.locator('.slot-banner button').click();
    await toastText(app, 'info', 'Back to your own work.');
    return;
  }
  const hash = { good, bad, plain: '', own: ownLink }[action];
  await reopen(app, `${inject('appUrl')}${hash}`);
  const instead = doc === 'default' ? 'The default scene is shown instead.' : 'Your saved work is shown instead.';
  if (action === 'bad') expect((await toastText(app, 'error', 'could not be opened')).endsWith(instead), instead).toBe(true);
}

/** The user's own work: linear positions, no orientation interpolation, autosaved. Returns a link to it. */
async function makeOwnWork(app: App): Promise<string> {
  await app.press('1');
  await app.press('7');
  await expect.poll(() => storedDocument(app, 'mine').then((d) => d?.track.orientation)).toBe('none');
  return new URL(await app.page.evaluate(() => location.href)).hash;
}

async function run(steps: readonly Step[], ownWork = true, screenshot?: string, reloadEach = false): Promise<void> {
  const app = await App.open(browser());
  const ownLink = ownWork ? await makeOwnWork(app) : '';
  const names: string[] = [];
  for (const step of steps) {
    names.push(step[0]);
    const what = names.join(' → ');
    await take(app, step, ownLink);
    await expectShown(app, what, step);
    const last = step === steps[steps.length - 1];
    if (screenshot && last) await app.screenshot(screenshot);
    if (!last && !reloadEach) continue;
    await app.page.reload();
    await app.page.waitForFunction(READY, null, { timeout: 30_000 });
    await expectShown(app, `${what} → reload`, step);
    expect(await app.page.locator('.toast.info').filter({ hasText: 'Opened a shared document' }).count(), `${what} → reload: no news`).toBe(0);
  }
  // Another tab of the same browser(), without a link, opens the same.
  const tab = await app.page.context().newPage();
  await tab.goto(inject('appUrl'));
  await tab.waitForFunction(READY, null, { timeout: 30_000 });
  const position = await tab.evaluate('window.__keyframeStudio.document().track.position');
  expect(position, `${names.join(' → ')} → another tab`).toBe(POSITIONS[steps[steps.length - 1][1]]);
  await tab.close();
  await app.finish();
}

describe('the next visit opens what was shown last', () => {
  it('good link → bad link → plain visit: the user\'s own work, as the message said', async () => {
    await run([['good', 'shared', true], ['bad', 'mine', false], ['plain', 'mine', false]], true, 'share-8-plain-visit-after-bad-link', true);
  }, SLOW);

  it('a link to the user\'s own work after a shared one: the own work stays', async () => {
    await run([['good', 'shared', true], ['own', 'mine', false], ['plain', 'mine', false]]);
  }, SLOW);

  it('good → back → plain → bad → plain: "Back to my work" is what the next visits open', async () => {
    await run([['good', 'shared', true], ['back', 'mine', false], ['plain', 'mine', false], ['bad', 'mine', false], ['plain', 'mine', false]]);
  }, SLOW);

  it('without work of one\'s own, a first link becomes it: good link → bad link → plain visit shows that document, no banner', async () => {
    await run([['good', 'shared', false], ['bad', 'shared', false], ['plain', 'shared', false]], false);
  }, SLOW);

  it('with nothing saved, a bad link shows the default scene, and a reload of it is no shared document', async () => {
    await run([['bad', 'default', false], ['plain', 'default', false], ['good', 'shared', false], ['bad', 'shared', false]], false, undefined, true);
  }, SLOW);
});
