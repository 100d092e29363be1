import { Group, type Camera, type Object3D, type Raycaster, type Vector3 } from 'three';
import { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import type { Key } from '../core/types';
import { GhostInstances } from './GhostInstances';
import { GhostMaterials } from './GhostMaterials';
import { KeyLabelLayout, type LabelCompanions } from './KeyLabelLayout';
import type { ScreenArea } from './Stage';
import { MODEL_SIZE } from './fitModel';

/** Writes a key's label text (the UI owns the words). */
export type KeyLabeler = (index: number, time: number) => string;

const NORMAL = { opacity: 0.38, emissive: null };
const SELECTED = { opacity: 0.62, emissive: 0x1d4f7a };
/** What the layout takes while the labels are hidden (the companions' boxes are then placed alone). */
const NO_LABELS: readonly CSS2DObject[] = [];
/** A label hangs this high above its key, upright. */
export const LABEL_HEIGHT = MODEL_SIZE * 0.45;

/** The keys as see-through copies of the model at their poses, each labelled with its number and time. */
export class KeyMarkers {
  readonly root = new Group();
  private readonly ghostRoot = new Group();
  private readonly labelRoot = new Group();
  private readonly labels: CSS2DObject[] = [];
  /** Each label's full text (the layout may show the key number alone, or hide the label, where labels would overlap). */
  private readonly texts: string[] = [];
  private readonly layout = new KeyLabelLayout();
  private normalLook = new GhostMaterials(NORMAL);
  private selectedLook = new GhostMaterials(SELECTED);
  /** Every key but the selected one, and the selected one in its own look. */
  private normal: GhostInstances | null = null;
  private selected: GhostInstances | null = null;
  private keys: readonly Key[] = [];
  private selectedIndex: number | null = null;

  constructor(private readonly labeler: KeyLabeler) {
    this.root.name = 'key-markers';
    this.root.add(this.ghostRoot, this.labelRoot);
  }

  setModel(model: Object3D): void {
    for (const ghosts of [this.normal, this.selected]) ghosts?.dispose();
    this.normalLook.dispose();
    this.selectedLook.dispose();
    this.normalLook = new GhostMaterials(NORMAL);
    this.selectedLook = new GhostMaterials(SELECTED);
    this.normal = new GhostInstances(model, this.normalLook);
    this.selected = new GhostInstances(model, this.selectedLook);
    this.ghostRoot.clear();
    this.ghostRoot.add(this.normal.root, this.selected.root);
    this.poseGhosts();
  }

  /** Shows `keys`, highlighting the selected one. */
  update(keys: readonly Key[], selected: number | null): void {
    this.keys = keys;
    this.selectedIndex = selected;
    while (this.labels.length > keys.length) this.removeLabel();
    while (this.labels.length < keys.length) this.addLabel();
    keys.forEach((key, i) => {
      const label = this.labels[i];
      label.position.fromArray(key.position).y += LABEL_HEIGHT;
      label.element.classList.toggle('selected', i === selected);
    });
    this.poseGhosts();
    this.relabel();
    this.layout.invalidate();
  }

  /** Rewrites the labels (after an edit or a language change); an unchanged text is left alone. */
  relabel(): void {
    this.texts.length = this.keys.length;
    this.keys.forEach((key, i) => {
      const text = this.labeler(i, key.time);
      if (this.texts[i] === text) return;
      this.texts[i] = text;
      this.labels[i].element.textContent = text;
      this.labels[i].visible = true;
      this.layout.invalidate();
    });
  }

  /**
   * Keeps the labels from overlapping each other and the companions' boxes as seen by `camera` in a view of width × height whose
   * part `free` no panel or note covers (call before drawing); false while one of them is not drawn yet: draw another frame.
   */
  declutter(camera: Camera, width: number, height: number, free: ScreenArea): boolean {
    const shown = this.root.visible && this.labelRoot.visible;
    return this.layout.apply(shown ? this.labels : NO_LABELS, this.texts, camera, width, height, free, this.selectedIndex);
  }

  /**
   * Boxes drawn among the keys' labels (the teaching views' method tags and construction values): the labels give
   * way to them. Call again after their words change.
   */
  setCompanions(companions: LabelCompanions | null): void {
    this.layout.useCompanions(companions);
  }

  setVisible(keys: boolean, labels: boolean): void {
    if (labels !== this.labelRoot.visible) this.layout.invalidate();
    this.root.visible = keys || labels;
    this.ghostRoot.visible = keys;
    this.labelRoot.visible = labels;
  }

  /** Keeps the see-through copies in back-to-front order as seen from `eye` (call before drawing). */
  sortFrom(eye: Vector3): void {
    this.normal?.sortFrom(eye);
  }

  /** Index of the nearest key copy under the ray, or null. */
  pick(raycaster: Raycaster): number | null {
    if (!this.root.visible || !this.ghostRoot.visible) return null;
    const hits = [this.normal?.pick(raycaster), this.selected?.pick(raycaster)].filter((h) => h != null);
    hits.sort((a, b) => a.distance - b.distance);
    return hits[0]?.index ?? null;
  }

  private poseGhosts(): void {
    const selected = this.selectedIndex;
    this.normal?.setPoses(this.keys, (i) => i !== selected);
    this.selected?.setPoses(this.keys, (i) => i === selected);
  }

  private addLabel(): void {
    const element = document.createElement('div');
    element.className = 'key-label';
    const label = new CSS2DObject(element);
    label.center.set(0.5, 1);
    this.labels.push(label);
    this.labelRoot.add(label);
  }

  private removeLabel(): void {
    const label = this.labels.pop();
    if (!label) return;
    label.element.remove();
    this.labelRoot.remove(label);
  }
}
