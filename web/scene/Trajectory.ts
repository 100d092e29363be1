import { BoxGeometry, BufferGeometry, Float32BufferAttribute, Group, InstancedMesh, MeshBasicMaterial } from 'three';
import { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import type { CompiledTrack } from '../core/Core';
import type { Track } from '../core/types';
import { hasControlPolygon, keyRole } from '../core/keyRoles';
import { CurveSamples } from './CurveSamples';
import { FatPolyline } from './FatPolyline';

/** Orientation triads: one per this many seconds, at most MAX_TRIADS. */
const TRIAD_STEP = 0.25;
const MAX_TRIADS = 200;

/**
 * The path as the core computes it: a thick polyline sampled densely with sampleCurve, small
 * axis triads at even time steps (poses from the core), the keys the curve passes through as
 * solid dots, pure control points as hollow diamonds, and the dashed control polygon.
 */
export class Trajectory {
  readonly root = new Group();
  private readonly curve = new FatPolyline({ color: 0x4cc9f0, width: 3.5 });
  private readonly polygon = new FatPolyline({ color: 0xb8c2d3, width: 1.5, opacity: 0.8, dash: { size: 0.18, gap: 0.12 } });
  private readonly triads: InstancedMesh;
  private readonly points: CSS2DObject[] = [];
  private readonly samples = new CurveSamples();
  private keyXyz = new Float32Array(0);

  constructor() {
    this.root.name = 'trajectory';
    this.triads = new InstancedMesh(triadGeometry(), new MeshBasicMaterial({ vertexColors: true, toneMapped: false }), MAX_TRIADS);
    this.triads.frustumCulled = false;
    this.triads.count = 0;
    this.root.add(this.curve.line, this.polygon.line, this.triads);
  }

  /** Redraws everything for `track`, compiled as `compiled`. */
  update(track: Track, compiled: CompiledTrack): void {
    this.samples.draw(this.curve, compiled);
    this.drawTriads(compiled);
    this.drawKeyPoints(track);
  }

  setVisible(visible: boolean): void {
    this.root.visible = visible;
  }

  /** Shows or hides the orientation triads alone (they clash with the teaching views' lines and markers). */
  setTriadsVisible(visible: boolean): void {
    this.triads.visible = visible;
  }

  get triadsVisible(): boolean {
    return this.root.visible && this.triads.visible;
  }

  setResolution(width: number, height: number): void {
    this.curve.setResolution(width, height);
    this.polygon.setResolution(width, height);
  }

  private drawTriads(compiled: CompiledTrack): void {
    const span = compiled.endTime - compiled.startTime;
    const step = Math.max(TRIAD_STEP, span / (MAX_TRIADS - 1));
    const count = Math.min(MAX_TRIADS, Math.floor(span / step + 1e-6) + 1);
    const matrices = this.triads.instanceMatrix.array as Float32Array;
    for (let i = 0; i < count; i++) compiled.sample(compiled.startTime + i * step, matrices, i * 16);
    this.triads.count = count;
    this.triads.instanceMatrix.needsUpdate = true;
  }

  private drawKeyPoints(track: Track): void {
    const keys = track.keys;
    while (this.points.length < keys.length) this.points.push(this.addPoint());
    this.points.forEach((p, i) => {
      p.visible = i < keys.length;
      if (!p.visible) return;
      p.position.fromArray(keys[i].position);
      const role = keyRole(track.position, i, keys.length);
      p.element.className = `curve-point ${role}`;
    });

    const polygon = hasControlPolygon(track.position) && keys.length > 1;
    this.polygon.line.visible = polygon;
    if (!polygon) return;
    if (this.keyXyz.length < keys.length * 3) this.keyXyz = new Float32Array(keys.length * 3 * 2);
    keys.forEach((k, i) => this.keyXyz.set(k.position, i * 3));
    this.polygon.setPoints(this.keyXyz, keys.length);
  }

  private addPoint(): CSS2DObject {
    const element = document.createElement('div');
    const point = new CSS2DObject(element);
    this.root.add(point);
    return point;
  }
}

/**
 * Three short bars along the model's axes (red X, green Y, longer blue Z = the front), coloured per vertex: their
 * triangles one after another in one geometry (no index; an unlit material needs no normals).
 */
function triadGeometry(): BufferGeometry {
  const t = 0.03;
  const bars: readonly (readonly [number, number, number, readonly number[]])[] = [
    [0.3, t, t, [0.95, 0.3, 0.3]],
    [t, 0.3, t, [0.35, 0.85, 0.4]],
    [t, t, 0.45, [0.3, 0.55, 1.0]],
  ];
  const positions: number[] = [];
  const colors: number[] = [];
  for (const [sx, sy, sz, color] of bars) {
    const box = new BoxGeometry(sx, sy, sz).translate(sx > 0.05 ? sx / 2 : 0, sy > 0.05 ? sy / 2 : 0, sz > 0.05 ? sz / 2 : 0).toNonIndexed();
    positions.push(...box.attributes.position.array);
    while (colors.length < positions.length) colors.push(...color);
  }
  return new BufferGeometry().setAttribute('position', new Float32BufferAttribute(positions, 3)).setAttribute('color', new Float32BufferAttribute(colors, 3));
}
