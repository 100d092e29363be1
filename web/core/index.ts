// The bridge to the WASM interpolation core: loads the right .wasm, marshals tracks into its memory,
// and turns its refusals into TrackErrors. See wasm/README.md for the C ABI underneath.
import type { TrackWire, WireTrackCall } from './BatchSampler';
import type { CompiledTrack, Core, MotionSide } from './Core';
import { MOTION_DOUBLES, MOTION_SIDES, MOTION_UNKNOWN_SIDE, motionExports } from './motionExports';
import { TrackError, TrackErrorCode } from './TrackError';
import { EASES, EASE_SCOPES, EULER_ORDERS, ORIENTATION_METHODS, POSITION_METHODS, TANGENT_MODES, TIMING_MODES, type Pose, type Track } from './types';
import { instantiateCore, type CoreExports, type CoreInstance } from './wasmLoader';
import type { WasmArrayView } from './WasmArrayView';
import { WasmScratch } from './WasmScratch';
import { WASM_FILES } from './wasmFiles';

export * from './types';
export * from './trackLimits';
export { TrackError, TrackErrorCode } from './TrackError';
export type { CompiledTrack, Core, MotionSide } from './Core';
export type { BatchSampler, BatchOptions } from './BatchSampler';
export { BatchError, BatchErrorCode } from './BatchError';
export { WASM_FILES } from './wasmFiles';

/** Which build of the core: 'simd' (-msimd128) or 'scalar'. */
export type CoreVariant = Core['variant'];

/** How loadCore finds and picks the .wasm. */
export interface LoadCoreOptions {
  /** 'auto' (the default) takes 'simd' when the engine validates WASM SIMD, else 'scalar'. */
  variant?: CoreVariant | 'auto';
  /**
   * The folder holding the .wasm files. Default: `wasm/` of the site (vite copies public/wasm there) in the
   * browser, the repository's public/wasm/ in Node. Relative strings resolve against the page, or the working directory in Node.
   */
  wasmBase?: string | URL;
}

/** The core as loadCore returns it: a Core that also tells its WASM memory size (for leak tests); batches.ts samples many tracks on it. */
export interface WasmCore extends Core {
  /** Bytes of WASM memory; it only grows, so a steady value means nothing leaks. */
  readonly memoryBytes: number;
}


const NO_TCB = [0, 0, 0];
const KEY_DOUBLES = 11; // [time, px, py, pz, qx, qy, qz, qw, tension, continuity, bias]
const POSE_DOUBLES = 16;
const BYTES_PER_DOUBLE = 8;
/** The most keys whose wire form fits kf_alloc's int32 byte count (the saved format's MAX_KEYS, 1,000, is far lower). */
const MAX_WIRE_KEYS = Math.floor(0x7fffffff / (KEY_DOUBLES * BYTES_PER_DOUBLE));
/** In Node, from this file (web/core/) to the build output; not a literal, so vite leaves it alone. */
const NODE_WASM_DIR = '../../public/wasm/';
const NODE_FS = 'node:fs/promises';
const NODE_URL = 'node:url';
/** (func (result v128) i32.const 0 i8x16.splat i8x16.popcnt): valid only where WASM SIMD is. */
const SIMD_PROBE = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11]);

/** True when this engine runs WASM SIMD (fixed-width, 128-bit). */
export function simdSupported(): boolean {
  try {
    return WebAssembly.validate(SIMD_PROBE);
  } catch {
    return false;
  }
}

/** True in Node (vitest, scripts); false in a browser. */
function isNode(): boolean {
  return typeof process !== 'undefined' && typeof process.versions?.node === 'string' && typeof document === 'undefined';
}

/** The folder URL the .wasm files are read from. */
async function wasmFolder(base: string | URL | undefined): Promise<URL> {
  if (!isNode()) return new URL(base ?? `${import.meta.env?.BASE_URL ?? './'}wasm/`, document.baseURI);
  if (base === undefined) return new URL(NODE_WASM_DIR, import.meta.url);
  const { pathToFileURL } = (await import(/* @vite-ignore */ NODE_URL)) as typeof import('node:url');
  return new URL(base, pathToFileURL(`${process.cwd()}/`));
}

