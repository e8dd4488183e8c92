#include "control/controller/servo_stage.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "control/controller/chamber_pressure_prediction.h"

namespace strider::controller {

ServoStage::ServoStage(const robot::RobotConfig& robot, const ControllerSettings& settings, int command_delay_ticks)
    : settings_(settings),
      command_delay_ticks_(command_delay_ticks),
      supply_(robot.actuators, settings.supply_pressure) {
  if (command_delay_ticks != 0 && command_delay_ticks != 1)
    throw std::invalid_argument("ServoStage: command_delay_ticks must be 0 or 1, got " +
                                std::to_string(command_delay_ticks));
  actuators_.reserve(kNumJoints);
  servo_.reserve(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) {
    actuators_.push_back(robot.actuators[j]);
    servo_.emplace_back(robot.actuators[j], robot.servo_law[j]);
    extrapolate_velocity_[j] = robot.servo_law[j].extrapolate_velocity;
    stance_friction_compensation_[j] = robot.servo_law[j].friction_compensation;
  }
}

void ServoStage::reset() {
  for (auto& s : servo_) s.reset();
  supply_.reset();
  out_ = ActuatorCommand{};
  spool_before_.setZero();
  have_prev_ = false;
}

const ActuatorCommand& ServoStage::update(const TorqueCommand& torque, const SensorFrame& s,
                                          const EstimatedState& est, double dt_s) {
  out_.t_s = s.t_s;
  // The valves ran on the command of two ticks back over the period just ended with the bus's
  // one-period hold (out_ is the last tick's, acting from now on), on out_ without it.
  const double p_s = supply_.update(s, command_delay_ticks_ == 1 ? spool_before_ : out_.spool, dt_s);
  spool_before_ = out_.spool;
  for (int j = 0; j < kNumJoints; ++j) {
    const double tau = torque.valid ? torque.tau_Nm[j] : 0.0;
    // With a one-period bus delay the new spool acts from the next sample on: close the loop on
    // the state predicted there. Pressures: the spool of the previous tick (out_, in effect until
    // then) over the period; velocity: the last difference once more; angle: the velocity.
    hydraulics::ServoInput in{tau, s.q_rad[j], s.qd_rad_s[j], s.p_A_Pa[j], s.p_B_Pa[j]};
    if (command_delay_ticks_ == 1) {
      const ChamberPressures p = predict_chamber_pressures_at_supply(actuators_[j], p_s, in.p_A_Pa, in.p_B_Pa,
                                                                     out_.spool[j], in.q_rad, in.qd_rad_s, dt_s);
      in.p_A_Pa = p.p_A_Pa;
      in.p_B_Pa = p.p_B_Pa;
      in.q_rad += in.qd_rad_s * dt_s;
      if (have_prev_ && extrapolate_velocity_[j]) in.qd_rad_s += s.qd_rad_s[j] - qd_prev_rad_s_[j];
    }
    in.qd_flow_rad_s = in.qd_rad_s;
    // Seal friction: a swing leg's torques are of the friction's size (controller_settings.h).
    const bool swinging = torque.valid && !torque.stance[j / kJointsPerLeg];
    // The valve opens (partly) for the reference motion: a swing joint's by swing_flow_reference,
    // a stance joint's by stance_flow_reference (the foot at rest under the planned base motion).
    if (torque.valid && torque.qd_ref_valid[j / kJointsPerLeg]) {
      const double share = swinging ? settings_.swing_flow_reference : settings_.stance_flow_reference;
      in.qd_flow_rad_s = (1.0 - share) * in.qd_rad_s + share * torque.qd_ref_rad_s[j];
    }
    servo_[j].set_friction_compensation(swinging ? settings_.swing_friction_compensation
                                                 : stance_friction_compensation_[j]);
    servo_[j].set_supply_pressure(p_s);
    const hydraulics::ServoOutput o = servo_[j].update(in, dt_s);
    out_.spool[j] = o.spool;
    out_.tau_des_Nm[j] = tau;
    if (o.status == hydraulics::ServoStatus::kSaturated) ++saturated_;
  }
  qd_prev_rad_s_ = s.qd_rad_s;
  have_prev_ = true;
  // Foot level in swing: foot pitch in W ~ base pitch + hip pitch + knee + ankle (sagittal chain).
  const AnkleMotorSettings& a = settings_.ankle;
  for (int f = 0; f < kNumFeet; ++f) {
    if (torque.stance[f]) {
      // Limp in stance (no pitch moment, the strip foot follows the ground), with
      // optional damping against toe-heel rocking.
      out_.ankle_tau_Nm[f] = std::clamp(-a.stance_damping_Nm_s_per_rad * s.ankle_qd_rad_s[f], -a.max_torque_Nm,
                                        a.max_torque_Nm);
      continue;
    }
    const double pitch_W = est.base.rpy_rad.y() + s.q_rad[4 * f + 2] + s.q_rad[4 * f + 3] + s.ankle_q_rad[f];
    // Damping on the same chain's rate (the foot's pitch rate in W), not on the ankle's own rate:
    // that one is what keeps the foot level while the shank swings (about -10 rad/s in a fast
    // step), and damping it tilted the swing foot by kd / kp times the shank rate (~0.25 rad).
    const double pitch_rate_W =
        est.base.w_WB_B.y() + s.qd_rad_s[4 * f + 2] + s.qd_rad_s[4 * f + 3] + s.ankle_qd_rad_s[f];
    const double tau = -a.kp_Nm_per_rad * pitch_W - a.kd_Nm_s_per_rad * pitch_rate_W;
    out_.ankle_tau_Nm[f] = std::clamp(tau, -a.max_torque_Nm, a.max_torque_Nm);
  }
  return out_;
}

}  // namespace strider::controller
