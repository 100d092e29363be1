import { Group, Quaternion, Vector3 } from 'three';
import { FatPolyline } from './FatPolyline';

/** The axes' colours: the plots' x, y, z. */
const AXIS_COLORS = [0xff6b6b, 0x5cd966, 0x5b9bff] as const;
const AXES = [new Vector3(1, 0, 0), new Vector3(0, 1, 0), new Vector3(0, 0, 1)];
/** Tripods drawn at once: the segment's two keys. */
const COUNT = 2;

/**
 * Squad's inner quadrangle points sᵢ of the segment's two keys, each drawn as the orientation it is: a dashed
 * tripod (the turned x, y, z axes) at its key's position, beside the model's own copy at the key.
 */
export class SquadTripods {
  readonly root = new Group();
  private readonly axes: FatPolyline[][] = [];
  private readonly xyz = new Float32Array(6);
  private readonly turn = new Quaternion();
  private readonly tip = new Vector3();

  constructor(private readonly length: number) {
    this.root.name = 'squad-inner-points';
    for (let k = 0; k < COUNT; k++) {
      const tripod = AXIS_COLORS.map((color) => new FatPolyline({ color, width: 3.5, dash: { size: 0.09, gap: 0.06 } }));
      for (const axis of tripod) {
        axis.material.depthTest = false;
        axis.line.renderOrder = 10;
        this.root.add(axis.line);
      }
      this.axes.push(tripod);
    }
    this.hide();
  }

  setResolution(width: number, height: number): void {
    for (const tripod of this.axes) for (const axis of tripod) axis.setResolution(width, height);
  }

  hide(): void {
    for (const tripod of this.axes) for (const axis of tripod) axis.line.visible = false;
  }

  /** Tripod k at `at`, turned by the unit quaternion q (x, y, z, w). */
  show(k: number, at: ArrayLike<number>, q: ArrayLike<number>): void {
    this.turn.set(q[0], q[1], q[2], q[3]);
    this.axes[k].forEach((axis, a) => {
      this.tip.copy(AXES[a]).applyQuaternion(this.turn).multiplyScalar(this.length);
      for (let c = 0; c < 3; c++) this.xyz[c] = at[c];
      this.xyz[3] = at[0] + this.tip.x;
      this.xyz[4] = at[1] + this.tip.y;
      this.xyz[5] = at[2] + this.tip.z;
      axis.setPoints(this.xyz, 2);
      axis.line.visible = true;
    });
  }

  /** How many tripods are shown (for the test hook). */
  get shown(): number {
    return this.axes.filter((tripod) => tripod[0].line.visible).length;
  }
}