/** The bytes at `url`: fetched in the browser, read from disk in Node. */
async function readBytes(url: URL): Promise<BufferSource> {
  if (isNode()) {
    const { readFile } = (await import(/* @vite-ignore */ NODE_FS)) as typeof import('node:fs/promises');
    return readFile(url);
  }
  const response = await fetch(url);
  if (!response.ok) throw new Error(`keyframe-core: fetching ${url.href} answered ${response.status}`);
  return response.arrayBuffer();
}

/** Loads the WASM interpolation core (SIMD when available, unless `options.variant` says which). */
export async function loadCore(options: LoadCoreOptions = {}): Promise<WasmCore> {
  const wanted = options.variant ?? 'auto';
  const variant: CoreVariant = wanted === 'auto' ? (simdSupported() ? 'simd' : 'scalar') : wanted;
  const folder = await wasmFolder(options.wasmBase);
  const instance = await instantiateCore(await readBytes(new URL(WASM_FILES[variant], folder)));
  return createCore(instance, variant);
}

/** What every compiled track of one core shares: the module, its memory as doubles, and scratch regions in it. */
interface CoreContext {
  readonly exports: CoreExports;
  readonly doubles: WasmArrayView<Float64Array>;
  /** 16 doubles kf_track_sample writes into (a byte pointer). */
  readonly posePointer: number;
  /** The points kf_track_sample_curve writes, grown on demand. */
  readonly curve: WasmScratch;
  /** Frees the WASM side of tracks the app dropped without dispose(). */
  readonly finalizer: FinalizationRegistry<number>;
}

/** What a batch sampler needs of a core: its exports and how a track goes into its memory. */
export interface CoreBatchParts {
  readonly exports: CoreExports;
  readonly wire: TrackWire;
}

/** Each loaded core's batch parts, for batches.ts: the batch sampler's code is fetched only by the page that uses it. */
const batchParts = new WeakMap<Core, CoreBatchParts>();

/** The batch parts of `core` (one loadCore made). */
export function coreBatchParts(core: Core): CoreBatchParts {
  const parts = batchParts.get(core);
  if (!parts) throw new Error('keyframe-core: a batch needs a core made by loadCore');
  return parts;
}

/** The Core over one instantiated module: a persistent pose scratch, tracks compiled into its memory. */
function createCore(instance: CoreInstance, variant: CoreVariant): WasmCore {
  const { exports, doubles } = instance;
  const posePointer = allocDoubles(exports, POSE_DOUBLES);
  const context: CoreContext = {
    exports, doubles, posePointer, curve: new WasmScratch(exports, BYTES_PER_DOUBLE),
    finalizer: new FinalizationRegistry((handle) => exports.kf_track_destroy(handle)),
  };
  const core: WasmCore = {
    variant,
    get memoryBytes() {
      return exports.memory.buffer.byteLength;
    },
    compile: (track) => compileTrack(context, track),
    sample(track, time) {
      const compiled = compileTrack(context, track);
      try {
        return compiled.sample(time, new Float64Array(POSE_DOUBLES));
      } finally {
        compiled.dispose();
      }
    },
  };
  batchParts.set(core, { exports, wire: trackWire(context) });
  return core;
}

/** A byte pointer to `count` doubles of WASM memory; TrackError when the core is out of memory. */
function allocDoubles(exports: CoreExports, count: number): number {
  const pointer = exports.kf_alloc(count * BYTES_PER_DOUBLE);
  if (pointer === 0) throw new TrackError(TrackErrorCode.OutOfMemory);
  // A misaligned pointer would make every Float64Array index fractional: silently lost writes.
  if (pointer % BYTES_PER_DOUBLE !== 0) throw new Error(`keyframe-core: kf_alloc returned a misaligned ${pointer}`);
  return pointer;
}

/** The wire code of a method name: its index in `names`, or -1 (which the core refuses) for anything else. */
function methodCode(names: readonly string[], name: unknown): number {
  return typeof name === 'string' ? names.indexOf(name) : -1;
}

/** Like methodCode, but a missing optional field means the first (default) name. */
function optionalMethodCode(names: readonly string[], name: unknown): number {
  return name === undefined ? 0 : methodCode(names, name);
}

/** A number as is; anything else as NaN, so the core refuses it as non-finite (no coercion of strings). */
function numberOrNaN(value: unknown): number {
  return typeof value === 'number' ? value : NaN;
}

