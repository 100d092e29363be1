import { Group, Matrix4, Quaternion, Vector3, type Object3D } from 'three';
import { FatPolyline } from './FatPolyline';
import { GhostMaterials } from './GhostMaterials';

/** The student's path and object: magenta, away from every method's colour and the key markers. */
const STUDENT_COLOR = 0xff4fd8;
const PATH_WIDTH = 3;
/** The most points drawn of a student's path (a longer output is thinned evenly). */
const MAX_PATH_POINTS = 20_000;

/**
 * A student's program output in the 3D view: its path (a line of its own colour beside the reference trajectory) and
 * its object as a see-through ghost at the playhead. Posed from a position and a quaternion read from the output, so
 * a wrongly laid out matrix still draws a rigid object.
 */
export class StudentOverlay {
  readonly root = new Group();
  private readonly path = new FatPolyline({ color: STUDENT_COLOR, width: PATH_WIDTH, opacity: 0.95 });
  private readonly ghost = new Group();
  private readonly materials = new GhostMaterials({ opacity: 0.45, emissive: 0x7a1a66 });
  private model: Object3D | null = null;
  private points = new Float32Array(0);
  private readonly matrix = new Matrix4();
  private readonly position = new Vector3();
  private readonly rotation = new Quaternion();
  private readonly unit = new Vector3(1, 1, 1);

  constructor() {
    this.root.name = 'student-overlay';
    this.ghost.name = 'student-ghost';
    this.ghost.matrixAutoUpdate = false;
    this.root.add(this.path.line, this.ghost);
    this.root.visible = false;
  }

  /** Uses a see-through copy of `model` for the student's object. */
  setModel(model: Object3D): void {
    if (this.model) this.ghost.remove(this.model);
    this.materials.dispose();
    this.model = this.materials.ghostOf(model);
    this.ghost.add(this.model);
  }

  /**
   * Draws the path through `count` positions, read by `positionAt(out, i)` (x, y, z into out); more than
   * MAX_PATH_POINTS are thinned evenly, keeping the first and the last.
   */
  setPath(count: number, positionAt: (out: Float32Array, offset: number, index: number) => void): void {
    const shown = Math.min(count, MAX_PATH_POINTS);
    if (this.points.length < 3 * shown) this.points = new Float32Array(3 * shown);
    for (let k = 0; k < shown; k++) {
      const index = shown === 1 ? 0 : Math.round((k * (count - 1)) / (shown - 1));
      positionAt(this.points, 3 * k, index);
    }
    this.path.setPoints(this.points, shown);
  }

  /** Puts the ghost at position p with unit quaternion q (x, y, z, w). */
  setPose(p: ArrayLike<number>, q: ArrayLike<number>): void {
    this.position.set(p[0], p[1], p[2]);
    this.rotation.set(q[0], q[1], q[2], q[3]);
    this.ghost.matrix.copy(this.matrix.compose(this.position, this.rotation, this.unit));
    this.ghost.matrixWorldNeedsUpdate = true;
  }

  setVisible(visible: boolean): void {
    this.root.visible = visible;
  }

  /** Keeps the line width in pixels after a resize. */
  setResolution(width: number, height: number): void {
    this.path.setResolution(width, height);
  }

  /** What is drawn (for the test hook): visible, path points, the ghost's matrix. */
  describe(): { visible: boolean; pathPoints: number; ghostMatrix: number[] } {
    return { visible: this.root.visible, pathPoints: this.path.line.geometry.instanceCount + 1, ghostMatrix: Array.from(this.ghost.matrix.elements) };
  }
}
