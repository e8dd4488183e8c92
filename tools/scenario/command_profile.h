#pragma once
// Operator velocity command as a function of time, from a scenario's `command:` list.
// Velocities are in the heading frame (x forward, y left, yaw rate about world z).
#include <string>
#include <vector>

namespace strider::scenario {

/// How a segment moves from the previous point's value to this point's value.
///   step:    holds the previous value over the segment and jumps at its end (t_i)
///   linear:  straight line (the default)
///   quintic: 10 s^3 - 15 s^4 + 6 s^5 (zero velocity and acceleration at both ends)
enum class SegmentShape { kStep, kLinear, kQuintic };
const char* to_string(SegmentShape s);

struct VelocityCommand {
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double wz_radps = 0.0;
};

/// One point of the profile; the segment from the previous point ends here.
struct CommandPoint {
  double t_s = 0.0;
  VelocityCommand value;
  SegmentShape shape = SegmentShape::kLinear;
};

class CommandProfile {
 public:
  CommandProfile() = default;
  /// Points must start at t = 0 and be strictly increasing (checked by the loader).
  explicit CommandProfile(std::vector<CommandPoint> points);

  /// Command at time t (held at the last value after the last point). Allocation-free.
  VelocityCommand at(double t_s) const;
  const std::vector<CommandPoint>& points() const { return points_; }

 private:
  std::vector<CommandPoint> points_;
};

}  // namespace strider::scenario
