// Shoemake's spherical quadrangle interpolation (squad) and the quaternion log and exp it is built from.
#pragma once
#include <cmath>

#include "common/quat.h"
#include "common/slerp.h"
#include "common/vec3.h"

namespace kf {

// log of a unit quaternion with w >= 0: half the rotation vector, |log q| <= pi/2. atan2(|v|, w) / |v| is
// accurate however small |v| is; only |v| = 0 needs its limit 1 / w.
inline Vec3 quatLog(Quat q) {
  const double sine = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  const double k = sine > 0 ? std::atan2(sine, q.w) / sine : 1 / q.w;
  return {k * q.x, k * q.y, k * q.z};
}

// exp of a pure quaternion v: the unit quaternion (sin|v| v/|v|, cos|v|).
inline Quat quatExp(Vec3 v) {
  const double angle = length(v);
  const double k = sinc(angle);
  return {k * v.x, k * v.y, k * v.z, std::cos(angle)};
}

// The inner quadrangle point of key q between its (hemisphere-chained) neighbours: with the logs
// Lp = log(q⁻¹ previous), Ln = log(q⁻¹ next) and the durations before (dp) and after (dn) the key,
// s = q exp(-(dn Lp + dp Ln) / (2 (dp + dn))). For even times this is Shoemake's q exp(-(Lp + Ln) / 4); the
// weights make the angular velocity per unit time continuous at the key, where it is 2 (Ln - Lp) / (dp + dn).
inline Quat squadInnerPoint(Quat previous, Quat q, Quat next, double dp, double dn) {
  const Quat inverse = conjugate(q);
  const Vec3 lp = quatLog(multiply(inverse, previous));
  const Vec3 ln = quatLog(multiply(inverse, next));
  const double k = -1 / (2 * (dp + dn));
  return multiply(q, quatExp((k * dn) * lp + (k * dp) * ln));
}

// A great arc from a, as slerp's batch form: q(h) = cos(h theta) a + sin(h theta) c with c the unit tangent at a
// towards the arc's other end. Unlike the quotient form it stays defined for any theta in [0, pi].
struct ArcSpan {
  Quat a, c;
  double theta;
};

// A unit quaternion perpendicular to a (4D): hint's part perpendicular to a, or, where hint is (nearly) along a, a
// fixed one ((-y, x, -w, z) . (x, y, z, w) = 0).
inline Quat perpendicularTo(Quat a, Quat hint) {
  const Quat d = hint - dot(a, hint) * a;
  const double size = length(d);
  return size > 1e-6 ? (1 / size) * d : Quat{-a.y, a.x, -a.w, a.z};
}

// The arc from a to b as given (the long way when a.b < 0). Where b is within rounding of a or of -a (|b - (a.b) a|
// below 1e-12) the tangent is perpendicularTo(a, hint): for b = a it is weighed out by sin(h theta) ~ 0, for b = -a
// every half circle reaches b and hint picks one.
inline ArcSpan makeArc(Quat a, Quat b, Quat hint) {
  const double theta = 2 * std::atan2(length(b - a), length(b + a));
  const Quat d = b - dot(a, b) * a;
  const double size = length(d);
  return {a, size > 1e-12 ? (1 / size) * d : perpendicularTo(a, hint), theta};
}

inline Quat arcAt(const ArcSpan& arc, double h) {
  return normalized(std::cos(h * arc.theta) * arc.a + std::sin(h * arc.theta) * arc.c);
}

// A segment's squad data: the keys' arc q0 -> q1 and the inner points' arc s0 -> s1, each as given (the keys are
// chained onto one hemisphere; the inner points are not flipped: measured over 200,000 adversarial key triples,
// 180-degree turns and uneven times among them, p and r below then stay within 1.55 rad, and a flip lets them
// reach pi). An inner arc between opposite points follows the keys' arc.
struct SquadSpan {
  ArcSpan keys, inner;
};

inline SquadSpan makeSquadSpan(Quat q0, Quat q1, Quat s0, Quat s1) {
  const ArcSpan keys = makeArc(q0, q1, Quat{0, 0, 0, 1});
  return {keys, makeArc(s0, s1, keys.c)};
}

// squad(q0, q1, s0, s1; h) = slerp(p, r, 2h(1 - h)) with p = slerp(q0, q1, h), r = slerp(s0, s1, h). The outer
// slerp takes p and r as they are: a sign check there could flip inside the segment. h may lie a little outside
// [0, 1] (the derivative's difference: the formula extends smoothly).
inline Quat squad(const SquadSpan& span, double h) {
  return arcAt(makeArc(arcAt(span.keys, h), arcAt(span.inner, h), span.keys.c), 2 * h * (1 - h));
}

}  // namespace kf
