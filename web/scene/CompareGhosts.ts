import { Color, Group, Vector3, type Mesh, type Object3D } from 'three';
import { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { ORIENTATION_METHODS, POSITION_METHODS, type OrientationMethod, type PositionMethod } from '../core/types';
import { MODEL_SIZE } from './fitModel';
import { GhostMaterials } from './GhostMaterials';
import { markerSolid, methodMarker } from './methodMarkers';
import type { MethodTracks } from './MethodTracks';
import { NAIVE_SLERP_STYLE, ORIENTATION_STYLES, POSITION_STYLES, type MarkerSolid, type MethodStyle } from './methodStyles';

export type CompareKind = 'position' | 'orientation';
/** Writes a ghost's tag (the UI owns the words). */
export type MethodNamer = (kind: CompareKind, method: string) => string;

/** The extra orientation ghost beside slerp: naive slerp, written into `out` with the translation of `pose`. */
export interface ExtraOrientation {
  sample(time: number, pose: ArrayLike<number>, out: number[]): unknown;
}

/** The extra ghost's method name (its tag is `orientation.slerp-naive`). */
const NAIVE = 'slerp-naive';

interface Ghost {
  readonly kind: CompareKind;
  readonly method: PositionMethod | OrientationMethod | typeof NAIVE;
  /** Posed by the core's matrix (plus the line-up offset for orientation ghosts). */
  readonly root: Group;
  /** An orientation ghost's name tag (a position ghost's shape says which it is, as in the legend). */
  readonly tag: CSS2DObject | null;
  readonly materials: GhostMaterials;
  /** A position ghost's marker: a small solid in the method's shape and colour. */
  readonly marker: Mesh | null;
  /** An orientation ghost's copy of the model. */
  model: Object3D | null;
  /** Whether it wears the solid look (the current method's: it is the object itself). */
  solid: boolean;
}

/** Space between the orientation ghosts side by side, and how far the line-up rises above position ghosts. */
const LINEUP_SPACING = MODEL_SIZE * 1.45;
const LINEUP_LIFT = MODEL_SIZE * 0.7;
const TAG_HEIGHT = MODEL_SIZE * 0.55;
const TAG_STAGGER = MODEL_SIZE * 0.4;

/** A dimmed copy of a colour for the ghost's glow, so the tint reads without washing out the model's own colours. */
function glow(color: number): number {
  return new Color(color).multiplyScalar(0.45).getHex();
}

/** The current position method's marker is drawn this much larger (the object follows its path). */
const CURRENT_MARKER_SCALE = 1.45;

/**
 * Where each method has the object at the current time: per position method a small solid on its own path, in
 * the method's colour and legend shape (five copies of the model at one spot would hide each other), and per
 * orientation method a see-through copy of the model, tinted and tagged, in a line-up across the view (offset along
 * the camera's right, so they never overlap). Every pose is the core's.
 */
export class CompareGhosts {
  readonly root = new Group();
  private readonly ghosts: Ghost[] = [];
  private readonly tagList: CSS2DObject[] = [];
  private readonly positionGhosts = new Map<PositionMethod, Ghost>();
  private readonly orientationGhosts = new Map<OrientationMethod, Ghost>();
  private readonly pose = new Float64Array(16);
  private readonly right = new Vector3(1, 0, 0);
  private readonly base = new Vector3();
  private source: Object3D | null = null;
  private readonly naive: Ghost;
  /** The line-up now (reused). */
  private readonly lineUp: Ghost[] = [];

  constructor(private readonly namer: MethodNamer) {
    this.root.name = 'compare-ghosts';
    for (const method of POSITION_METHODS) this.positionGhosts.set(method, this.add('position', method, POSITION_STYLES[method]));
    for (const method of ORIENTATION_METHODS) this.orientationGhosts.set(method, this.add('orientation', method, ORIENTATION_STYLES[method]));
    this.naive = this.add('orientation', NAIVE, NAIVE_SLERP_STYLE);
    this.relabel();
  }

  /** Uses a copy of `model` for every orientation ghost. */
  setModel(model: Object3D): void {
    this.source = model;
    for (const g of this.ghosts) {
      if (g.marker) continue;
      g.materials.dispose();
      this.dress(g, g.solid);
    }
  }

  /** The orientation ghosts' name tags (the key labels are laid out around them: KeyMarkers.setCompanions). */
  get tags(): readonly CSS2DObject[] {
    return this.tagList;
  }

  /** Rewrites the tags (after a language change). */
  relabel(): void {
    for (const g of this.ghosts) {
      if (!g.tag) continue;
      const name = this.namer(g.kind, g.method);
      g.tag.element.querySelector('.compare-tag-name')!.textContent = name;
      g.tag.element.title = name;
    }
  }

  /** Sets the camera's right direction (world), along which the orientation ghosts line up. */
  setRight(x: number, y: number, z: number): void {
    this.right.set(x, y, z).normalize();
  }

  /** Poses every shown ghost at `time` from `tracks` (and `extra`'s beside slerp); marks the current methods' tags. */
  update(time: number, tracks: MethodTracks, shownPositions: readonly PositionMethod[], shownOrientations: readonly OrientationMethod[], extra: ExtraOrientation | null = null): void {
    const current = tracks.current;
    for (const g of this.ghosts) {
      const shown = g === this.naive ? extra !== null
        : g.kind === 'position' ? shownPositions.includes(g.method as PositionMethod) : shownOrientations.includes(g.method as OrientationMethod);
      g.root.visible = shown;
      if (g.tag) g.tag.visible = shown;
      const isCurrent = g.method === (g.kind === 'position' ? current.position : current.orientation);
      if (isCurrent !== g.solid) {
        this.dress(g, isCurrent);
        g.tag?.element.classList.toggle('current', isCurrent);
      }
    }
    for (const method of shownPositions) {
      const g = this.positionGhosts.get(method)!;
      tracks.position(method).sample(time, g.root.matrix.elements);
      this.place(g, 0, 0);
    }
    const lineUp = this.lineUp;
    lineUp.length = 0;
    for (const method of shownOrientations) lineUp.push(this.orientationGhosts.get(method)!);
    if (extra) lineUp.push(this.naive);
    if (lineUp.length === 0) return;
    // The line-up stands at the current path point, raised when position ghosts occupy it.
    tracks.currentCompiled.sample(time, this.pose);
    this.base.set(this.pose[12], this.pose[13] + (shownPositions.length > 0 ? LINEUP_LIFT : 0), this.pose[14]);
    const middle = (lineUp.length - 1) / 2;
    for (let i = 0; i < lineUp.length; i++) {
      const g = lineUp[i];
      const e = g.root.matrix.elements;
      if (g === this.naive) extra!.sample(time, this.pose, e);
      else tracks.orientation(g.method as OrientationMethod).sample(time, e);
      this.place(g, (i - middle) * LINEUP_SPACING, 1, i % 2 === 1 ? TAG_STAGGER : 0);
    }
  }

  /** Shows or hides every ghost and tag (the label renderer hides the tags of a hidden group). */
  setVisible(visible: boolean): void {
    this.root.visible = visible;
  }

  /** Every ghost: which method, whether shown, its matrix, and what it is drawn as (for the test hook). */
  describe(): { kind: CompareKind; method: string; visible: boolean; matrix: number[]; look: MarkerSolid | 'model' }[] {
    return this.ghosts.map((g) => ({
      kind: g.kind, method: g.method, visible: this.root.visible && g.root.visible, matrix: Array.from(g.root.matrix.elements),
      look: g.marker ? markerSolid(POSITION_STYLES[g.method as PositionMethod]) : 'model',
    }));
  }

  /**
   * After its pose is written: a line-up ghost moves to base + offset along the camera's right; its tag follows,
   * every other one a little higher (`lift`), so that neighbouring tags wider than the spacing do not meet.
   */
  private place(g: Ghost, offset: number, lineUp: 0 | 1, lift = 0): void {
    const e = g.root.matrix.elements;
    if (lineUp) {
      e[12] = this.base.x + this.right.x * offset;
      e[13] = this.base.y + this.right.y * offset;
      e[14] = this.base.z + this.right.z * offset;
    }
    g.root.matrixWorldNeedsUpdate = true;
    g.tag?.position.set(e[12], e[13] + TAG_HEIGHT + lift, e[14]);
  }

  /**
   * Marks the current method: a position ghost's marker grows; an orientation ghost gets a fresh copy of the model,
   * solid for the current method (it is the object), else see-through and tinted.
   */
  private dress(g: Ghost, solid: boolean): void {
    g.solid = solid;
    if (g.marker) {
      g.marker.scale.setScalar(solid ? CURRENT_MARKER_SCALE : 1);
      return;
    }
    if (g.model) g.root.remove(g.model);
    g.model = null;
    if (!this.source) return;
    g.model = solid ? this.source.clone(true) : g.materials.ghostOf(this.source);
    g.root.add(g.model);
  }

  private add(kind: CompareKind, method: Ghost['method'], style: MethodStyle): Ghost {
    const root = new Group();
    root.name = `compare-ghost-${kind}-${method}`;
    root.matrixAutoUpdate = false;
    const materials = new GhostMaterials({ opacity: 0.55, emissive: glow(style.color) });
    if (kind === 'position') {
      const marker = methodMarker(style);
      root.add(marker);
      this.root.add(root);
      const ghost: Ghost = { kind, method, root, tag: null, materials, marker, model: null, solid: false };
      this.ghosts.push(ghost);
      return ghost;
    }
    const element = document.createElement('div');
    element.className = `compare-tag ${kind}`;
    element.style.setProperty('--method-color', style.css);
    const shape = document.createElement('span');
    shape.className = `method-shape shape-${style.shape}`;
    const name = document.createElement('span');
    name.className = 'compare-tag-name';
    element.append(shape, name);
    const tag = new CSS2DObject(element);
    tag.center.set(0.5, 1);
    this.tagList.push(tag);
    this.root.add(root, tag);
    const ghost: Ghost = { kind, method, root, tag, materials, marker: null, model: null, solid: false };
    this.ghosts.push(ghost);
    return ghost;
  }
}
