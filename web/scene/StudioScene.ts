import { Mesh, type Material, type Object3D, type Texture } from 'three';
import type { CompiledTrack } from '../core/Core';
import type { Key, Track } from '../core/types';
import type { EditorFields } from '../state/EditorState';
import type { StudioDocument } from '../state/document/StudioDocument';
import { AnimatedObject } from './AnimatedObject';
import { MODEL_SIZE, restingHeight } from './fitModel';
import { KeyMarkers, LABEL_HEIGHT, type KeyLabeler } from './KeyMarkers';
import { fitView } from './stageCamera';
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
  /** The keys last shown (a new free area frames them again while `stage.framing` holds). */
  private keys: readonly Key[] = [];
  private readonly onScreen = { x: 0, y: 0 };
  /** Whether the first shown document's programs were handed to the GPU ahead of the first frame. */
  private shadersPrepared = false;
  private readonly position: number[] = [0, 0, 0];
  private readonly target: number[] = [0, 0, 0];

  constructor(container: HTMLElement, labeler: KeyLabeler) {
    this.stage = new Stage(container);
    this.markers = new KeyMarkers(labeler);
    this.stage.scene.add(this.animated.root, this.markers.root, this.trajectory.root);
    this.stage.onResize((w, h) => this.trajectory.setResolution(w, h));
    this.stage.onBeforeDraw(() => {
      this.markers.sortFrom(this.stage.camera.position);
      // A label or tag the label renderer first shows in this frame is measured in the next.
      if (!this.markers.declutter(this.stage.camera, this.stage.width, this.stage.height, this.stage.freeArea)) this.stage.invalidate();
    });
    this.stage.onFreeAreaChange(() => {
      if (this.stage.framing && !this.keysFit(this.keys)) this.frameAll(this.keys);
    });
  }

  /** How high a key's origin sits when the model rests on the floor. */
  get modelRestingHeight(): number {
    return this.restingHeight;
  }

  /** The model shown (fitted to the standard size). */
  get currentModel(): Object3D {
    if (!this.model) throw new Error('no model shown yet');
    return this.model;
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
    this.keys = track.keys;
    const selected = editor.selected !== null && editor.selected < track.keys.length ? editor.selected : null;
    this.markers.update(track.keys, selected);
    this.markers.setVisible(view.showKeys, view.showLabels);
    if (track !== this.shownTrack) {
      this.trajectory.update(track, compiled);
      this.shownTrack = track;
    }
    this.trajectory.setVisible(view.showTrajectory);
    if (!this.shadersPrepared) this.stage.prepareShaders();
    this.shadersPrepared = true;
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

  /** Points the camera at all the keys, as close as they fit in the free area (the camera keeps its direction). */
  frameAll(keys: readonly Key[]): void {
    const { camera, orbit } = this.stage;
    camera.updateMatrixWorld();
    const e = camera.matrixWorld.elements;
    const basis = { right: [e[0], e[1], e[2]], up: [e[4], e[5], e[6]], back: [e[8], e[9], e[10]] };
    // Each key with its label above it; the ball around each point holds the model.
    const points: number[] = [];
    for (const k of keys) points.push(...k.position, k.position[0], k.position[1] + LABEL_HEIGHT, k.position[2]);
    const { width, height } = this.stage.freeArea;
    fitView(points, basis, this.stage.tanHalfHeight, width / height, MODEL_SIZE * 0.7, this.position, this.target);
    orbit.target.fromArray(this.target);
    camera.position.fromArray(this.position);
    // Beyond the orbit's reach (a huge document), stand at its farthest, looking at the same point.
    const distance = camera.position.distanceTo(orbit.target);
    if (distance > orbit.maxDistance) camera.position.sub(orbit.target).multiplyScalar(orbit.maxDistance / distance).add(orbit.target);
    this.stage.cameraByApp = true;
    orbit.update();
    this.stage.cameraByApp = false;
    this.stage.framing = true;
    this.stage.invalidate();
  }

  /** Whether every key and its label is on screen inside the free area, a margin in from its edges. */
  private keysFit(keys: readonly Key[]): boolean {
    const f = this.stage.freeArea;
    const margin = Math.min(f.width, f.height) * 0.06;
    const inside = (x: number, y: number, z: number): boolean => {
      const p = this.onScreen;
      return this.stage.worldToCanvas(x, y, z, p) && p.x >= f.x + margin && p.x <= f.x + f.width - margin && p.y >= f.y + margin && p.y <= f.y + f.height - margin;
    };
    return keys.every(({ position: [x, y, z] }) => inside(x, y, z) && inside(x, y + LABEL_HEIGHT, z));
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
