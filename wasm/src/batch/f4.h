// Four floats in one WASM SIMD128 register: the lane type of the batch's SIMD path (KF_SIMD builds only).
// Plain operators so the lane math (lane_kernels.h, poly_trig.h) is one template for float and F4.
#pragma once
#if KF_SIMD
#include <wasm_simd128.h>

namespace kf {

struct F4 {
  v128_t v;
  F4() = default;
  F4(float k) : v(wasm_f32x4_splat(k)) {}  // implicit: constants mix into lane arithmetic as in scalar code
  explicit F4(v128_t x) : v(x) {}
};

inline F4 operator+(F4 a, F4 b) { return F4(wasm_f32x4_add(a.v, b.v)); }
inline F4 operator-(F4 a, F4 b) { return F4(wasm_f32x4_sub(a.v, b.v)); }
inline F4 operator*(F4 a, F4 b) { return F4(wasm_f32x4_mul(a.v, b.v)); }
inline F4 operator/(F4 a, F4 b) { return F4(wasm_f32x4_div(a.v, b.v)); }
inline F4 laneSqrt(F4 a) { return F4(wasm_f32x4_sqrt(a.v)); }
// x where x > floor, else floor, as the scalar laneMax (pmax(a, b) is a < b ? b : a, NaN giving a).
inline F4 laneMax(F4 x, float floor) { return F4(wasm_f32x4_pmax(wasm_f32x4_splat(floor), x.v)); }
// 1 in the lanes where x > edge, else 0 (a mask ANDed with 1.0f's bits).
inline F4 above(F4 x, float edge) { return F4(wasm_v128_and(wasm_f32x4_gt(x.v, wasm_f32x4_splat(edge)), wasm_f32x4_splat(1.0f))); }

// Rows a..d become columns (a[k], b[k], c[k], d[k]) -> row k: 8 shuffles, which engines map to unpack/movlhps.
inline void transpose(v128_t& a, v128_t& b, v128_t& c, v128_t& d) {
  const v128_t ab01 = wasm_i32x4_shuffle(a, b, 0, 4, 1, 5), ab23 = wasm_i32x4_shuffle(a, b, 2, 6, 3, 7);
  const v128_t cd01 = wasm_i32x4_shuffle(c, d, 0, 4, 1, 5), cd23 = wasm_i32x4_shuffle(c, d, 2, 6, 3, 7);
  a = wasm_i32x4_shuffle(ab01, cd01, 0, 1, 4, 5);
  b = wasm_i32x4_shuffle(ab01, cd01, 2, 3, 6, 7);
  c = wasm_i32x4_shuffle(ab23, cd23, 0, 1, 4, 5);
  d = wasm_i32x4_shuffle(ab23, cd23, 2, 3, 6, 7);
}

}  // namespace kf
#endif
