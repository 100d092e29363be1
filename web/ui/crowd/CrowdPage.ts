import 'virtual:strings/crowd'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import { ConeGeometry, MeshStandardMaterial } from 'three';
import type { Core } from '../../core/Core';
import { CrowdScene } from '../../scene/CrowdScene';
import { Stage } from '../../scene/Stage';
import { element } from '../dom';
import type { Localizer } from '../strings';
import type { installTestHook } from '../../app/TestHook';

export interface CrowdPageParts {
  readonly core: Core;
  readonly viewport: HTMLElement;
  readonly overlay: HTMLElement;
  readonly hook: ReturnType<typeof installTestHook>;
}

/** How often the readout text changes: steady enough to read. */
const READOUT_INTERVAL_MS = 250;

/**
 * `?crowd=N`: thousands of arrows, each on its own random track (every method mix) at its own time
 * offset, all posed by one WASM batch call a frame; a readout says what sampling and a frame cost.
 */
export class CrowdPage {
  readonly crowd: CrowdScene;
  private readonly stage: Stage;
  private readonly readout = element('p', 'crowd-readout');
  private lastReadout = 0;
  private lastFrame = 0;
  private frameMs = 0;

  /** Ready (to the test hook) once built: its frames need nothing more. */
  constructor({ core, viewport, overlay, hook }: CrowdPageParts, count: number, private readonly localizer: Localizer) {
    this.stage = new Stage(viewport);
    this.stage.scene.fog = null;
    this.stage.camera.far = 1000;
    const side = 1.6 * Math.sqrt(count);
    this.stage.camera.position.set(0.6 * side, 0.45 * side + 8, 0.8 * side + 8);
    this.stage.camera.updateProjectionMatrix();
    this.stage.orbit.target.set(0, 0, 0);
    this.stage.orbit.maxDistance = 4 * side + 60;
    this.stage.orbit.update();
    // An arrow whose tip is the model's front (+Z), so each instance's orientation reads at a glance.
    const arrow = new ConeGeometry(0.35, 1.1, 5).rotateX(Math.PI / 2);
    this.crowd = new CrowdScene(core, this.stage.scene, arrow, new MeshStandardMaterial({ roughness: 0.6, flatShading: true }), { count, spacing: 1.6 });
    // What the page shows, and the way back to the editor (the same page without the query).
    const panel = element('div', 'crowd-panel');
    const caption = localizer.t('crowd.caption', { count: count.toLocaleString(localizer.language) });
    const back = element('a', 'crowd-back', localizer.t('crowd.back'));
    back.href = location.pathname;
    panel.append(element('h1', 'crowd-caption', caption), this.readout, back);
    overlay.append(panel);
    this.stage.renderer.domElement.setAttribute('role', 'img');
    this.stage.renderer.domElement.setAttribute('aria-label', caption);
    requestAnimationFrame(this.frame);
    hook.resolve();
  }

  private readonly frame = (now: number): void => {
    if (this.lastFrame !== 0) this.frameMs += 0.1 * (now - this.lastFrame - this.frameMs);
    this.lastFrame = now;
    this.crowd.update(now / 1000);
    this.stage.invalidate();
    this.stage.renderIfNeeded();
    if (now - this.lastReadout > READOUT_INTERVAL_MS) {
      this.lastReadout = now;
      this.readout.textContent = this.localizer.t('crowd.readout', {
        count: this.crowd.count.toLocaleString(this.localizer.language),
        sampling: this.crowd.averageSamplingMs.toFixed(2),
        frame: this.frameMs.toFixed(1),
        path: this.crowd.path,
      });
    }
    requestAnimationFrame(this.frame);
  };
}
