// A new version on the course site while the app is open: the worker installs it and waits; every open page of
// the app shows the prompt and keeps what it shows; only the page whose Reload is pressed reloads, into the new version.
import { createHash } from 'node:crypto';
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from './browser';
import { APP_PATH, DIST, openReady, startCourseSite, waitControlled, waitReady, workerContext, type CourseSite } from './offline-helpers';

const browser = useBrowser();
const SECOND_BUILD = '<!-- the second build -->';
let site: CourseSite;
let second: string;

/**
 * The build under test as a rebuild with one change in index.html makes it: the page changed, and the worker's
 * precache list with the page's new revision (the MD5 of the file, as vite-plugin-pwa writes it), so a new worker.
 */
function secondBuild(): string {
  const folder = mkdtempSync(join(tmpdir(), 'kf-second-build-'));
  cpSync(DIST, folder, { recursive: true });
  const html = readFileSync(join(folder, 'index.html'), 'utf8').replace('</body>', `${SECOND_BUILD}</body>`);
  writeFileSync(join(folder, 'index.html'), html);
  const sw = readFileSync(join(folder, 'sw.js'), 'utf8');
  const entry = /("revision":")[0-9a-f]{32}(","url":"index\.html")/;
  if (!entry.test(sw)) throw new Error('sw.js lists no revision of index.html');
  writeFileSync(join(folder, 'sw.js'), sw.replace(entry, `$1${createHash('md5').update(html).digest('hex')}$2`));
  return folder;
}

beforeAll(async () => {
  site = await startCourseSite();
  second = secondBuild();
});
afterAll(async () => {
  await site.stop();
  rmSync(second, { recursive: true, force: true });
});

/** When `page`'s document began: a reload makes a new one. */
const documentStart = (page: Page) => page.evaluate(() => performance.timeOrigin);

const isSecondBuild = async (page: Page) => (await page.content()).includes(SECOND_BUILD);
const prompt = (page: Page) => page.locator('.update-prompt');

describe('an update of the app', () => {
  it('prompts on every open page, reloads none by itself, and Reload switches only the page it is pressed on', async () => {
    const { context, errors } = await workerContext(browser());
    const teacher = await openReady(context, `${site.url}${APP_PATH}`);
    await waitControlled(teacher);
    await teacher.keyboard.press('1'); // the lecture goes on: linear position
    const teacherDocument = await documentStart(teacher);

    site.publish(second);
    const student = await openReady(context, `${site.url}${APP_PATH}`); // a navigation: the browser checks for a new worker
    await prompt(student).waitFor({ state: 'visible', timeout: 60_000 });
    await prompt(teacher).waitFor({ state: 'visible', timeout: 60_000 });
    expect(await prompt(teacher).getByRole('button', { name: 'Reload' }).isVisible()).toBe(true);
    await teacher.screenshot({ path: '/tmp/offline-update-prompt.png' });
    expect(await student.evaluate(async () => (await navigator.serviceWorker.getRegistration())?.waiting?.state)).toBe('installed');
    expect(await isSecondBuild(student), 'the new version waits').toBe(false);

    await student.getByRole('button', { name: 'Reload' }).click();
    await student.waitForFunction(() => !document.querySelector('.update-prompt'), null, { timeout: 60_000 });
    await waitReady(student);
    expect(await isSecondBuild(student), 'Reload opens the new version').toBe(true);

    // The teacher's page was not reloaded under their hands: same page, same state, the prompt still there.
    expect(await documentStart(teacher)).toBe(teacherDocument);
    expect(await teacher.evaluate(() => window.__keyframeStudio!.document().track.position)).toBe('linear');
    expect(await prompt(teacher).isVisible()).toBe(true);

    await prompt(teacher).getByRole('button', { name: 'Reload' }).click();
    await teacher.waitForFunction((before) => performance.timeOrigin !== before, teacherDocument, { timeout: 60_000 });
    await waitReady(teacher);
    expect(await isSecondBuild(teacher)).toBe(true);
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);

  it('Later closes the prompt and changes nothing', async () => {
    const { context } = await workerContext(browser());
    site.publish(DIST);
    const page = await openReady(context, `${site.url}${APP_PATH}`);
    await waitControlled(page);
    const before = await documentStart(page);
    site.publish(second);
    await page.evaluate(async () => void (await (await navigator.serviceWorker.getRegistration())!.update()));
    await prompt(page).getByRole('button', { name: 'Later' }).click();
    expect(await prompt(page).count()).toBe(0);
    expect(await documentStart(page)).toBe(before);
    expect(await isSecondBuild(page)).toBe(false);
    await context.close();
  }, 120_000);
});
