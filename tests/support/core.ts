// The WASM core as the unit tests load it: both builds, and the tolerance the core is held to.
import { loadCore, type CoreVariant, type WasmCore } from '../../web/core/index';

/** Both builds of the core, in this order everywhere (a test's `cores[i]` is `CORE_VARIANTS[i]`). */
export const CORE_VARIANTS: readonly CoreVariant[] = ['scalar', 'simd'];

/** The core's tolerance: worst error relative to the scene's scale. */
export const TOLERANCE = 1e-5;

/** Both builds, loaded, in CORE_VARIANTS order. */
export function loadBothCores(): Promise<WasmCore[]> {
  return Promise.all(CORE_VARIANTS.map((variant) => loadCore({ variant })));
}