/** Writes an array of exactly `length` numbers; any other shape becomes NaNs for the core to refuse. */
function writeTuple(f64: Float64Array, at: number, value: unknown, length: number): void {
  const ok = Array.isArray(value) && value.length === length;
  for (let k = 0; k < length; k++) f64[at + k] = ok ? numberOrNaN((value as unknown[])[k]) : NaN;
}

/** Writes keys in the wire layout at double index `at`; the core validates them, in its order. */
function writeKeys(f64: Float64Array, at: number, keys: readonly unknown[]): void {
  for (let i = 0; i < keys.length; i++) {
    const key = keys[i] as { time?: unknown; position?: unknown; rotation?: unknown; tcb?: unknown } | null | undefined;
    const base = at + i * KEY_DOUBLES;
    f64[base] = numberOrNaN(key?.time);
    writeTuple(f64, base + 1, key?.position, 3);
    writeTuple(f64, base + 4, key?.rotation, 4);
    writeTuple(f64, base + 8, key?.tcb ?? NO_TCB, 3);
  }
}

/** Any value as the fields of a track document (a malformed one has none), for marshalling. */
function asDocument(track: unknown): Partial<Record<keyof Track, unknown>> {
  return (typeof track === 'object' && track !== null ? track : {}) as Partial<Record<keyof Track, unknown>>;
}

/** The timing's three wire codes: a member left out is its default (0), one not in its list -1. */
function timingCodes(timing: unknown): [number, number, number] {
  const t = asDocument(timing) as Record<string, unknown>;
  return [optionalMethodCode(TIMING_MODES, t.mode), optionalMethodCode(EASES, t.ease), optionalMethodCode(EASE_SCOPES, t.easeScope)];
}

/** Calls `call` with `track`'s wire arguments (kf_track_create's) while its keys are in WASM memory; returns what it returns. */
function withWireTrack<T>(context: CoreContext, track: Track, call: WireTrackCall<T>): T {
  const { exports } = context;
  const doc = asDocument(track);
  const keys: readonly unknown[] = Array.isArray(doc.keys) ? doc.keys : [];
  if (keys.length > MAX_WIRE_KEYS) throw new TrackError(TrackErrorCode.OutOfMemory, -1, `${keys.length} keys`);
  const keysPointer = keys.length > 0 ? allocDoubles(exports, keys.length * KEY_DOUBLES) : 0;
  try {
    writeKeys(context.doubles.whole(), keysPointer / BYTES_PER_DOUBLE, keys); // the view after kf_alloc: it may have grown memory
    return call(
      keysPointer, keys.length,
      methodCode(POSITION_METHODS, doc.position), methodCode(ORIENTATION_METHODS, doc.orientation),
      optionalMethodCode(TANGENT_MODES, doc.tangents), optionalMethodCode(EULER_ORDERS, doc.eulerOrder),
      ...timingCodes(doc.timing),
    );
  } finally {
    if (keysPointer !== 0) exports.kf_free(keysPointer);
  }
}

/** Validates and compiles `track` in the core; any malformed document becomes a TrackError. */
function compileTrack(context: CoreContext, track: Track): CompiledTrack {
  const { exports } = context;
  const handle = withWireTrack(context, track, (...wire) => exports.kf_track_create(...wire));
  if (handle === 0) throw refusal(exports.kf_last_error(), exports.kf_last_error_key(), asDocument(track));
  return new WasmCompiledTrack(context, handle);
}

/** How a batch puts a track into this core's memory and words the core's refusal of it. */
function trackWire(context: CoreContext): TrackWire {
  return {
    with: (track, call) => withWireTrack(context, track, call),
    refusal: (code, track) => refusal(code, context.exports.kf_last_error_key(), asDocument(track)),
  };
}

/** The field an unknown-method refusal is about, so its message can quote the offending value (as the reference does). */
const METHOD_FIELDS: Partial<Record<TrackErrorCode, keyof Track>> = {
  [TrackErrorCode.UnknownPositionMethod]: 'position',
  [TrackErrorCode.UnknownOrientationMethod]: 'orientation',
  [TrackErrorCode.UnknownTangentMode]: 'tangents',
  [TrackErrorCode.UnknownEulerOrder]: 'eulerOrder',
};

