// Each position method's geometry per segment, turned into the segment's cubic by its basis matrix.
#include "offline/compile_steps.h"

namespace kf {
namespace {

void linear(const RawKey* keys, int32_t n, Segment* segments) {
  for (int32_t i = 0; i < n - 1; ++i) {
    const Vec3 geometry[4] = {keys[i].position, keys[i + 1].position, {0, 0, 0}, {0, 0, 0}};
    segments[i].position = applyBasis(kBernstein[1], geometry);
  }
}

// Segment i leaves key i along its outgoing tangent and arrives at key i + 1 along that key's incoming one.
void hermite(const RawKey* keys, int32_t n, const Vec3* outgoing, const Vec3* incoming, bool perSegment,
             Segment* segments) {
  for (int32_t i = 0; i < n - 1; ++i) {
    // Tangents per unit time take the duration into s; the sample code's are per unit s already.
    const double d = perSegment ? 1.0 : keys[i + 1].time - keys[i].time;
    const Vec3 geometry[4] = {keys[i].position, keys[i + 1].position, d * outgoing[i], d * incoming[i + 1]};
    segments[i].position = applyBasis(kHermite, geometry);
  }
}

// Keys 3g .. min(3g+3, n-1) form group g, one Bezier curve of degree 1..3 in the group's own u.
void bezier(const RawKey* keys, int32_t n, Segment* segments) {
  for (int32_t i = 0; i < n - 1; ++i) {
    const int32_t a = i - i % 3;
    const int32_t b = a + 3 < n - 1 ? a + 3 : n - 1;
    Vec3 geometry[4] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for (int32_t k = a; k <= b; ++k) geometry[k - a] = keys[k].position;
    const Cubic inU = applyBasis(kBernstein[b - a], geometry);
    const double span = keys[b].time - keys[a].time;
    const double u0 = (keys[i].time - keys[a].time) / span;
    const double du = (keys[i + 1].time - keys[i].time) / span;
    segments[i].position = reparametrize(inU, u0, du);
  }
}

// controls[i .. i+3] = P_{i-1} .. P_{i+2}, the four points segment i blends.
void bspline(const Vec3* controls, int32_t n, Segment* segments) {
  for (int32_t i = 0; i < n - 1; ++i) segments[i].position = applyBasis(kBSpline, controls + i);
}

}  // namespace

void buildPositionCubics(const RawKey* keys, const Quat* rotations, int32_t keyCount, Methods methods,
                         PositionScratch scratch, Segment* segments) {
  const int32_t n = keyCount;
  if (n < 2) return;
  switch (methods.position) {
    case PositionMethod::Hermite:
      hermiteTangents(keys, rotations, n, methods.tangents, scratch.points, scratch.incoming);
      hermite(keys, n, scratch.points, scratch.incoming, tangentsPerSegmentParameter(methods.tangents), segments);
      break;
    case PositionMethod::Bezier: bezier(keys, n, segments); break;
    case PositionMethod::BSpline:
    case PositionMethod::BSplineInterpolating:
      bsplineControlPoints(keys, n, methods.position == PositionMethod::BSplineInterpolating, scratch.points,
                           scratch.values);
      bspline(scratch.points, n, segments);
      break;
    case PositionMethod::Linear:
    case PositionMethod::Count: linear(keys, n, segments); break;
  }
}

}  // namespace kf
