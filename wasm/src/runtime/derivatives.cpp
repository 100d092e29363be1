#include "runtime/derivatives.h"

#include <cmath>

#include "runtime/segment_search.h"

namespace kf {
namespace {

// The segment whose motion is under t for a derivative, and the local s there; null where the pose is held.
// At a key's own time `side` picks the segment after it (Right) or before it (Left), as the reference does.
struct Place {
  const Segment* segment;
  double s;
};

Place locateForDerivative(const Track& track, double t, Side side) {
  const int32_t last = track.keyCount - 1;
  const double* times = track.times;
  if (last == 0 || t < times[0] || t > times[last]) return {nullptr, 0};
  if (side == Side::Right && t == times[last]) return {nullptr, 0};
  if (side == Side::Left && t == times[0]) return {nullptr, 0};
  if (t == times[last]) return {&track.segments[last - 1], 1};
  const int32_t i = segmentIndex(track, t);
  if (side == Side::Left && t == times[i]) return {&track.segments[i - 1], 1};
  const Segment& segment = track.segments[i];
  return {&segment, (t - times[i]) / segment.duration};
}

// d/ds and d²/ds² of c0 + c1 s + c2 s² + c3 s³.
Vec3 firstDerivative(const Cubic& p, double s) { return p.c[1] + s * (2 * p.c[2] + s * (3 * p.c[3])); }
Vec3 secondDerivative(const Cubic& p, double s) { return 2 * p.c[2] + s * (6 * p.c[3]); }

// slerp(a, b, s) = (b a⁻¹)^s a turns at a constant rate about the axis of b a⁻¹: ω = axis · 2θ / d.
// |vector part of b a⁻¹| = sin θ, so axis · 2θ = vector · 2 / sinc θ, which stays exact as θ → 0.
Vec3 slerpAngularVelocity(const SlerpSpan& span, double duration) {
  const Quat relative = multiply(span.b, conjugate(span.a));
  const double k = 2 * span.invSincTheta / duration;
  return {k * relative.x, k * relative.y, k * relative.z};
}

// Squad's ω by a central difference in h of the segment's own formula (which extends smoothly past its ends, so
// a key's one-sided ω is its segment's): the turn from q(h - δ) to q(h + δ) over 2δ d. Its error is about
// δ²/6 |q'''| (~1e-11 of ω for δ = 1e-5) plus rounding, ~1e-16 / (2δ d) = 5e-12 / d rad/s: far below the
// continuity marks' 1e-6 (web/core/continuity.ts) and the plots' resolution.
constexpr double kSquadStep = 1e-5;

Vec3 squadAngularVelocity(const SquadSpan& span, double h, double duration) {
  Quat turn = multiply(squad(span, h + kSquadStep), conjugate(squad(span, h - kSquadStep)));
  if (turn.w < 0) turn = -1.0 * turn;  // a small turn: the ends' signs are the same curve's
  return (2 / (2 * kSquadStep * duration)) * quatLog(turn);
}

double component(Vec3 v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

Vec3 unitAxis(int axis) { return {axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0}; }

// v turned by `angle` about the coordinate axis `axis` (0 X, 1 Y, 2 Z), right-handed.
Vec3 rotateAbout(int axis, double angle, Vec3 v) {
  const double c = std::cos(angle), s = std::sin(angle);
  switch (axis) {
    case 0: return {v.x, c * v.y - s * v.z, s * v.y + c * v.z};
    case 1: return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
    default: return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
  }
}

// Each three.js order's axes A, B, C with R = R_A R_B R_C (XYZ: Rx Ry Rz), in EulerOrder's order.
constexpr int kOrderAxes[int32_t(EulerOrder::Count)][3] = {{0, 1, 2}, {1, 0, 2}, {2, 0, 1}, {2, 1, 0}, {1, 2, 0}, {0, 2, 1}};

// R = R_A(e_A) R_B(e_B) R_C(e_C) with e linear in time: ω = ė_A A + ė_B R_A B + ė_C R_A R_B C.
Vec3 eulerAngularVelocity(const EulerSpan& span, EulerOrder order, double s, double duration) {
  const int* axes = kOrderAxes[int32_t(order)];
  const Vec3 e = (1 - s) * span.a + s * span.b;
  const Vec3 rate = (1 / duration) * (span.b - span.a);
  const int a = axes[0], b = axes[1], c = axes[2];
  const Vec3 axisB = rotateAbout(a, component(e, a), unitAxis(b));
  const Vec3 axisC = rotateAbout(a, component(e, a), rotateAbout(b, component(e, b), unitAxis(c)));
  return component(rate, a) * unitAxis(a) + component(rate, b) * axisB + component(rate, c) * axisC;
}

Vec3 angularVelocity(const Segment& segment, Methods methods, double s) {
  switch (methods.orientation) {
    case OrientationMethod::Slerp: return slerpAngularVelocity(segment.rotation.slerp, segment.duration);
    case OrientationMethod::Squad: return squadAngularVelocity(segment.rotation.squad, s, segment.duration);
    case OrientationMethod::Euler:
      return eulerAngularVelocity(segment.rotation.euler, methods.eulerOrder, s, segment.duration);
    case OrientationMethod::None:
    case OrientationMethod::Count: break;  // a step: no turning inside a segment
  }
  return {0, 0, 0};
}

void write(Vec3 v, double* out) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

}  // namespace

Error sampleMotion(const Track& track, double t, Side side, double* out) {
  if (!std::isfinite(t)) return Error::NonFiniteSampleTime;
  const WarpedTime warped = track.warp ? warpTime(*track.warp, t) : WarpedTime{t, 1, 0};
  const Place place = locateForDerivative(track, warped.curveTime, side);
  if (place.segment == nullptr) {
    for (int32_t k = 0; k < kMotionDoubles; ++k) out[k] = 0;
    return Error::None;
  }
  const Segment& segment = *place.segment;
  const double d = segment.duration;  // the cubic is in s = (t - t_i) / d: ds/dt = 1 / d
  Vec3 velocity = (1 / d) * firstDerivative(segment.position, place.s);
  Vec3 acceleration = (1 / (d * d)) * secondDerivative(segment.position, place.s);
  Vec3 omega = angularVelocity(segment, track.methods, place.s);
  if (track.warp != nullptr) {  // the chain rule through t' = warp(t): v = p' w1, a = p'' w1² + p' w2, ω = ω' w1
    double w1 = 0, w2 = 0;
    warpRates(*track.warp, warped, velocity, acceleration, &w1, &w2);
    acceleration = (w1 * w1) * acceleration + w2 * velocity;
    velocity = w1 * velocity;
    omega = w1 * omega;
  }
  write(velocity, out);
  write(acceleration, out + 3);
  write(omega, out + 6);
  return Error::None;
}

}  // namespace kf
