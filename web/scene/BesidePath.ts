import type { CompiledTrack } from '../core/Core';
import { CurveSamples } from './CurveSamples';
import { FatPolyline } from './FatPolyline';
import { BESIDE_TANGENTS_STYLE } from './methodStyles';

/** The same keys' Hermite path with other tangents, dashed beside the trajectory, sampled by the core. */
export class BesidePath {
  private readonly path = new FatPolyline({ color: BESIDE_TANGENTS_STYLE.color, width: 3, dash: BESIDE_TANGENTS_STYLE.dash! });
  private readonly samples = new CurveSamples();

  constructor() {
    this.path.line.name = 'beside-tangents-path';
    this.path.line.visible = false;
  }

  get root(): FatPolyline['line'] {
    return this.path.line;
  }

  /** Draws `compiled`'s path, or hides it (null). */
  update(compiled: CompiledTrack | null): void {
    this.path.line.visible = compiled !== null;
    if (compiled) this.samples.draw(this.path, compiled);
  }

  setResolution(width: number, height: number): void {
    this.path.setResolution(width, height);
  }

  /** Whether it is drawn, and its segment count (for the test hook). */
  describe(): { visible: boolean; segments: number } {
    return { visible: this.path.line.visible, segments: this.path.line.visible ? this.path.line.geometry.instanceCount : 0 };
  }
}
