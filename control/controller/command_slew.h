#pragma once
// The walking command the planner tracks: the operator's heading-frame velocity (vx along the
// heading, vy across it), reached at no more than the acceleration the planned contact forces can
// give (an addition to section 4's integration of the command). An operator's stick, the
// supervisor's stand and its deadman all step the command. Taken straight into the MPC's
// reference (eq. 16b) and eq. 17's velocity error, a stop stepped from 2.5 m/s wound the
// foothold's velocity-error integral up over a deceleration the robot could not make, and the
// robot walked backward out of the stop and fell (docs/controller.md "Command steps").
// Real-time safe.
#include <Eigen/Core>

namespace strider::controller {

struct CommandSlewSettings {
  /// Largest rate of change of the tracked command, m/s^2 per heading-frame axis, >= 0;
  /// 0 on an axis: that axis follows the command at once (no limit).
  Eigen::Vector2d max_accel_H_mps2 = Eigen::Vector2d::Zero();
};

class CommandSlew {
 public:
  /// Moves the tracked velocity toward v_cmd_H (m/s, heading frame x-y) by at most
  /// max_accel_H_mps2 dt_s per axis; a command within that reach is taken exactly.
  void update(const CommandSlewSettings& s, const Eigen::Vector2d& v_cmd_H_mps, double dt_s);
  /// Tracks v_H_mps from here (m/s, heading frame): the estimate at a re-anchor, 0 standing.
  void reset(const Eigen::Vector2d& v_H_mps = Eigen::Vector2d::Zero()) { v_H_mps_ = v_H_mps; }
  /// The tracked velocity, m/s, heading frame.
  const Eigen::Vector2d& v_H_mps() const { return v_H_mps_; }

 private:
  Eigen::Vector2d v_H_mps_ = Eigen::Vector2d::Zero();
};

}  // namespace strider::controller
