import { InstancedInterleavedBuffer, InterleavedBufferAttribute } from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';

export interface FatPolylineStyle {
  readonly color: number;
  /** Width in CSS pixels. */
  readonly width: number;
  readonly opacity?: number;
  /** Dash and gap length in world units; omitted for a solid line. */
  readonly dash?: { readonly size: number; readonly gap: number };
}

/** The thinnest line drawn while presenting, in CSS pixels (read from the back of a lecture hall). */
const PRESENTING_MIN_WIDTH = 4;
/** Lines are this much wider while presenting. */
const PRESENTING_SCALE = 1.5;

/**
 * A thick polyline (readable on a projector) whose points are rewritten in place: the buffers
 * grow to the largest point count seen and are reused, so redrawing during a drag allocates nothing.
 */
export class FatPolyline {
  readonly line: LineSegments2;
  readonly material: LineMaterial;
  private readonly geometry = new LineSegmentsGeometry();
  private segments = new Float32Array(0);
  private distances = new Float32Array(0);
  private segmentBuffer: InstancedInterleavedBuffer | null = null;
  private distanceBuffer: InstancedInterleavedBuffer | null = null;
  /** Every line made, so presentation mode widens them all (they live as long as the page). */
  private static readonly all = new Set<FatPolyline>();
  private static presenting = false;
  /** The width asked for (CSS pixels), before presentation mode widens it. */
  private width: number;

  /** Widens every line (at least PRESENTING_MIN_WIDTH) while presenting, or back. */
  static setPresenting(on: boolean): void {
    FatPolyline.presenting = on;
    for (const line of FatPolyline.all) line.applyWidth();
  }

  constructor(style: FatPolylineStyle) {
    this.width = style.width;
    this.material = new LineMaterial({
      color: style.color,
      linewidth: style.width,
      transparent: (style.opacity ?? 1) < 1,
      opacity: style.opacity ?? 1,
      dashed: style.dash !== undefined,
      dashSize: style.dash?.size ?? 1,
      gapSize: style.dash?.gap ?? 0,
    });
    this.line = new LineSegments2(this.geometry, this.material);
    this.line.frustumCulled = false; // the bounds change with every edit
    FatPolyline.all.add(this);
    this.applyWidth();
  }

  /** Draws the line `width` CSS pixels wide (wider while presenting). */
  setWidth(width: number): void {
    this.width = width;
    this.applyWidth();
  }

  private applyWidth(): void {
    const w = this.width;
    this.material.linewidth = FatPolyline.presenting ? Math.max(PRESENTING_MIN_WIDTH, w * PRESENTING_SCALE) : w;
  }

  /** Draws the polyline through the first `count` points of `xyz` (x, y, z each). */
  setPoints(xyz: ArrayLike<number>, count: number): void {
    const segmentCount = Math.max(count - 1, 0);
    this.reserve(segmentCount);
    const s = this.segments;
    const d = this.distances;
    let travelled = 0;
    for (let i = 0; i < segmentCount; i++) {
      const a = i * 3;
      const o = i * 6;
      for (let c = 0; c < 3; c++) {
        s[o + c] = xyz[a + c];
        s[o + 3 + c] = xyz[a + 3 + c];
      }
      d[i * 2] = travelled;
      travelled += Math.hypot(s[o + 3] - s[o], s[o + 4] - s[o + 1], s[o + 5] - s[o + 2]);
      d[i * 2 + 1] = travelled;
    }
    this.segmentBuffer!.needsUpdate = true;
    this.distanceBuffer!.needsUpdate = true;
    this.geometry.instanceCount = segmentCount;
  }

  /** Keeps the line width in pixels after a resize. */
  setResolution(width: number, height: number): void {
    this.material.resolution.set(width, height);
  }

  private reserve(segmentCount: number): void {
    if (this.segmentBuffer && segmentCount * 6 <= this.segments.length) return;
    const capacity = Math.max(64, 2 ** Math.ceil(Math.log2(Math.max(segmentCount, 1))));
    this.segments = new Float32Array(capacity * 6);
    this.distances = new Float32Array(capacity * 2);
    this.segmentBuffer = new InstancedInterleavedBuffer(this.segments, 6, 1);
    this.distanceBuffer = new InstancedInterleavedBuffer(this.distances, 2, 1);
    this.geometry.setAttribute('instanceStart', new InterleavedBufferAttribute(this.segmentBuffer, 3, 0));
    this.geometry.setAttribute('instanceEnd', new InterleavedBufferAttribute(this.segmentBuffer, 3, 3));
    this.geometry.setAttribute('instanceDistanceStart', new InterleavedBufferAttribute(this.distanceBuffer, 1, 0));
    this.geometry.setAttribute('instanceDistanceEnd', new InterleavedBufferAttribute(this.distanceBuffer, 1, 1));
  }
}
