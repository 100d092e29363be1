// Keyframe Studio: loads the core and opens the page the address asks for (editor, embedded player or crowd).
import './styles.css';
import { loadCore, type Core } from './core/index';
import { checkCapabilities } from './app/capabilities';
import { EmbedPlayer } from './ui/embed/EmbedPlayer';
import { embedOptions } from './ui/embed/embedOptions';
import { CrowdPage } from './ui/crowd/CrowdPage';
import { crowdSize } from './ui/crowd/crowdOptions';
import { detectLanguage, Localizer, type StringId } from './ui/strings';
import { installTestHook } from './app/TestHook';
import { EditorApp } from './ui/editor/EditorApp';
import { showUnsupportedPage } from './ui/UnsupportedPage';

const hook = installTestHook();
const app = document.getElementById('app')!;

start().catch((error: unknown) => fail('unsupported.startFailed', error));

/** Replaces the page by a message saying why the app could not start. */
function fail(id: StringId, error: unknown): void {
  console.error(error);
  const detail = error instanceof Error ? error.message : String(error);
  showUnsupportedPage(app, [{ id, params: { detail } }], 'unsupported.startTitle', 'unsupported.reload');
  hook.reject(error);
}

async function start(): Promise<void> {
  const caps = checkCapabilities();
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
    core = await loadCore();
  } catch (error) {
    fail('unsupported.coreFailed', error);
    return;
  }
  const viewport = document.getElementById('viewport')!;
  const overlay = document.getElementById('overlay')!;
  // `index.html?embed#d=…`: the player for an iframe on a course page, not the editor.
  const embed = embedOptions(location.search);
  if (embed) {
    new EmbedPlayer({ core, app, viewport, overlay, options: embed, hook });
    return;
  }
  const localizer = new Localizer(detectLanguage(navigator.language));
  document.documentElement.lang = localizer.language;
  // `index.html?crowd=10000`: the batch sampler's showcase, thousands of instances, not the editor.
  const crowd = crowdSize(location.search);
  if (crowd !== null && crowd !== 'invalid') {
    new CrowdPage(core, viewport, overlay, crowd, localizer);
    hook.resolve();
    return;
  }

  new EditorApp({ core, app, viewport, overlay, hook, localizer, crowdInvalid: crowd === 'invalid' });
}
