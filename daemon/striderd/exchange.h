#pragma once
// What striderd's threads hand each other (docs/daemon.md "Buffers"), in pipeline order.
// Each struct travels through one TripleBuffer (one writer thread, one reader thread):
//   servo -> THOC  ThocJob     estimate and command of the releasing servo tick
//   servo -> MPC   MpcJob      estimate, command and THOC's gait state at the release tick
//   MPC   -> THOC  MpcResult   the plan, stamped with the tick it was released at
//   THOC  -> servo ThocResult  torques and THOC's gait state (stance trust for the estimator)
//   servo -> telemetry ServoSnapshot (the servo's tick: sensors, estimate, command sent; also
//                      through StateRing every dds.state_decimation ticks for strider/state)
#include <array>
#include <cstdint>

#include "control/controller/stage_types.h"
#include "control/gait/gait_scheduler.h"
#include "daemon/rt/spsc_ring.h"
#include "daemon/supervisor/supervisor.h"

namespace strider::daemon {

/// What the servo hands a rate group at its release.
struct StageJob {
  std::int64_t tick = -1;            ///< servo tick of the release
  bool reset = false;                ///< controller (re)start: the stage resets first
  controller::EstimatedState est;
  controller::MotionCommand cmd;
};

struct ThocJob : StageJob {};

struct MpcJob : StageJob {
  gait::GaitScheduler gait{gait::GaitSettings{}};  ///< THOC's gait as the servo saw it at the release
};

struct MpcResult {
  std::int64_t tick = -1;            ///< release tick of the job it answers
  controller::MpcPlan plan;
  double compute_us = 0.0;
};

struct ThocResult {
  std::int64_t tick = -1;            ///< release tick of the job it answers
  controller::TorqueCommand torque;
  gait::GaitScheduler gait{gait::GaitSettings{}};  ///< after this update
  double plan_age_ms = 0.0;          ///< age of the MPC plan it used, servo ticks x period
  std::int64_t plan_tick = -1;       ///< release tick of that plan (-1: none yet)
  std::uint8_t mpc_status = 0;       ///< that plan's MpcStatus (0 = ok)
  bool plan_valid = false;
  std::array<double, 8> f_mpc{};     ///< that plan's wrenches (for the log)
  std::array<double, 6> foothold_W{};
  double mpc_solve_us = 0.0;
};

/// The servo thread's state after its tick (for telemetry, logs and tests).
struct ServoSnapshot {
  std::int64_t tick = -1;
  double t_s = 0.0;
  SupervisorState state = SupervisorState::kInit;
  std::uint32_t active_faults = 0;
  controller::SensorFrame sensors;
  controller::EstimatedState est;
  controller::ActuatorCommand act;   ///< what was sent (after the supervisor's override)
  controller::MotionCommand cmd;
  std::array<bool, 2> stance{true, true};  ///< THOC's contact flags in use (both before THOC runs)
  bool feedback_complete = false;
};

/// servo -> telemetry: the snapshots for DDS strider/state, oldest first (0.25 s at 500 Hz;
/// when full the servo drops the sample and counts it).
using StateRing = SpscRing<ServoSnapshot, 128>;

}  // namespace strider::daemon
