// The batch's polynomial sin/cos (wasm/src/batch/poly_trig.h) against Math.sin/cos over the whole range the batch
// uses them on (|x| <= pi/2 plus the margin), on both paths: the error bound its comment states.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { batchExports } from '../../web/core/batchExports';
import { WASM_FILES, type CoreVariant } from '../../web/core/index';
import { instantiateCore } from '../../web/core/wasmLoader';

const RANGE = Math.PI / 2 + 0.002;
const BOUND = 2.0e-7; // "<= 2.0e-7 evaluated in float"
const POINTS = 1 << 20;

async function exportsOf(variant: CoreVariant) {
  const { exports } = await instantiateCore(readFileSync(new URL(`../../public/wasm/${WASM_FILES[variant]}`, import.meta.url)));
  return batchExports(exports);
}

/** Polynomial sin and cos of `x` through kf_sincos on one path. */
function polySinCos(variant: Awaited<ReturnType<typeof exportsOf>>, x: Float32Array, simd: boolean) {
  const bytes = 4 * x.length;
  const [xp, sp, cp] = [variant.kf_alloc(bytes), variant.kf_alloc(bytes), variant.kf_alloc(bytes)];
  new Float32Array(variant.memory.buffer, xp, x.length).set(x);
  expect(variant.kf_sincos(xp, x.length, sp, cp, simd ? 1 : 0)).toBe(0);
  const sine = Float32Array.from(new Float32Array(variant.memory.buffer, sp, x.length));
  const cosine = Float32Array.from(new Float32Array(variant.memory.buffer, cp, x.length));
  [xp, sp, cp].forEach((p) => variant.kf_free(p));
  return { sine, cosine };
}

/** An even grid of 2^20 + 1 floats across the range, then 0. */
function grid(): Float32Array {
  const x = new Float32Array(POINTS + 2);
  for (let i = 0; i <= POINTS; i++) x[i] = Math.fround(-RANGE + (2 * RANGE * i) / POINTS);
  x[POINTS + 1] = 0;
  return x;
}

describe.each([
  { variant: 'scalar' as const, simd: false },
  { variant: 'simd' as const, simd: false },
  { variant: 'simd' as const, simd: true },
])('the polynomial sin/cos ($variant build, SIMD path: $simd)', ({ variant, simd }) => {
  it(`stays within ${BOUND} of Math.sin/cos on |x| <= pi/2 + 0.002, and is exact at 0`, async () => {
    const core = await exportsOf(variant);
    const x = grid();
    const { sine, cosine } = polySinCos(core, x, simd);
    let worstSin = 0;
    let worstCos = 0;
    for (let i = 0; i < x.length; i++) {
      worstSin = Math.max(worstSin, Math.abs(sine[i] - Math.sin(x[i])));
      worstCos = Math.max(worstCos, Math.abs(cosine[i] - Math.cos(x[i])));
    }
    console.log(`${variant}${simd ? ' SIMD' : ''}: worst |sin error| ${worstSin.toExponential(2)}, |cos error| ${worstCos.toExponential(2)}`);
    expect(worstSin).toBeLessThanOrEqual(BOUND);
    expect(worstCos).toBeLessThanOrEqual(BOUND);
    expect([sine[POINTS + 1], cosine[POINTS + 1]]).toEqual([0, 1]);
  });
});

it('the scalar build refuses the SIMD path with SimdUnavailable (104)', async () => {
  const core = await exportsOf('scalar');
  expect(core.kf_simd_available()).toBe(0);
  expect(core.kf_sincos(0, 0, 0, 0, 1)).toBe(104);
  expect(core.kf_sincos(0, -1, 0, 0, 0)).toBe(103);
  expect(core.kf_sincos(0, 4, 0, 0, 0)).toBe(103); // null arrays
  expect((await exportsOf('simd')).kf_simd_available()).toBe(1);
});
