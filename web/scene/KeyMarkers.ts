import { Group, type Object3D, type Raycaster } from 'three';
import { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import type { Key } from '../core/types';
import { GhostMaterials } from './GhostMaterials';
import { MODEL_SIZE } from './fitModel';

/** Writes a key's label text (the UI owns the words). */
export type KeyLabeler = (index: number, time: number) => string;

interface Marker {
  /** At the key's position (the label hangs here, upright). */
  readonly root: Group;
  /** The key's orientation. */
  readonly pose: Group;
  ghost: Object3D;
  /** Whether the ghost wears the selected look. */
  selectedLook: boolean;
  readonly label: CSS2DObject;
}

const NORMAL = { opacity: 0.38, emissive: null };
const SELECTED = { opacity: 0.62, emissive: 0x1d4f7a };

/** The keys as see-through copies of the model at their poses, each labelled with its number and time. */
export class KeyMarkers {
  readonly root = new Group();
  private readonly markers: Marker[] = [];
  private model: Object3D | null = null;
  private normal = new GhostMaterials(NORMAL);
  private selected = new GhostMaterials(SELECTED);
  private keys: readonly Key[] = [];

  constructor(private readonly labeler: KeyLabeler) {
    this.root.name = 'key-markers';
  }

  setModel(model: Object3D): void {
    this.model = model;
    this.normal.dispose();
    this.selected.dispose();
    this.normal = new GhostMaterials(NORMAL);
    this.selected = new GhostMaterials(SELECTED);
    for (const m of this.markers) this.replaceGhost(m, m.selectedLook);
  }

  /** Shows `keys` (reusing the copies), highlighting the selected one. */
  update(keys: readonly Key[], selected: number | null): void {
    this.keys = keys;
    while (this.markers.length > keys.length) this.removeMarker();
    while (this.markers.length < keys.length) this.addMarker();
    keys.forEach((key, i) => {
      const m = this.markers[i];
      m.root.position.fromArray(key.position);
      m.pose.quaternion.fromArray(key.rotation).normalize();
      if (m.selectedLook !== (i === selected)) this.replaceGhost(m, i === selected);
      m.label.element.classList.toggle('selected', i === selected);
    });
    this.relabel();
  }

  /** Rewrites every label (after an edit or a language change). */
  relabel(): void {
    this.keys.forEach((key, i) => {
      this.markers[i].label.element.textContent = this.labeler(i, key.time);
    });
  }

  setVisible(keys: boolean, labels: boolean): void {
    this.root.visible = keys || labels;
    for (const m of this.markers) {
      m.ghost.visible = keys;
      m.label.visible = labels;
    }
  }

  /** Index of the nearest key copy under the ray, or null. */
  pick(raycaster: Raycaster): number | null {
    if (!this.root.visible) return null;
    const hits = raycaster.intersectObjects(this.markers.filter((m) => m.ghost.visible).map((m) => m.ghost), true);
    for (const hit of hits) {
      const index = this.markers.findIndex((m) => isInside(hit.object, m.ghost));
      if (index >= 0) return index;
    }
    return null;
  }

  private addMarker(): void {
    const root = new Group();
    const element = document.createElement('div');
    element.className = 'key-label';
    const label = new CSS2DObject(element);
    label.position.set(0, MODEL_SIZE * 0.45, 0);
    label.center.set(0.5, 1);
    root.add(label);
    const pose = new Group();
    root.add(pose);
    const marker: Marker = { root, pose, ghost: new Group(), label, selectedLook: false };
    pose.add(marker.ghost);
    this.replaceGhost(marker, false);
    this.markers.push(marker);
    this.root.add(root);
  }

  private removeMarker(): void {
    const m = this.markers.pop();
    if (!m) return;
    m.label.element.remove();
    this.root.remove(m.root);
  }

  private replaceGhost(m: Marker, selected: boolean): void {
    m.selectedLook = selected;
    if (!this.model) return;
    const visible = m.ghost.visible;
    m.pose.remove(m.ghost);
    m.ghost = (selected ? this.selected : this.normal).ghostOf(this.model);
    m.ghost.visible = visible;
    m.pose.add(m.ghost);
  }
}

function isInside(object: Object3D, ancestor: Object3D): boolean {
  for (let o: Object3D | null = object; o; o = o.parent) if (o === ancestor) return true;
  return false;
}
