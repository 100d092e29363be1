// The interpolation methods. Each enum's order is the wire code, the index in web/core/types.ts's lists.
#pragma once
#include <cstdint>

namespace kf {

enum class PositionMethod : int32_t { Linear, Hermite, Bezier, BSpline, BSplineInterpolating, Count };
enum class OrientationMethod : int32_t { None, Euler, Slerp, Squad, Count };
enum class TangentMode : int32_t { CatmullRom, ForwardAxis, NextDifference, SampleCodeAxis, Clamped, Tcb, Count };
// Three.js Euler orders: the letters name R's factors left to right (XYZ: R = Rx Ry Rz, so Z turns a vector first).
enum class EulerOrder : int32_t { XYZ, YXZ, ZXY, ZYX, YZX, XZY, Count };

struct Methods {
  PositionMethod position;
  OrientationMethod orientation;
  TangentMode tangents;
  EulerOrder eulerOrder;
};

}  // namespace kf
