import { Color, Mesh, type Material, type Object3D } from 'three';

/** Look of a see-through key copy. */
export interface GhostLook {
  readonly opacity: number;
  /** Added glow, for the selected key; null for none. */
  readonly emissive: number | null;
}

/**
 * Semi-transparent versions of a model's materials, made once per model and shared by all the
 * key copies (so a hundred keys cost no more materials than one).
 */
export class GhostMaterials {
  private readonly cache = new Map<Material, Material>();

  constructor(private readonly look: GhostLook) {}

  /** A clone of `model` whose meshes use ghost materials and cast no shadow. */
  ghostOf(model: Object3D): Object3D {
    const copy = model.clone(true);
    copy.traverse((o) => {
      if (!(o instanceof Mesh)) return;
      o.castShadow = false;
      o.material = Array.isArray(o.material) ? o.material.map((m) => this.of(m)) : this.of(o.material);
    });
    return copy;
  }

  dispose(): void {
    for (const m of this.cache.values()) m.dispose();
    this.cache.clear();
  }

  /** The ghost version of `original` (the same object for the same material). */
  of(original: Material): Material {
    let m = this.cache.get(original);
    if (!m) {
      m = original.clone();
      m.transparent = true;
      m.opacity = this.look.opacity;
      m.depthWrite = true; // only the nearest surface of a copy shows: cleaner than seeing its inside
      const emissive = (m as Material & { emissive?: Color }).emissive;
      if (this.look.emissive !== null && emissive instanceof Color) emissive.setHex(this.look.emissive);
      this.cache.set(original, m);
    }
    return m;
  }
}
