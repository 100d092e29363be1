import { Group, Matrix4, type Object3D } from 'three';

/** The model that moves: its matrix is exactly the pose sampled from the core, written in place every frame. */
export class AnimatedObject {
  readonly root = new Group();
  private model: Object3D | null = null;

  constructor() {
    this.root.name = 'animated-object';
    this.root.matrixAutoUpdate = false;
  }

  setModel(model: Object3D): void {
    if (this.model) this.root.remove(this.model);
    this.model = model;
    this.root.add(model);
  }

  /** The 16 numbers the core writes the pose into (column-major, as three.js). */
  get poseElements(): number[] {
    return this.root.matrix.elements;
  }

  /** Call after writing poseElements. */
  poseChanged(): void {
    this.root.matrixWorldNeedsUpdate = true;
  }

  get matrix(): Matrix4 {
    return this.root.matrix;
  }
}
