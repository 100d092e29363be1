import { ConeGeometry, Group, Mesh, MeshBasicMaterial, Quaternion, Vector3 } from 'three';
import { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { bernsteinBasis, bsplineBasis, hermiteBasis } from '../core/basis';
import { bezierGroup, bezierGroupParameter, type BezierGroup } from '../core/bezierGroups';
import type { ReferenceTrack } from '../core/ReferenceTrack';
import { FatPolyline } from './FatPolyline';
import { SquadTripods } from './SquadTripods';
import { weightText } from './weightText';

/** What a construction point is: a control point (with its weight), a de Casteljau point, a solved B-spline point, the result. */
export type PointRole = 'control' | 'casteljau' | 'solved' | 'result' | 'inner';

/** Where the playhead is in the construction (rewritten in place on every update). */
export interface ConstructionState {
  /** The segment (keys i, i+1) and its local s. */
  segment: number;
  s: number;
  /** The basis's parameter: s, or u over the whole Bézier group; and the Bézier group's degree (else 3, or 1 for linear). */
  u: number;
  degree: number;
  /** The first key (index) the weights refer to (the B-spline's P_{i-1}: i - 1, -1 being the phantom). */
  firstKey: number;
  /** How many weights, and the weights now (control points, or Hermite's p_i, p_{i+1}, v_i, v_{i+1}). */
  count: number;
  readonly weights: Float64Array;
}

const MAX_LINKS = 32;
/** The most points one construction line goes through (the solved polygon: every control point with the phantoms). */
const MAX_LINE_POINTS = MAX_LINKS + 2;
const MAX_POINTS = 48;
const ARROW_HEAD = 0.22;
const CASTELJAU_COLORS = [0x7ee787, 0xffb547] as const;
const UP = new Vector3(0, 1, 0);
/** How far above its key an inner point's label sits (clear of the key's weight label). */
const INNER_LABEL_RISE = 0.6;

const NO_POINTS: readonly CSS2DObject[] = [];

/** A world point, readable without allocation. */
type Point = { readonly [index: number]: number };

/**
 * How the current curve is built, for the segment under the playhead: the control polygon; Hermite's tangents as
 * arrows (length tangent × tangentScale/3, the equivalent Bézier handles); the Bézier group's points and de Casteljau's
 * intermediate lines and points at the current u; the B-spline's four control points and, for the interpolating
 * one, every solved control point linked to the key it reproduces. Each control point carries its current weight.
 * With squad orientation, the segment's two inner quadrangle points sᵢ as tripods at their keys.
 * The geometry is the TS reference's (the teaching statement of the math); the result point is the core's pose.
 */
export class ConstructionOverlay {
  readonly root = new Group();
  private readonly polygon = new FatPolyline({ color: 0xf4f7fb, width: 3, opacity: 0.9, dash: { size: 0.16, gap: 0.1 } });
  private readonly levels = CASTELJAU_COLORS.map((color) => new FatPolyline({ color, width: 3.5 }));
  private readonly solvedPolygon = new FatPolyline({ color: 0xcc79a7, width: 2.5, opacity: 0.75, dash: { size: 0.1, gap: 0.1 } });
  private readonly links: FatPolyline[] = [];
  /** Every line but the links (which grow on demand). */
  private readonly lines: FatPolyline[];
  private readonly arrows: { shaft: FatPolyline; head: Mesh }[] = [];
  private readonly points: CSS2DObject[] = [];
  private usedPoints = 0;
  private usedLinks = 0;
  private readonly xyz = new Float32Array(3 * MAX_LINE_POINTS);
  private readonly level = new Float64Array(3 * 4);
  /** The de Casteljau points of one level, as views made once (drawing allocates nothing). */
  private readonly levelPoints = [0, 1, 2, 3].map((k) => this.level.subarray(3 * k, 3 * k + 3));
  private readonly weights = new Float64Array(4);
  private readonly group: BezierGroup = { first: 0, last: 0 };
  private readonly tip = new Vector3();
  private readonly tipXyz = new Float64Array(3);
  private readonly direction = new Vector3();
  private readonly turn = new Quaternion();
  private readonly state: ConstructionState = { segment: 0, s: 0, u: 0, degree: 3, firstKey: 0, count: 0, weights: this.weights };
  private resolution: [number, number] = [1, 1];
  private readonly tripods = new SquadTripods(0.9);

  constructor() {
    this.root.name = 'construction';
    this.root.add(this.solvedPolygon.line, this.polygon.line, ...this.levels.map((l) => l.line), this.tripods.root);
    const headGeometry = new ConeGeometry(ARROW_HEAD * 0.55, ARROW_HEAD * 1.6, 14).translate(0, -ARROW_HEAD * 0.8, 0);
    const headMaterial = new MeshBasicMaterial({ color: 0xff7ab8, toneMapped: false });
    for (let k = 0; k < 2; k++) {
      const shaft = new FatPolyline({ color: 0xff7ab8, width: 4.5 });
      const head = new Mesh(headGeometry, headMaterial);
      this.arrows.push({ shaft, head });
      this.root.add(shaft.line, head);
    }
    this.lines = [this.polygon, ...this.levels, this.solvedPolygon, ...this.arrows.map((a) => a.shaft)];
    for (const l of this.lines) drawOnTop(l);
    headMaterial.depthTest = false;
    for (const a of this.arrows) a.head.renderOrder = ON_TOP;
  }

  setResolution(width: number, height: number): void {
    for (const l of this.lines) l.setResolution(width, height);
    for (const l of this.links) l.setResolution(width, height);
    this.tripods.setResolution(width, height);
    this.resolution = [width, height];
  }

  setVisible(visible: boolean): void {
    this.root.visible = visible;
  }

  /** The points drawn now, each with its text beside it (none while the construction is hidden). */
  get shownPoints(): readonly CSS2DObject[] {
    return this.root.visible ? this.points : NO_POINTS;
  }

  /** How many of `shownPoints` are drawn now (the rest of the pool waits, hidden). */
  get shownPointCount(): number {
    return this.root.visible ? this.usedPoints : 0;
  }

  /** The construction last drawn (for the basis plot and the test hook). */
  get current(): ConstructionState {
    return this.state;
  }

  /** Draws the construction of `reference`'s curve at `time`; `result` is the core's position there. */
  update(reference: ReferenceTrack, time: number, result: Point): void {
    this.usedPoints = 0;
    this.usedLinks = 0;
    this.hideAll();
    if (reference.keyCount < 2) {
      this.setState(0, 0, 0, 3, 0, 0);
      this.finishPoints();
      return;
    }
    const { index, s } = reference.segmentAt(time);
    switch (reference.track.position) {
      case 'linear': this.linear(reference, index, s); break;
      case 'hermite': this.hermite(reference, index, s); break;
      case 'bezier': this.bezier(reference, index, time); break;
      case 'bspline':
      case 'bspline-interpolating': this.bspline(reference, index, s); break;
    }
    if (reference.track.orientation === 'squad') this.innerPoints(reference, index);
    this.point('result', result, '');
    this.finishPoints();
  }

  /** The used points (role, position) and lines (for the test hook). */
  describe(): { points: { role: string; position: number[]; text: string }[]; casteljauLevels: number; arrows: number; links: number; tripods: number } {
    return {
      points: this.points.slice(0, this.usedPoints).map((p) => ({ role: p.element.dataset.role ?? '', position: p.position.toArray(), text: p.element.dataset.label ?? '' })),
      casteljauLevels: this.levels.filter((l) => l.line.visible).length,
      arrows: this.arrows.filter((a) => a.shaft.line.visible).length,
      links: this.usedLinks,
      tripods: this.tripods.shown,
    };
  }

  private setState(segment: number, s: number, u: number, degree: number, firstKey: number, count: number): void {
    const state = this.state;
    state.segment = segment;
    state.s = s;
    state.u = u;
    state.degree = degree;
    state.firstKey = firstKey;
    state.count = count;
  }

  private linear(reference: ReferenceTrack, i: number, s: number): void {
    bernsteinBasis(this.weights, 1, s);
    this.controlPolygon(reference.positions, i, 2);
    this.setState(i, s, s, 1, i, 2);
  }

  private hermite(reference: ReferenceTrack, i: number, s: number): void {
    const p = reference.positions;
    const handle = reference.tangentScale(i) / 3;
    hermiteBasis(this.weights, s);
    this.polygonThrough(p, i, 2);
    this.point('control', p[i], weightText(this.weights[0]));
    this.point('control', p[i + 1], weightText(this.weights[1]));
    this.arrow(0, p[i], reference.tangents[i], handle, weightText(this.weights[2]));
    this.arrow(1, p[i + 1], reference.incomingTangents[i + 1], handle, weightText(this.weights[3]));
    this.setState(i, s, s, 3, i, 4);
  }

  /** The group's points, their polygon, and de Casteljau's levels at u: each level lerps the one before. */
  private bezier(reference: ReferenceTrack, i: number, time: number): void {
    const { first: a, last: b } = bezierGroup(this.group, i, reference.keyCount);
    const t = reference.times;
    const u = bezierGroupParameter(this.group, t, time);
    const degree = b - a;
    bernsteinBasis(this.weights, degree, u);
    this.controlPolygon(reference.positions, a, degree + 1);
    const level = this.level;
    for (let k = 0; k <= degree; k++) for (let c = 0; c < 3; c++) level[3 * k + c] = reference.positions[a + k][c];
    for (let r = 1; r < degree; r++) {
      const count = degree + 1 - r;
      for (let k = 0; k < count; k++) {
        for (let c = 0; c < 3; c++) level[3 * k + c] = (1 - u) * level[3 * k + c] + u * level[3 * (k + 1) + c];
        this.point('casteljau', this.levelPoints[k], '', `level${r}`);
      }
      this.lineThrough(this.levels[r - 1], level, count);
    }
    const s = (time - t[i]) / (t[i + 1] - t[i]);
    this.setState(i, Math.min(1, Math.max(0, s)), u, degree, a, degree + 1);
  }

  /** The four control points P_{i-1}..P_{i+2} (controlPoints[i..i+3]); for the interpolating spline all solved points too. */
  private bspline(reference: ReferenceTrack, i: number, s: number): void {
    const c = reference.controlPoints;
    bsplineBasis(this.weights, s);
    if (reference.track.position === 'bspline-interpolating') this.solved(reference);
    this.controlPolygon(c, i, 4);
    this.setState(i, s, s, 3, i - 1, 4);
  }

  /** Squad's inner points s of the segment's keys i and i + 1, as tripods at the keys, each labelled s and its key's number above it. */
  private innerPoints(reference: ReferenceTrack, i: number): void {
    for (let k = 0; k < 2; k++) {
      const at = reference.positions[i + k];
      this.tripods.show(k, at, reference.squadInner[i + k]);
      for (let c = 0; c < 3; c++) this.tipXyz[c] = at[c] + (c === 1 ? INNER_LABEL_RISE : 0);
      this.point('inner', this.tipXyz, `s${i + k + 1}`);
    }
  }

  /** Every solved control point C_k (with phantoms) as a faint polygon, each linked to the key P_k it makes the curve pass. */
  private solved(reference: ReferenceTrack): void {
    const c = reference.controlPoints;
    this.lineThroughPoints(this.solvedPolygon, c, 0, c.length);
    for (let k = 0; k < reference.keyCount && k < MAX_LINKS; k++) {
      this.point('solved', c[k + 1], '');
      this.link(c[k + 1], reference.positions[k]);
    }
  }

  /** Points first..first+count-1 with their current weights, joined by the dashed polygon. */
  private controlPolygon(points: readonly Point[], first: number, count: number): void {
    this.polygonThrough(points, first, count);
    for (let k = 0; k < count; k++) this.point('control', points[first + k], weightText(this.weights[k]));
  }

  private polygonThrough(points: readonly Point[], first: number, count: number): void {
    this.lineThroughPoints(this.polygon, points, first, count);
  }

  private lineThroughPoints(line: FatPolyline, points: readonly Point[], first: number, count: number): void {
    const n = Math.min(count, MAX_LINE_POINTS);
    for (let k = 0; k < n; k++) for (let c = 0; c < 3; c++) this.xyz[3 * k + c] = points[first + k][c];
    line.setPoints(this.xyz, n);
    line.line.visible = n > 1;
  }

  private lineThrough(line: FatPolyline, xyz: Float64Array, count: number): void {
    for (let k = 0; k < 3 * count; k++) this.xyz[k] = xyz[k];
    line.setPoints(this.xyz, count);
    line.line.visible = count > 1;
  }

  private link(from: Point, to: Point): void {
    if (this.links.length <= this.usedLinks) {
      const line = new FatPolyline({ color: 0xcc79a7, width: 2.5, dash: { size: 0.06, gap: 0.08 } });
      line.setResolution(...this.resolution);
      drawOnTop(line);
      this.links.push(line);
      this.root.add(line.line);
    }
    const line = this.links[this.usedLinks++];
    for (let c = 0; c < 3; c++) {
      this.xyz[c] = from[c];
      this.xyz[3 + c] = to[c];
    }
    line.setPoints(this.xyz, 2);
    line.line.visible = true;
  }

  /** An arrow from `from` along `vector` × `scale`, its tip labelled. */
  private arrow(k: number, from: Point, vector: Point, scale: number, text: string): void {
    const { shaft, head } = this.arrows[k];
    this.direction.set(vector[0], vector[1], vector[2]).multiplyScalar(scale);
    const length = this.direction.length();
    if (!(length > 1e-9)) return;
    this.tip.set(from[0], from[1], from[2]).add(this.direction);
    for (let c = 0; c < 3; c++) this.xyz[c] = from[c];
    this.tip.toArray(this.xyz, 3);
    shaft.setPoints(this.xyz, 2);
    shaft.line.visible = true;
    head.position.copy(this.tip);
    head.quaternion.copy(this.turn.setFromUnitVectors(UP, this.direction.normalize()));
    head.visible = true;
    this.point('control', this.tip.toArray(this.tipXyz), text, 'tangent');
  }

  private point(role: PointRole, at: Point, text: string, extra = ''): void {
    if (this.usedPoints >= MAX_POINTS) return;
    if (this.points.length <= this.usedPoints) {
      const element = document.createElement('div');
      const point = new CSS2DObject(element);
      this.points.push(point);
      this.root.add(point);
    }
    const p = this.points[this.usedPoints++];
    p.visible = true;
    p.position.set(at[0], at[1], at[2]);
    p.element.className = `cpoint ${role} ${extra}`;
    p.element.dataset.role = role;
    // A fixed-size marker centred on the point; the text hangs beside it (CSS ::after), off the curve.
    if (p.element.dataset.label !== text) p.element.dataset.label = text;
  }

  private hideAll(): void {
    for (const l of this.lines) l.line.visible = false;
    for (const l of this.links) l.line.visible = false;
    for (const a of this.arrows) a.head.visible = false;
    this.tripods.hide();
  }

  /** Hides the points of the pool not used this time. */
  private finishPoints(): void {
    for (let k = 0; k < this.points.length; k++) this.points[k].visible = k < this.usedPoints;
  }
}

/** Construction lines are drawn over the model and the paths: they are what the lecturer points at. */
const ON_TOP = 10;

function drawOnTop(line: FatPolyline): void {
  line.material.depthTest = false;
  line.line.renderOrder = ON_TOP;
}
