import type { GltfAsset } from './glbContainer';

const COMPONENTS: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };
/** Bytes per component, and the divisor a normalized integer is read with. */
const COMPONENT_TYPES: Record<number, { bytes: number; read: (v: DataView, at: number) => number; max: number }> = {
  5120: { bytes: 1, read: (v, at) => v.getInt8(at), max: 127 },
  5121: { bytes: 1, read: (v, at) => v.getUint8(at), max: 255 },
  5122: { bytes: 2, read: (v, at) => v.getInt16(at, true), max: 32767 },
  5123: { bytes: 2, read: (v, at) => v.getUint16(at, true), max: 65535 },
  5125: { bytes: 4, read: (v, at) => v.getUint32(at, true), max: 4294967295 },
  5126: { bytes: 4, read: (v, at) => v.getFloat32(at, true), max: 1 },
};

/** Reads accessors (strided, normalized or sparse) as plain floats. */
export class AccessorReader {
  private readonly view: DataView;

  constructor(private readonly asset: GltfAsset) {
    this.view = new DataView(asset.bin.buffer, asset.bin.byteOffset, asset.bin.byteLength);
  }

  floats(index: number): { array: Float32Array; size: number } {
    const accessor = this.asset.json.accessors?.[index];
    const type = accessor && COMPONENT_TYPES[accessor.componentType];
    const size = accessor && COMPONENTS[accessor.type];
    if (!accessor || !type || !size) throw new Error(`accessor ${index} cannot be read`);
    const array = new Float32Array(accessor.count * size);
    if (accessor.bufferView !== undefined) this.fill(array, accessor.bufferView, accessor.byteOffset ?? 0, accessor.count, size, type, accessor.normalized === true);
    const sparse = accessor.sparse as { count: number; indices: { bufferView: number; byteOffset?: number; componentType: number }; values: { bufferView: number; byteOffset?: number } } | undefined;
    if (sparse) {
      const at = new Float32Array(sparse.count);
      this.fill(at, sparse.indices.bufferView, sparse.indices.byteOffset ?? 0, sparse.count, 1, COMPONENT_TYPES[sparse.indices.componentType], false);
      const values = new Float32Array(sparse.count * size);
      this.fill(values, sparse.values.bufferView, sparse.values.byteOffset ?? 0, sparse.count, size, type, accessor.normalized === true);
      at.forEach((k, j) => array.set(values.subarray(j * size, (j + 1) * size), k * size));
    }
    return { array, size };
  }

  private fill(out: Float32Array, viewIndex: number, offset: number, count: number, size: number, type: (typeof COMPONENT_TYPES)[number], normalized: boolean): void {
    const view = this.asset.json.bufferViews?.[viewIndex];
    if (!view || !type) throw new Error(`buffer view ${viewIndex} cannot be read`);
    const stride = view.byteStride ?? type.bytes * size;
    const start = (view.byteOffset ?? 0) + offset;
    if (start + stride * (count - 1) + type.bytes * size > this.view.byteLength) throw new Error(`buffer view ${viewIndex} runs past the data`);
    for (let k = 0; k < count; k++) {
      for (let c = 0; c < size; c++) {
        const v = type.read(this.view, start + k * stride + c * type.bytes);
        out[k * size + c] = normalized ? Math.max(v / type.max, -1) : v;
      }
    }
  }
}
