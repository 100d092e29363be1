// The loader: both .wasm variants load, are the ones built from wasm/src, and import only what it supplies.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { loadCore, simdSupported, WASM_FILES, type CoreVariant } from '../../web/core/index';
import { CORE_ABI_VERSION, importsFor } from '../../web/core/wasmLoader';
import { CORE_VARIANTS } from '../support/core';
import { importBuildScript } from './globalSetup';

const wasmBytes = (variant: CoreVariant) => readFileSync(new URL(`../../public/wasm/${WASM_FILES[variant]}`, import.meta.url));

describe('the WASM core loader', () => {
  it('tests the build of the current wasm/src (nothing left to rebuild after the global setup)', async () => {
    const { buildWasm } = await importBuildScript();
    expect(buildWasm({ log: () => {} })).toEqual([]);
  });

  it.each(CORE_VARIANTS)('loads the %s variant when asked', async (variant) => {
    const core = await loadCore({ variant });
    expect(core.variant).toBe(variant);
    expect(core.sample({ keys: [{ time: 0, position: [1, 2, 3], rotation: [0, 0, 0, 1] }], position: 'linear', orientation: 'slerp' }, 0))
      .toEqual(new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]));
  });

  it('picks SIMD by itself when the engine has it (Node has)', async () => {
    expect(simdSupported()).toBe(true);
    expect((await loadCore()).variant).toBe('simd');
  });

  it.each(CORE_VARIANTS)('the %s module imports only what the loader provides, and the expected ABI', async (variant) => {
    const module = new WebAssembly.Module(wasmBytes(variant));
    const imports = WebAssembly.Module.imports(module).map((i) => `${i.module}.${i.name}`);
    console.log(`${WASM_FILES[variant]} imports: ${imports.join(', ') || 'nothing'}`);
    expect(imports.every((i) => i === 'env.emscripten_notify_memory_growth')).toBe(true);
    expect(() => importsFor(module)).not.toThrow();
    const exports = WebAssembly.Module.exports(module).map((e) => e.name);
    expect(exports).toEqual(expect.arrayContaining(['memory', 'kf_abi_version', 'kf_track_create', 'kf_track_sample', 'kf_track_sample_curve']));
    expect(exports).toEqual(expect.arrayContaining(['kf_track_sample_motion', 'kf_batch_create', 'kf_batch_sample', 'kf_batch_sample_curve', 'kf_sincos']));
    const instance = new WebAssembly.Instance(module, importsFor(module));
    expect((instance.exports.kf_abi_version as () => number)()).toBe(CORE_ABI_VERSION);
  });

  it('reads the .wasm from a folder given explicitly', async () => {
    const core = await loadCore({ variant: 'scalar', wasmBase: 'public/wasm/' });
    expect(core.variant).toBe('scalar');
    await expect(loadCore({ variant: 'scalar', wasmBase: 'no/such/folder/' })).rejects.toThrow();
  });
});
