/** A typed-array constructor the view can make over WASM memory. */
interface ViewConstructor<T> {
  new (buffer: ArrayBuffer, byteOffset: number, length: number): T;
  readonly BYTES_PER_ELEMENT: number;
}

/**
 * A typed view of `length` elements at a byte pointer into WASM memory, re-created only when the memory
 * has grown (which replaces its buffer and detaches old views) or the pointer or length changed.
 */
export class WasmArrayView<T extends Float32Array | Float64Array> {
  private buffer: ArrayBuffer | null = null;
  private pointer = -1;
  private view: T;

  constructor(private readonly memory: WebAssembly.Memory, private readonly make: ViewConstructor<T>) {
    this.view = new make(new ArrayBuffer(0), 0, 0);
  }

  /** The view of `length` elements at `pointer`: the same object while nothing changed. */
  at(pointer: number, length: number): T {
    const buffer = this.memory.buffer;
    if (buffer !== this.buffer || pointer !== this.pointer || length !== this.view.length) {
      this.buffer = buffer;
      this.pointer = pointer;
      this.view = new this.make(buffer, pointer, length);
    }
    return this.view;
  }

  /** The whole memory (index = byte pointer / element size); re-read it after any call that may allocate. */
  whole(): T {
    return this.at(0, Math.floor(this.memory.buffer.byteLength / this.make.BYTES_PER_ELEMENT));
  }
}
