import { BoxGeometry, BufferGeometry, DynamicDrawUsage, Float32BufferAttribute, Group, LineBasicMaterial, Mesh } from 'three';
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
  /**
   * Every triad's bars in one geometry, placed on the CPU, unlit in the grid's material (three's basic shader like a
   * mesh's basic material, which differs from it by a setting it does not use): they share its shader program, one
   * less to compile for the first frame than an instanced mesh.
   */
  private readonly triads: Mesh;
  /** One triad's bars at the origin (x, y, z per vertex). */
  private readonly triad = triadPositions();
  /** The triads' poses from the core, 16 numbers each. */
  private readonly poses = new Float32Array(MAX_TRIADS * 16);
  private readonly points: CSS2DObject[] = [];
  private readonly samples = new CurveSamples();
  private keyXyz = new Float32Array(0);

  constructor() {
    this.root.name = 'trajectory';
    this.triads = new Mesh(triadsGeometry(this.triad.length / 3), new LineBasicMaterial({ vertexColors: true, toneMapped: false }));
    this.triads.frustumCulled = false;
    this.triads.geometry.setDrawRange(0, 0);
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
    const position = this.triads.geometry.attributes.position as Float32BufferAttribute;
    const out = position.array as Float32Array;
    for (let i = 0; i < count; i++) {
      compiled.sample(compiled.startTime + i * step, this.poses, i * 16);
      transformPoints(out, i * this.triad.length, this.triad, this.poses, i * 16);
    }
    this.triads.geometry.setDrawRange(0, count * (this.triad.length / 3));
    position.needsUpdate = true;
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
 * Three short bars along the model's axes (red X, green Y, longer blue Z = the front): their triangles one after
 * another (no index; an unlit material needs no normals), x, y, z per vertex.
 */
const BARS: readonly (readonly [number, number, number, readonly number[]])[] = [
  [0.3, 0.03, 0.03, [0.95, 0.3, 0.3]],
  [0.03, 0.3, 0.03, [0.35, 0.85, 0.4]],
  [0.03, 0.03, 0.45, [0.3, 0.55, 1.0]],
];

function triadPositions(): Float32Array {
  const positions: number[] = [];
  for (const [sx, sy, sz] of BARS) {
    const box = new BoxGeometry(sx, sy, sz).translate(sx > 0.05 ? sx / 2 : 0, sy > 0.05 ? sy / 2 : 0, sz > 0.05 ? sz / 2 : 0).toNonIndexed();
    positions.push(...box.attributes.position.array);
  }
  return new Float32Array(positions);
}

/** Room for MAX_TRIADS triads of `perTriad` vertices each, coloured per vertex (the positions come with the track). */
function triadsGeometry(perTriad: number): BufferGeometry {
  const colors = new Float32Array(MAX_TRIADS * perTriad * 3);
  const perBar = perTriad / BARS.length;
  for (let v = 0; v < MAX_TRIADS * perTriad; v++) colors.set(BARS[Math.floor((v % perTriad) / perBar)][3], v * 3);
  const position = new Float32BufferAttribute(new Float32Array(MAX_TRIADS * perTriad * 3), 3).setUsage(DynamicDrawUsage);
  return new BufferGeometry().setAttribute('position', position).setAttribute('color', new Float32BufferAttribute(colors, 3));
}

/** `points` (x, y, z each) moved by the column-major 4×4 matrix at `m[mOffset]`, into `out` from `outOffset`. */
export function transformPoints(out: Float32Array, outOffset: number, points: Float32Array, m: Float32Array, mOffset: number): Float32Array {
  for (let i = 0; i < points.length; i += 3) {
    const x = points[i];
    const y = points[i + 1];
    const z = points[i + 2];
    out[outOffset + i] = m[mOffset] * x + m[mOffset + 4] * y + m[mOffset + 8] * z + m[mOffset + 12];
    out[outOffset + i + 1] = m[mOffset + 1] * x + m[mOffset + 5] * y + m[mOffset + 9] * z + m[mOffset + 13];
    out[outOffset + i + 2] = m[mOffset + 2] * x + m[mOffset + 6] * y + m[mOffset + 10] * z + m[mOffset + 14];
  }
  return out;
}
