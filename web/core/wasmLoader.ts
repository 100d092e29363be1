// A small typed loader for keyframe-core.wasm: instantiates it with exactly the imports it declares,
// checks its ABI, and keeps a Float64Array view of its memory that survives memory growth.
import { WasmArrayView } from './WasmArrayView';

/** The exported C ABI of keyframe-core.wasm (wasm/README.md); pointers are byte offsets into `memory`. */
export interface CoreExports {
  readonly memory: WebAssembly.Memory;
  kf_abi_version(): number;
  kf_alloc(bytes: number): number;
  kf_free(pointer: number): void;
  kf_track_create(keys: number, keyCount: number, position: number, orientation: number, tangents: number, eulerOrder: number, timing: number, ease: number, easeScope: number): number;
  kf_last_error(): number;
  kf_last_error_key(): number;
  kf_track_destroy(track: number): void;
  kf_track_sample(track: number, time: number, out16: number): number;
  kf_track_sample_curve(track: number, t0: number, t1: number, count: number, out: number): number;
  kf_track_start_time(track: number): number;
  kf_track_end_time(track: number): number;
}

/** The ABI version this loader speaks (kAbiVersion in wasm/src/api.cpp). */
export const CORE_ABI_VERSION = 3;
/** kf::SampleError::NullOutput: what kf_track_sample and kf_track_sample_curve return for an output pointer of 0. */
export const SAMPLE_NULL_OUTPUT = 202;

const FUNCTIONS: readonly (keyof CoreExports)[] = [
  'kf_abi_version', 'kf_alloc', 'kf_free', 'kf_track_create', 'kf_last_error', 'kf_last_error_key',
  'kf_track_destroy', 'kf_track_sample', 'kf_track_sample_curve', 'kf_track_start_time', 'kf_track_end_time',
];

/**
 * Everything the loader can supply. The standalone build imports only the growth notice of
 * emscripten's sbrk; views notice a grown memory by themselves (WasmArrayView compares buffers).
 */
const AVAILABLE_IMPORTS: Record<string, Record<string, WebAssembly.ImportValue>> = {
  env: { emscripten_notify_memory_growth: () => {} },
};

/** A ready core module: its exports and its memory as doubles (`doubles.whole()[pointer / 8]`). */
export interface CoreInstance {
  readonly exports: CoreExports;
  readonly doubles: WasmArrayView<Float64Array>;
}

/** The import object for `module`: exactly what it declares; throws if it wants something unknown. */
export function importsFor(module: WebAssembly.Module): WebAssembly.Imports {
  const imports: Record<string, Record<string, WebAssembly.ImportValue>> = {};
  for (const { module: from, name } of WebAssembly.Module.imports(module)) {
    const value = AVAILABLE_IMPORTS[from]?.[name];
    if (value === undefined) throw new Error(`keyframe-core: the .wasm imports ${from}.${name}, which the loader does not provide`);
    (imports[from] ??= {})[name] = value;
  }
  return imports;
}

/** Throws unless `exports` has the whole ABI of this loader's version. */
function checkExports(exports: WebAssembly.Exports): CoreExports {
  const missing = FUNCTIONS.filter((name) => typeof exports[name] !== 'function');
  if (!(exports.memory instanceof WebAssembly.Memory)) missing.push('memory');
  if (missing.length > 0) throw new Error(`keyframe-core: the .wasm lacks ${missing.join(', ')}`);
  const core = exports as unknown as CoreExports;
  const version = core.kf_abi_version();
  if (version !== CORE_ABI_VERSION) throw new Error(`keyframe-core: ABI version ${version}, expected ${CORE_ABI_VERSION}; rebuild the .wasm`);
  return core;
}

/** Instantiates keyframe-core from its bytes or compiled module and runs its static constructors. */
export async function instantiateCore(source: BufferSource | WebAssembly.Module): Promise<CoreInstance> {
  const module = source instanceof WebAssembly.Module ? source : await WebAssembly.compile(source);
  const instance = await WebAssembly.instantiate(module, importsFor(module));
  const initialize = instance.exports._initialize;
  if (typeof initialize === 'function') initialize(); // the reactor's constructors (STANDALONE_WASM --no-entry)
  const exports = checkExports(instance.exports);
  return { exports, doubles: new WasmArrayView(exports.memory, Float64Array) };
}
