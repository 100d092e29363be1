// The batch's per-lane math, written once for any lane type F (float: one track; F4: four tracks in SoA):
// blend the record's position control points, turn its rotation rows into a quaternion by the kernel, compose the
// matrix. A lane-access type L (lanes_scalar.h, lanes_simd.h) loads rows across lanes and stores poses.
#pragma once
#include "batch/baked_track.h"
#include "batch/poly_trig.h"

namespace kf {

template <class F>
struct Lane4 {
  F x, y, z, w;
};

// The cubic Bernstein weights (1-s)^3, 3s(1-s)^2, 3s^2(1-s), s^3 of s and u = 1 - s, each given accurately.
template <class F>
inline Lane4<F> bernsteinWeights(F s, F u) {
  const F s2 = s * s, u2 = u * u, su3 = 3.0f * (s * u);
  return {u2 * u, su3 * u, su3 * s, s2 * s};
}

// One position row's control points b0..b3 blended by the weights.
template <class F>
inline F blend(const Lane4<F>& b, const Lane4<F>& w) {
  return (b.x * w.x + b.y * w.y) + (b.z * w.z + b.w * w.w);
}

// three.js Quaternion.setFromEuler of the angles e0 + s de; the order lives only in the signs (common/euler.h's
// kEulerSigns, as quatFromEuler uses them), so the six orders are one code path.
template <class F>
inline Lane4<F> eulerQuat(const Lane4<F>& e0, const Lane4<F>& de, const Lane4<F>& signs, F s) {
  F s1, c1, s2, c2, s3, c3;
  sinCos(0.5f * (e0.x + s * de.x), s1, c1);
  sinCos(0.5f * (e0.y + s * de.y), s2, c2);
  sinCos(0.5f * (e0.z + s * de.z), s3, c3);
  const F c1c2 = c1 * c2, s1s2 = s1 * s2, s1c2 = s1 * c2, c1s2 = c1 * s2;
  return {s1c2 * c3 + signs.x * (c1s2 * s3), c1s2 * c3 + signs.y * (s1c2 * s3), c1c2 * s3 + signs.z * (s1s2 * c3),
          c1c2 * c3 + signs.w * (s1s2 * s3)};
}

// Slerp of a to b as cos(s theta) a + sin(s theta) c (see PoseRecord): the same curve as slerp.h's weights.
template <class F>
inline Lane4<F> slerpQuat(const Lane4<F>& a, const Lane4<F>& c, F theta, F s) {
  F sine, cosine;
  sinCos(s * theta, sine, cosine);
  return {cosine * a.x + sine * c.x, cosine * a.y + sine * c.y, cosine * a.z + sine * c.z, cosine * a.w + sine * c.w};
}

template <class F>
inline F dot4(const Lane4<F>& a, const Lane4<F>& b) {
  return (a.x * b.x + a.y * b.y) + (a.z * b.z + a.w * b.w);
}

// Squad (common/squad.h) from its two arcs: p = slerp(q0, q1, s), r = slerp(s0, s1, s) (an arc of up to pi: the
// wide sin/cos), then slerp(p, r, w) with
// w = 2s(1-s) <= 1/2, which lies on the arc from p to the midpoint m of p and r: with psi the angle p..m, half the
// outer angle (measured <= 0.78, see SquadSpan), q = cos(2w psi) p + sin(2w psi)/sin(psi) (m - (p.m) p), where
// m - (p.m) p = (r - (p.r) p) / |p + r| and sin(2w psi)/sin(psi) = 2w sinc(2w psi) / sinc(psi); psi =
// atan(|r - p| / |r + p|). Every polynomial stays within its range, no branch; |p + r|^2 is kept >= 1e-30 so
// that even p = -r would give a finite matrix.
template <class F>
inline Lane4<F> squadQuat(const Lane4<F>& q0, const Lane4<F>& c, const Lane4<F>& thetas, const Lane4<F>& s0,
                          const Lane4<F>& cInner, F s, F u) {
  const Lane4<F> p = slerpQuat(q0, c, thetas.x, s);
  F sineInner, cosineInner;
  sinCosWide(s * thetas.y, sineInner, cosineInner);
  const Lane4<F> r{cosineInner * s0.x + sineInner * cInner.x, cosineInner * s0.y + sineInner * cInner.y,
                   cosineInner * s0.z + sineInner * cInner.z, cosineInner * s0.w + sineInner * cInner.w};
  const Lane4<F> sum{p.x + r.x, p.y + r.y, p.z + r.z, p.w + r.w};
  const Lane4<F> difference{r.x - p.x, r.y - p.y, r.z - p.z, r.w - p.w};
  const F sum2 = laneMax(dot4(sum, sum), 1e-30f);
  const F psi = atanReduced(laneSqrt(dot4(difference, difference) / sum2));
  const F twiceW = 4.0f * (s * u);
  const F angle = twiceW * psi;
  F sine, cosine;
  sinCos(angle, sine, cosine);
  const F k = twiceW * sinOverX(angle) / (sinOverX(psi) * laneSqrt(sum2));
  const F pr = dot4(p, r);
  return {cosine * p.x + k * (r.x - pr * p.x), cosine * p.y + k * (r.y - pr * p.y), cosine * p.z + k * (r.z - pr * p.z),
          cosine * p.w + k * (r.w - pr * p.w)};
}

// Column-major 4x4 of rotation q and translation p, as quat.h's composePose, for a q whose length is within
// ~1e-6 of 1 (float keys, polynomial sin/cos): 4 - 2|q|^2 is 2/|q|^2 to first order, so the matrix is that of
// q normalized up to ~1e-12, for the price of a dot product and no division.
template <class F>
inline void composeLanes(const Lane4<F>& q, F px, F py, F pz, F* m) {
  const F k = 4.0f - 2.0f * (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  const F x2 = q.x * k, y2 = q.y * k, z2 = q.z * k;
  const F xx = q.x * x2, xy = q.x * y2, xz = q.x * z2;
  const F yy = q.y * y2, yz = q.y * z2, zz = q.z * z2;
  const F wx = q.w * x2, wy = q.w * y2, wz = q.w * z2;
  m[0] = 1.0f - (yy + zz), m[1] = xy + wz, m[2] = xz - wy, m[3] = 0.0f;
  m[4] = xy - wz, m[5] = 1.0f - (xx + zz), m[6] = yz + wx, m[7] = 0.0f;
  m[8] = xz + wy, m[9] = yz - wx, m[10] = 1.0f - (xx + yy), m[11] = 0.0f;
  m[12] = px, m[13] = py, m[14] = pz, m[15] = 1.0f;
}

// The position of each lane's record at s (u = 1 - s).
template <class L>
inline Lane4<typename L::F> positionAt(const PoseRecord* const* records, typename L::F s, typename L::F u) {
  const Lane4<typename L::F> w = bernsteinWeights(s, u);
  return {blend(L::row(records, kPositionX), w), blend(L::row(records, kPositionY), w),
          blend(L::row(records, kPositionZ), w), 0.0f};
}

// The pose of each lane's record at s (u = 1 - s) into m[16] (one F per matrix element).
template <class L, Kernel K>
inline void evaluatePose(const PoseRecord* const* records, typename L::F s, typename L::F u, typename L::F* m) {
  using F = typename L::F;
  Lane4<F> q;
  if constexpr (K == Kernel::Euler) {
    q = eulerQuat(L::row(records, kRotation0), L::row(records, kRotation1), L::row(records, kRotation2), s);
  } else if constexpr (K == Kernel::Slerp) {
    q = slerpQuat(L::row(records, kRotation0), L::row(records, kRotation1), L::first(records, kRotation2), s);
  } else if constexpr (K == Kernel::Squad) {
    q = squadQuat(L::row(records, kRotation0), L::row(records, kRotation1), L::row(records, kRotation2),
                  L::row(records, kRotation3), L::row(records, kRotation4), s, u);
  } else {
    q = L::row(records, kRotation0);
  }
  const Lane4<F> p = positionAt<L>(records, s, u);
  composeLanes(q, p.x, p.y, p.z, m);
}

}  // namespace kf
