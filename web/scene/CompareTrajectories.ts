import { Group } from 'three';
import { POSITION_METHODS, type PositionMethod } from '../core/types';
import { CurveSamples } from './CurveSamples';
import { FatPolyline } from './FatPolyline';
import type { MethodTracks } from './MethodTracks';
import { POSITION_STYLES } from './methodStyles';

/** One path per position method over the same keys, each in its colour and dash pattern, sampled by the core. */
export class CompareTrajectories {
  readonly root = new Group();
  private readonly lines = new Map<PositionMethod, FatPolyline>();
  private readonly samples = new CurveSamples();

  constructor() {
    this.root.name = 'compare-trajectories';
    for (const method of POSITION_METHODS) {
      const { color, dash } = POSITION_STYLES[method];
      // The current method's path is drawn a little wider (setCurrent), the others under it.
      const line = new FatPolyline({ color, width: 4, ...(dash ? { dash } : {}) });
      line.line.name = `compare-path-${method}`;
      this.lines.set(method, line);
      this.root.add(line.line);
    }
  }

  /** Redraws every shown method's path from `tracks`; hides the others. */
  update(tracks: MethodTracks, shown: readonly PositionMethod[]): void {
    for (const [method, line] of this.lines) {
      line.line.visible = shown.includes(method);
      if (line.line.visible) this.samples.draw(line, tracks.position(method));
    }
  }

  /** Draws `method`'s path wider than the rest (the object follows it). */
  setCurrent(current: PositionMethod): void {
    for (const [method, line] of this.lines) {
      line.setWidth(method === current ? 6.5 : 4);
      line.line.renderOrder = method === current ? 1 : 0;
    }
  }

  setVisible(visible: boolean): void {
    this.root.visible = visible;
  }

  setResolution(width: number, height: number): void {
    for (const line of this.lines.values()) line.setResolution(width, height);
  }

  /** The shown paths and their point counts (for the test hook). */
  describe(): { method: PositionMethod; visible: boolean; segments: number; color: string }[] {
    return POSITION_METHODS.map((method) => {
      const line = this.lines.get(method)!;
      return { method, visible: this.root.visible && line.line.visible, segments: line.line.geometry.instanceCount, color: POSITION_STYLES[method].css };
    });
  }
}