/** The TrackError for the core's refusal `code` of `doc`. */
function refusal(code: TrackErrorCode, key: number, doc: Partial<Record<keyof Track, unknown>>): TrackError {
  const field = METHOD_FIELDS[code];
  return new TrackError(code, key, field ? String(doc[field]) : undefined);
}

/** Copies `count` doubles from WASM memory (double index `from`) into `out` at `offset`. */
function copyOut(f64: Float64Array, from: number, out: Pose, offset: number, count: number): void {
  for (let k = 0; k < count; k++) out[offset + k] = f64[from + k];
}

/** A track living in WASM memory; sampling goes straight to the core and allocates nothing. */
class WasmCompiledTrack implements CompiledTrack {
  readonly startTime: number;
  readonly endTime: number;
  private handle: number;

  constructor(private readonly context: CoreContext, handle: number) {
    this.handle = handle;
    this.startTime = context.exports.kf_track_start_time(handle);
    this.endTime = context.exports.kf_track_end_time(handle);
    context.finalizer.register(this, handle, this);
  }

  sample<T extends Pose>(time: number, out: T, offset = 0): T {
    const handle = this.live();
    if (!(offset >= 0 && offset + POSE_DOUBLES <= out.length)) throw new RangeError(`sample: out has no room for 16 numbers at ${offset}`);
    const { exports, doubles, posePointer } = this.context;
    const code = typeof time === 'number' ? exports.kf_track_sample(handle, time, posePointer) : TrackErrorCode.NonFiniteSampleTime;
    if (code !== 0) throw new TrackError(code);
    copyOut(doubles.whole(), posePointer / BYTES_PER_DOUBLE, out, offset, POSE_DOUBLES);
    return out;
  }

  sampleCurve<T extends Float32Array | Float64Array>(t0: number, t1: number, count: number, out: T): T {
    const handle = this.live();
    if (!Number.isInteger(count) || count < 0 || count > this.context.curve.maxPoints) throw new RangeError(`sampleCurve: bad count ${count}`);
    if (out.length < 3 * count) throw new RangeError(`sampleCurve: out has room for ${Math.floor(out.length / 3)} of ${count} points`);
    if (typeof t0 !== 'number' || typeof t1 !== 'number') throw new TrackError(TrackErrorCode.NonFiniteSampleTime);
    const pointer = this.context.curve.ensure(count);
    const code = this.context.exports.kf_track_sample_curve(handle, t0, t1, count, pointer);
    if (code !== 0) throw new TrackError(code);
    copyOut(this.context.doubles.whole(), pointer / BYTES_PER_DOUBLE, out, 0, 3 * count);
    return out;
  }

  sampleMotion<T extends Pose>(time: number, side: MotionSide, out: T, offset = 0): T {
    const handle = this.live();
    if (!(offset >= 0 && offset + MOTION_DOUBLES <= out.length)) throw new RangeError(`sampleMotion: out has no room for 9 numbers at ${offset}`);
    const sideCode = MOTION_SIDES.indexOf(side);
    if (sideCode < 0) throw new RangeError(`sampleMotion: the side must be 'left' or 'right', not ${String(side)}`);
    // The pose scratch holds 16 doubles, room for the 9 of a motion: nothing else runs in between.
    const { exports, doubles, posePointer } = this.context;
    const code = typeof time === 'number' ? motionExports(exports).kf_track_sample_motion(handle, time, sideCode, posePointer) : TrackErrorCode.NonFiniteSampleTime;
    if (code === MOTION_UNKNOWN_SIDE) throw new RangeError(`sampleMotion: the core refused the side ${sideCode}`);
    if (code !== 0) throw new TrackError(code);
    copyOut(doubles.whole(), posePointer / BYTES_PER_DOUBLE, out, offset, MOTION_DOUBLES);
    return out;
  }

  dispose(): void {
    if (this.handle === 0) return;
    this.context.finalizer.unregister(this);
    this.context.exports.kf_track_destroy(this.handle);
    this.handle = 0;
  }

  /** The handle, or a throw once disposed (the WASM memory behind it may already hold another track). */
  private live(): number {
    if (this.handle === 0) throw new Error('CompiledTrack: used after dispose()');
    return this.handle;
  }
}
