#pragma once
// The THOC (500 Hz) and MPC (100 Hz) rate groups: released by the servo thread's tick count
// (ReleaseSignal), each runs its controller stage on the job of its release and publishes
// the result with the release tick. Lockstep: THOC waits for the MPC result released
// before its own tick (so the plan it uses does not depend on thread timing); real time:
// THOC takes the latest plan, whatever its age, and reports the age. Real-time safe after
// construction.
#include <atomic>
#include <cstdint>

#include "control/controller/controller_settings.h"
#include "control/controller/planner_stage.h"
#include "control/controller/wbc_stage.h"
#include "daemon/rt/release_signal.h"
#include "daemon/rt/triple_buffer.h"
#include "daemon/striderd/exchange.h"
#include "daemon/striderd/thread_stats.h"

namespace strider::daemon {

struct RateLoopTiming {
  double period_s = 0.001;   ///< servo period
  int thoc_divider = 2;
  int mpc_divider = 10;
  bool lockstep = false;
  double lockstep_wait_s = 2.0;  ///< bound of a lockstep wait (then go on with what is there)
  // Test hooks (striderd.yaml test_hooks): from this daemon time on (>= 0) every solve is
  // reported failed and the last good result is republished, as the solvers do on a failure.
  double inject_mpc_failure_from_s = -1.0;
  double inject_thoc_failure_from_s = -1.0;
};

class ThocLoop {
 public:
  struct Links {
    TripleBuffer<ThocJob>& job;
    TripleBuffer<MpcResult>& plan;
    TripleBuffer<ThocResult>& result;
    ReleaseSignal& release;
    CompletionCounter& done;
    CompletionCounter& mpc_done;
    ThreadStats& stats;
    LatencyHistogram& plan_age_us;   ///< age of the plan THOC used, microseconds
    const std::atomic<bool>& stop;
  };
  ThocLoop(const model::Model& model, const controller::ControllerSettings& cs, const RateLoopTiming& timing, Links links);
  void run();

 private:
  /// One release; publishes a ThocResult unless no plan arrived since the reset.
  void step(const ThocJob& job);

  controller::WbcStage wbc_;
  RateLoopTiming timing_;
  Links links_;
  std::int64_t reset_tick_ = -1;
  controller::MpcPlan plan_;           ///< the plan in use
  std::int64_t plan_tick_ = -1;        ///< its release tick (-1: none since the reset)
  controller::TorqueCommand last_good_;  ///< test hook: what a failed solve keeps
};

class MpcLoop {
 public:
  struct Links {
    TripleBuffer<MpcJob>& job;
    TripleBuffer<MpcResult>& result;
    ReleaseSignal& release;
    CompletionCounter& done;
    ThreadStats& stats;
    const std::atomic<bool>& stop;
  };
  MpcLoop(const model::Model& model, const controller::ControllerSettings& cs, const RateLoopTiming& timing, Links links);
  void run();

 private:
  controller::PlannerStage planner_;
  RateLoopTiming timing_;
  Links links_;
  controller::MpcPlan last_good_;      ///< test hook: what a failed solve keeps
};

}  // namespace strider::daemon
