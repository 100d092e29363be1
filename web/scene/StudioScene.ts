import { Box3, Mesh, Vector3, type Material, type Object3D, type Texture } from 'three';
import type { CompiledTrack } from '../core/Core';
import type { Key, Track } from '../core/types';
import type { EditorFields } from '../state/EditorState';
import type { StudioDocument } from '../state/document/StudioDocument';
import { AnimatedObject } from './AnimatedObject';
import { MODEL_SIZE, restingHeight } from './fitModel';
import { KeyMarkers, type KeyLabeler } from './KeyMarkers';
import { Stage } from './Stage';
import { Trajectory } from './Trajectory';

/**
 * What the editor and the player draw: the stage with the animated object, the keys and the trajectory.
 * The editor composes its gizmo and picker onto it (KeyTools).
 */
export class StudioScene {
  readonly stage: Stage;
  readonly animated = new AnimatedObject();
  readonly markers: KeyMarkers;
  readonly trajectory = new Trajectory();
  private model: Object3D | null = null;
  /** How high a key's origin sits when the model rests on the floor (a click on the floor adds a key there). */
  private restingHeight = MODEL_SIZE / 2;
  private shownTrack: Track | null = null;
  /** The shown track compiled in the core (given with the document), which poses the object. */
  private compiled: CompiledTrack | null = null;
  private readonly box = new Box3();
  private readonly point = new Vector3();

  constructor(container: HTMLElement, labeler: KeyLabeler) {
    this.stage = new Stage(container);
    this.markers = new KeyMarkers(labeler);
    this.stage.scene.add(this.animated.root, this.markers.root, this.trajectory.root);
    this.stage.onResize((w, h) => this.trajectory.setResolution(w, h));
    this.stage.onBeforeDraw(() => {
      this.markers.sortFrom(this.stage.camera.position);
      this.markers.declutter(this.stage.camera, this.stage.width, this.stage.height);
    });
  }

  /** How high a key's origin sits when the model rests on the floor. */
  get modelRestingHeight(): number {
    return this.restingHeight;
  }

  /** Uses `model` (already fitted to the standard size) for the animated object and the key copies. */
  setModel(model: Object3D): void {
    this.restingHeight = restingHeight(model); // measured before it is posed anywhere
    const old = this.model;
    this.model = model;
    this.animated.setModel(model);
    this.markers.setModel(model);
    if (old) disposeModel(old);
    this.stage.invalidate();
  }

  /** Shows the document, its track compiled in the core, and the editor state (after any change of either). */
  show(doc: StudioDocument, compiled: CompiledTrack, editor: EditorFields): void {
    this.compiled = compiled;
    const { track, view } = doc;
    const selected = editor.selected !== null && editor.selected < track.keys.length ? editor.selected : null;
    this.markers.update(track.keys, selected);
    this.markers.setVisible(view.showKeys, view.showLabels);
    if (track !== this.shownTrack) {
      this.trajectory.update(track, compiled);
      this.shownTrack = track;
    }
    this.trajectory.setVisible(view.showTrajectory);
    this.stage.invalidate();
  }

  /** Poses the animated object at `time`, exactly as the core samples it. */
  showTime(time: number): void {
    if (!this.compiled) return; // nothing shown yet
    this.compiled.sample(time, this.animated.poseElements);
    this.animated.poseChanged();
    this.stage.invalidate();
  }

  /** Draws a frame when something changed; returns whether it drew. */
  render(): boolean {
    return this.stage.renderIfNeeded();
  }

  /** Points the camera at all the keys. */
  frameAll(keys: readonly Key[]): void {
    this.box.makeEmpty();
    for (const k of keys) this.box.expandByPoint(this.point.fromArray(k.position));
    this.box.expandByScalar(MODEL_SIZE);
    const center = this.box.getCenter(new Vector3());
    const radius = this.box.getSize(new Vector3()).length() / 2;
    const camera = this.stage.camera;
    const distance = radius / Math.sin((camera.fov * Math.PI) / 360);
    const direction = camera.position.clone().sub(this.stage.orbit.target).normalize();
    this.stage.orbit.target.copy(center);
    camera.position.copy(center).addScaledVector(direction, distance);
    this.stage.orbit.update();
    this.stage.invalidate();
  }
}

/** Frees the GPU side of a model that is no longer shown (geometries, materials, their textures). */
function disposeModel(model: Object3D): void {
  model.traverse((o) => {
    if (!(o instanceof Mesh)) return;
    o.geometry.dispose();
    const materials: Material[] = Array.isArray(o.material) ? o.material : [o.material];
    for (const m of materials) {
      for (const value of Object.values(m)) if ((value as Texture | null)?.isTexture) (value as Texture).dispose();
      m.dispose();
    }
  });
}
