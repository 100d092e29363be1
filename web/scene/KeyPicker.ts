import { Plane, Raycaster, Vector2, Vector3 } from 'three';
import type { KeyMarkers } from './KeyMarkers';
import type { Key } from '../core/types';
import { GROUND_HALF_SIZE, type Stage } from './Stage';

/** A press that moves less than this (CSS pixels) is a click; more is an orbit drag. */
export const CLICK_TOLERANCE = 5;
/**
 * How far from the keys (beyond the rectangle on the floor under them) a click still adds a key: this many world
 * units, or as far as the keys spread when they spread more. A click nearer the horizon is taken as a miss
 * (deselect): on a small screen a tap just under the horizon would put a key very far away.
 */
const MIN_REACH = 4;

/** Whether floor point (x, z) is within reach of the keys' floor rectangle `box` (minX, minZ, maxX, maxZ). */
export function withinReach(x: number, z: number, box: ArrayLike<number>): boolean {
  const reach = Math.max(MIN_REACH, box[2] - box[0], box[3] - box[1]);
  const dx = Math.max(box[0] - x, 0, x - box[2]);
  const dz = Math.max(box[1] - z, 0, z - box[3]);
  return Math.hypot(dx, dz) <= reach;
}

export interface PickHandlers {
  onKey(index: number): void;
  /** The floor at (x, z); `restingHeight`: how high a key's origin sits when the model rests there. */
  onGround(x: number, z: number, restingHeight: number): void;
  onNothing(): void;
}

/**
 * Turns clicks on the canvas into key picks and ground points, leaving drags to the orbit
 * controls and presses on the gizmo to the gizmo.
 */
export class KeyPicker {
  private readonly raycaster = new Raycaster();
  private readonly ndc = new Vector2();
  private readonly floor = new Plane(new Vector3(0, 1, 0), 0);
  private readonly hit = new Vector3();
  private press: { x: number; y: number; id: number } | null = null;
  /** The keys' rectangle on the floor: min x, min z, max x, max z. */
  private readonly keyBox = new Float64Array([0, 0, 0, 0]);

  constructor(
    private readonly stage: Stage,
    private readonly markers: KeyMarkers,
    /** True while the pointer is on a gizmo handle or dragging it. */
    private readonly gizmoBusy: () => boolean,
    private readonly restingHeight: () => number,
    private readonly handlers: PickHandlers,
  ) {
    const canvas = stage.renderer.domElement;
    canvas.addEventListener('pointerdown', (e) => this.onDown(e));
    canvas.addEventListener('pointerup', (e) => this.onUp(e));
    canvas.addEventListener('pointercancel', () => (this.press = null));
  }

  /** Where the keys are (a click far beyond them is a miss). */
  setKeys(keys: readonly Key[]): void {
    const b = this.keyBox;
    b.set([Infinity, Infinity, -Infinity, -Infinity]);
    for (const { position: [x, , z] } of keys) {
      b[0] = Math.min(b[0], x);
      b[1] = Math.min(b[1], z);
      b[2] = Math.max(b[2], x);
      b[3] = Math.max(b[3], z);
    }
  }

  /** The key under a viewport point, or null. */
  keyAt(clientX: number, clientY: number): number | null {
    this.aim(clientX, clientY);
    return this.markers.pick(this.raycaster);
  }

  /** The ground point under a viewport point into `out`, or null off the ground. */
  groundAt(clientX: number, clientY: number, out: Vector3): Vector3 | null {
    this.aim(clientX, clientY);
    if (!this.raycaster.ray.intersectPlane(this.floor, out)) return null;
    if (Math.abs(out.x) > GROUND_HALF_SIZE || Math.abs(out.z) > GROUND_HALF_SIZE) return null;
    return this.keyBox[0] > this.keyBox[2] || withinReach(out.x, out.z, this.keyBox) ? out : null;
  }

  private onDown(e: PointerEvent): void {
    // The gizmo's listener may run after this one (its code loads after the first frame), so pointerup asks again.
    this.press = e.button === 0 && e.isPrimary && !this.gizmoBusy() ? { x: e.clientX, y: e.clientY, id: e.pointerId } : null;
  }

  private onUp(e: PointerEvent): void {
    const press = this.press;
    this.press = null;
    if (!press || press.id !== e.pointerId || e.button !== 0 || this.gizmoBusy()) return;
    if (Math.hypot(e.clientX - press.x, e.clientY - press.y) > CLICK_TOLERANCE) return;
    const key = this.keyAt(e.clientX, e.clientY);
    if (key !== null) return this.handlers.onKey(key);
    const ground = this.groundAt(e.clientX, e.clientY, this.hit);
    if (ground) return this.handlers.onGround(ground.x, ground.z, this.restingHeight());
    this.handlers.onNothing();
  }

  private aim(clientX: number, clientY: number): void {
    this.stage.pointerToNdc(clientX, clientY, this.ndc);
    this.raycaster.setFromCamera(this.ndc, this.stage.camera);
  }
}
