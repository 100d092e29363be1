// Registers the offline worker (web/sw/sw.ts, built as sw.js beside index.html; its scope is that folder) and,
// on the editor and the crowd page, shows the prompt when a new version waits. Loaded after the first frame.
import 'virtual:strings/offline'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import { Workbox } from 'workbox-window';
import type { Localizer } from '../strings';
import { UpdatePrompt } from './UpdatePrompt';

/**
 * Registers the worker. `localizer` is the page's, for the prompt; the embedded player passes null and shows none
 * (a new version then starts with the next visit after every page of the app has closed).
 */
export async function registerOfflineWorker(localizer: Localizer | null): Promise<void> {
  const workbox = new Workbox('./sw.js', { scope: './' });
  let asked = false;
  if (localizer) {
    workbox.addEventListener('waiting', ({ sw }) => {
      new UpdatePrompt(document.body, localizer, () => {
        asked = true;
        // Another page of the app may have switched to it already: then this page only reloads.
        if (sw && sw.state !== 'installed') location.reload();
        else workbox.messageSkipWaiting();
      });
    });
  }
  // Only the page whose Reload was pressed reloads; other open pages of the app keep what they show.
  workbox.addEventListener('controlling', () => {
    if (asked) location.reload();
  });
  await workbox.register();
}
