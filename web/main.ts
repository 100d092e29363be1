// Keyframe Studio: loads the core and opens the page the address asks for (editor, embedded player or crowd).
import './styles.css';
import { loadCore, type Core } from './core/index';
import { checkCapabilities } from './app/capabilities';
import { installTestHook } from './app/TestHook';
import { pageMode } from './pageMode';
import { detectLanguage, Localizer, type StringId } from './ui/strings';
import { showUnsupportedPage } from './ui/UnsupportedPage';
import { errorDetail } from './core/errorDetail';

const hook = installTestHook();
const app = document.getElementById('app')!;

start().catch((error: unknown) => fail('unsupported.startFailed', error));

/** Replaces the page by a message saying why the app could not start. */
function fail(id: StringId, error: unknown): void {
  console.error(error);
  const detail = errorDetail(error);
  showUnsupportedPage(app, [{ id, params: { detail } }], 'unsupported.startTitle', 'unsupported.reload');
  hook.reject(error);
}

async function start(): Promise<void> {
  // Each page's code is its own chunk, fetched beside the core: the player and the crowd do not carry the editor.
  // Both are on their way before the check, which waits for the GPU process to make a WebGL context.
  const mode = pageMode(location.search);
  const page = mode.kind === 'embed' ? import('./ui/embed/EmbedPlayer') : mode.kind === 'crowd' ? import('./ui/crowd/CrowdPage') : import('./ui/editor/EditorApp');
  page.catch(() => {}); // a failed core says so first; the page's failure is reported below
  // The editor's 3D side is a chunk of its own (with three.js): its panels are built while it is on its way.
  const editorScene = mode.kind === 'editor' ? import('./ui/editor/EditorScene') : null;
  editorScene?.catch(() => {});
  const coreLoad = loadCore();
  coreLoad.catch(() => {}); // reported below, unless the browser lacks what the app needs
  const viewport = document.getElementById('viewport')!;
  const caps = checkCapabilities(viewport);
  if (!caps.webgl2 || !caps.wasm) {
    const problems: { id: StringId }[] = [];
    if (!caps.webgl2) problems.push({ id: 'unsupported.webgl2' });
    if (!caps.wasm) problems.push({ id: 'unsupported.wasm' });
    showUnsupportedPage(app, problems);
    hook.reject(new Error('WebGL 2 or WebAssembly is missing'));
    return;
  }
  let core: Core;
  try {
    core = await coreLoad;
  } catch (error) {
    fail('unsupported.coreFailed', error);
    return;
  }
  const parts = { core, app, viewport, overlay: document.getElementById('overlay')!, hook };
  if (mode.kind === 'embed') {
    const { EmbedPlayer } = await import('./ui/embed/EmbedPlayer');
    await EmbedPlayer.open({ ...parts, options: mode.options }); // sets its own language (the host may fix it)
    registerOfflineAfterFirstFrame(null);
    return;
  }
  const localizer = new Localizer(detectLanguage(navigator.language));
  document.documentElement.lang = localizer.language;
  if (mode.kind === 'crowd') {
    const { CrowdPage } = await import('./ui/crowd/CrowdPage');
    new CrowdPage(parts, mode.count, localizer);
  } else {
    const { EditorApp } = await import('./ui/editor/EditorApp');
    await new EditorApp({ ...parts, localizer, crowdInvalid: mode.crowdInvalid }, editorScene!).started;
  }
  registerOfflineAfterFirstFrame(localizer);
}

/**
 * The offline worker (and the update prompt, for `localizer`'s page) in a chunk of their own, once the first
 * frame is drawn and the page has loaded: a first visit fetches nothing more before it can be used.
 */
function registerOfflineAfterFirstFrame(localizer: Localizer | null): void {
  if (!import.meta.env.PROD || !('serviceWorker' in navigator)) return;
  const loaded = new Promise((resolve) => (document.readyState === 'complete' ? resolve(null) : addEventListener('load', resolve, { once: true })));
  window.__keyframeStudio!.whenReady.then(async () => {
    await loaded;
    const { registerOfflineWorker } = await import('./ui/offline/offlineWorker');
    await registerOfflineWorker(localizer);
  }, () => {}).catch((error: unknown) => console.warn('Keyframe Studio works online only here: the offline worker did not register', error));
}
