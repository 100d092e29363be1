/** The .wasm file of each build of the core, as scripts/build-wasm.mjs names them (the build config reads it too). */
export const WASM_FILES: Readonly<Record<'simd' | 'scalar', string>> = {
  scalar: 'keyframe-core.wasm',
  simd: 'keyframe-core-simd.wasm',
};
