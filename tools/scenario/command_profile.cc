#include "tools/scenario/command_profile.h"

#include <utility>

namespace strider::scenario {

const char* to_string(SegmentShape s) {
  switch (s) {
    case SegmentShape::kStep: return "step";
    case SegmentShape::kLinear: return "linear";
    case SegmentShape::kQuintic: return "quintic";
  }
  return "?";
}

CommandProfile::CommandProfile(std::vector<CommandPoint> points) : points_(std::move(points)) {}

namespace {
double blend(SegmentShape shape, double s) {
  switch (shape) {
    case SegmentShape::kStep: return s >= 1.0 ? 1.0 : 0.0;
    case SegmentShape::kLinear: return s;
    case SegmentShape::kQuintic: return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
  }
  return s;
}
}  // namespace

VelocityCommand CommandProfile::at(double t_s) const {
  if (points_.empty()) return {};
  if (t_s <= points_.front().t_s) return points_.front().value;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const CommandPoint& a = points_[i - 1];
    const CommandPoint& b = points_[i];
    if (t_s < b.t_s) {
      const double w = blend(b.shape, (t_s - a.t_s) / (b.t_s - a.t_s));
      return {a.value.vx_mps + w * (b.value.vx_mps - a.value.vx_mps),
              a.value.vy_mps + w * (b.value.vy_mps - a.value.vy_mps),
              a.value.wz_radps + w * (b.value.wz_radps - a.value.wz_radps)};
    }
  }
  return points_.back().value;
}

}  // namespace strider::scenario
