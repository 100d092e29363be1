#include "offline/validate.h"

#include <cmath>

#include "common/limits.h"

namespace kf {
namespace {

bool isCode(int32_t code, int32_t count) { return code >= 0 && code < count; }

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool finite(Quat q) { return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w); }

bool withinCoordinateLimit(Vec3 v) {
  return std::fabs(v.x) <= kLargestCoordinate && std::fabs(v.y) <= kLargestCoordinate && std::fabs(v.z) <= kLargestCoordinate;
}

bool withinUnit(Vec3 v) { return std::fabs(v.x) <= 1 && std::fabs(v.y) <= 1 && std::fabs(v.z) <= 1; }

bool isZero(Quat q) { return q.x == 0 && q.y == 0 && q.z == 0 && q.w == 0; }

}  // namespace

Refusal decodeMethods(MethodCodes codes, Methods* methods) {
  if (!isCode(codes.position, int32_t(PositionMethod::Count))) return {Error::UnknownPositionMethod, -1};
  if (!isCode(codes.orientation, int32_t(OrientationMethod::Count))) return {Error::UnknownOrientationMethod, -1};
  if (!isCode(codes.tangents, int32_t(TangentMode::Count))) return {Error::UnknownTangentMode, -1};
  if (!isCode(codes.eulerOrder, int32_t(EulerOrder::Count))) return {Error::UnknownEulerOrder, -1};
  if (!isCode(codes.timing, int32_t(TimingMode::Count))) return {Error::UnknownTiming, -1};
  if (!isCode(codes.ease, int32_t(Ease::Count))) return {Error::UnknownEase, -1};
  if (!isCode(codes.easeScope, int32_t(EaseScope::Count))) return {Error::UnknownEaseScope, -1};
  *methods = {PositionMethod(codes.position), OrientationMethod(codes.orientation), TangentMode(codes.tangents),
              EulerOrder(codes.eulerOrder), {TimingMode(codes.timing), Ease(codes.ease), EaseScope(codes.easeScope)}};
  return kAccepted;
}

Refusal validateKeys(const RawKey* keys, int32_t keyCount) {
  if (keys == nullptr || keyCount <= 0) return {Error::NoKeys, -1};
  for (int32_t i = 0; i < keyCount; ++i) {
    const RawKey& key = keys[i];
    if (!std::isfinite(key.time)) return {Error::NonFiniteTime, i};
    if (std::fabs(key.time) > kLargestKeyTime) return {Error::TimeOutOfRange, i};
    if (!finite(key.position)) return {Error::NonFinitePosition, i};
    if (!withinCoordinateLimit(key.position)) return {Error::PositionOutOfRange, i};
    if (!finite(key.rotation)) return {Error::NonFiniteRotation, i};
    if (isZero(key.rotation)) return {Error::ZeroRotation, i};
    if (!finite(key.tcb)) return {Error::NonFiniteTcb, i};
    if (!withinUnit(key.tcb)) return {Error::TcbOutOfRange, i};
    if (i > 0 && !(key.time > keys[i - 1].time)) return {Error::TimesNotIncreasing, i};
    if (i > 0 && !(key.time - keys[i - 1].time >= kSmallestStoredGap)) return {Error::KeysTooClose, i};
  }
  return kAccepted;
}

}  // namespace kf
