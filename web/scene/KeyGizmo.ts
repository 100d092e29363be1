import { Object3D, Vector3 } from 'three';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import type { Key, Quat, Vec3 } from '../core/types';
import type { GizmoMode, GizmoSpace } from '../state/EditorState';
import type { Stage } from './Stage';

export const TRANSLATION_SNAP = 0.25;
export const ROTATION_SNAP = Math.PI / 12; // 15°

export interface GizmoHandlers {
  /** Every step of a drag, with the key's new position or rotation. */
  onMove(index: number, position: Vec3): void;
  onRotate(index: number, rotation: Quat): void;
  /** The drag ended (the moves so far are one step). */
  onRelease(): void;
}

/** The part of three's gizmo that lays out its handles (not in its public API). */
interface GizmoHandles extends Object3D {
  isTransformControlsGizmo: true;
  gizmo: { translate: Object3D };
}

/**
 * Translate and rotate handles (three's TransformControls) on the selected key. The gizmo moves a
 * stand-in object; each change is reported as an edit and the key copies follow from the document.
 */
export class KeyGizmo {
  readonly controls: TransformControls;
  private readonly proxy = new Object3D();
  private index: number | null = null;
  private readonly local = new Vector3();
  private readonly world = new Vector3();

  constructor(private readonly stage: Stage, handlers: GizmoHandlers) {
    this.controls = new TransformControls(stage.camera, stage.renderer.domElement);
    this.controls.setSize(1.1);
    this.proxy.name = 'gizmo-target';
    stage.scene.add(this.proxy, this.controls.getHelper());
    this.controls.addEventListener('dragging-changed', (e) => {
      stage.orbit.enabled = !e.value;
    });
    this.controls.addEventListener('objectChange', () => {
      if (this.index === null || !this.controls.dragging) return;
      const p = this.proxy.position;
      const q = this.proxy.quaternion;
      if (this.controls.mode === 'rotate') handlers.onRotate(this.index, [q.x, q.y, q.z, q.w]);
      else handlers.onMove(this.index, [p.x, p.y, p.z]);
    });
    this.controls.addEventListener('mouseUp', () => handlers.onRelease());
  }

  /** Puts the gizmo on key `index` (or removes it for null). */
  attach(index: number | null, key: Key | null): void {
    this.index = index;
    if (index === null || !key) {
      this.controls.detach();
      return;
    }
    this.sync(key);
    if (this.controls.object !== this.proxy) this.controls.attach(this.proxy);
  }

  /** Follows the key after an edit that did not come from this gizmo. */
  sync(key: Key): void {
    if (this.controls.dragging) return;
    this.proxy.position.fromArray(key.position);
    this.proxy.quaternion.fromArray(key.rotation).normalize();
  }

  setMode(mode: GizmoMode): void {
    this.controls.setMode(mode);
  }

  setSpace(space: GizmoSpace): void {
    this.controls.setSpace(space);
  }

  setSnap(on: boolean): void {
    this.controls.setTranslationSnap(on ? TRANSLATION_SNAP : null);
    this.controls.setRotationSnap(on ? ROTATION_SNAP : null);
  }

  /** True while the pointer is over a handle or dragging one (a press then belongs to the gizmo). */
  get busy(): boolean {
    return this.controls.object !== undefined && (this.controls.dragging || this.controls.axis !== null);
  }

  get dragging(): boolean {
    return this.controls.dragging;
  }

  /**
   * Viewport CSS pixels of the translate arrow of `axis` (its head, where a person grabs it), or
   * null without a selected key. Read from the handle's own matrix, laid out for the last frame.
   */
  translateHandleScreenPosition(axis: 'X' | 'Y' | 'Z'): { x: number; y: number } | null {
    if (this.index === null || this.controls.mode !== 'translate') return null;
    const gizmo = this.controls.getHelper().children.find((c): c is GizmoHandles => 'isTransformControlsGizmo' in c);
    const handle = gizmo?.gizmo.translate.children.find((c) => c.name === axis);
    if (!handle) return null;
    this.controls.getHelper().updateMatrixWorld(true);
    // The arrow heads sit at 0.5–0.6 along the handle's axis (three's TransformControls layout).
    this.local.set(axis === 'X' ? 0.52 : 0, axis === 'Y' ? 0.52 : 0, axis === 'Z' ? 0.52 : 0);
    this.world.copy(this.local).applyMatrix4(handle.matrixWorld);
    return this.stage.worldToScreen(this.world.x, this.world.y, this.world.z, { x: 0, y: 0 });
  }
}
