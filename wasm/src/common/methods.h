// The interpolation methods. Each enum's order is the wire code, the index in web/core/types.ts's lists.
#pragma once
#include <cstdint>

namespace kf {

enum class PositionMethod : int32_t { Linear, Hermite, Bezier, BSpline, BSplineInterpolating, Count };
enum class OrientationMethod : int32_t { None, Euler, Slerp, Squad, Count };
enum class TangentMode : int32_t { CatmullRom, ForwardAxis, NextDifference, SampleCodeAxis, Clamped, Tcb, Count };
// Three.js Euler orders: the letters name R's factors left to right (XYZ: R = Rx Ry Rz, so Z turns a vector first).
enum class EulerOrder : int32_t { XYZ, YXZ, ZXY, ZYX, YZX, XZY, Count };

// Timing of the motion along its path (README, "Timing"): the keys' own times, or one speed along the whole path;
// then an optional ease in / ease out over the whole animation or each segment.
enum class TimingMode : int32_t { Keys, ConstantSpeed, Count };
enum class Ease : int32_t { None, Sine, ConstantAcceleration, Count };
enum class EaseScope : int32_t { Whole, Segment, Count };

struct Timing {
  TimingMode mode;
  Ease ease;
  EaseScope scope;
};

struct Methods {
  PositionMethod position;
  OrientationMethod orientation;
  TangentMode tangents;
  EulerOrder eulerOrder;
  Timing timing;
};

}  // namespace kf
