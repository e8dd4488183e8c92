#include "daemon/striderd/rate_loops.h"

#include <cmath>

#include "daemon/rt/monotonic_clock.h"
#include "daemon/rt/thread_scheduling.h"

namespace strider::daemon {
namespace {

constexpr std::int64_t kWaitSliceNs = 100'000'000;  // release waits wake up to look at `stop`

// Wait for the next release; records latency (release -> wake) and overruns (skipped releases).
template <class Links>
bool next_release(Links& l, std::int64_t& last_tick, int divider, std::int64_t& woke_ns) {
  std::int64_t tick = 0;
  while (!l.release.wait(last_tick, tick, kWaitSliceNs)) {
    if (l.release.stopped() || l.stop.load(std::memory_order_relaxed)) return false;
  }
  woke_ns = monotonic_ns();
  l.stats.latency_us.record(1e-3 * static_cast<double>(woke_ns - l.release.posted_ns()));
  if (last_tick >= 0 && tick - last_tick > divider) l.stats.overruns.fetch_add(1, std::memory_order_relaxed);
  last_tick = tick;
  return true;
}

// A released thread's loop: wait for a release, take that release's job, run `step` on it
// (given the wake-up time), record the compute time and overruns, report the tick done.
template <class Links, class Step>
void run_released(Links& l, int divider, double period_s, Step step) {
  l.stats.tid.store(current_tid(), std::memory_order_relaxed);
  std::int64_t last = -1;
  std::int64_t woke = 0;
  while (next_release(l, last, divider, woke)) {
    l.job.update();
    const auto& job = l.job.front();
    if (job.tick < 0) continue;
    step(job, woke);
    const double us = 1e-3 * static_cast<double>(monotonic_ns() - woke);
    l.stats.compute_us.record(us);
    l.stats.cycles.fetch_add(1, std::memory_order_relaxed);
    if (us > 1e6 * period_s * divider) l.stats.overruns.fetch_add(1, std::memory_order_relaxed);
    l.done.done(job.tick);
  }
}

}  // namespace

ThocLoop::ThocLoop(const model::Model& model, const controller::ControllerSettings& cs, const RateLoopTiming& timing,
                   Links links)
    : wbc_(model, cs), timing_(timing), links_(links) {}

void ThocLoop::run() {
  run_released(links_, timing_.thoc_divider, timing_.period_s, [this](const ThocJob& job, std::int64_t) { step(job); });
}

void ThocLoop::step(const ThocJob& job) {
  if (job.reset) {
    wbc_.reset();
    reset_tick_ = job.tick;
    plan_tick_ = -1;
  }
  // The plan: lockstep waits for the MPC release before this tick (none at the reset tick).
  std::int64_t due = -1;
  if (job.tick > reset_tick_)
    due = reset_tick_ + ((job.tick - 1 - reset_tick_) / timing_.mpc_divider) * timing_.mpc_divider;
  if (timing_.lockstep && due >= 0)
    links_.mpc_done.wait_for(due, links_.stop, std::llround(timing_.lockstep_wait_s * 1e9));
  // Keep the newest plan this job may use: lockstep exactly the one released at `due` (a
  // plan released at this same tick may already be published: it is for the next job).
  links_.plan.update();
  const MpcResult& p = links_.plan.front();
  const std::int64_t newest_allowed = timing_.lockstep ? due : job.tick;
  if (p.tick >= reset_tick_ && p.tick <= newest_allowed && p.tick > plan_tick_) {
    plan_ = p.plan;
    plan_tick_ = p.tick;
  }
  if (plan_tick_ < reset_tick_) plan_tick_ = -1;
  // No plan yet since the reset (the release at the reset tick): THOC waits for one, the
  // servo meanwhile gets no valid torque command (as CascadeController does).
  if (plan_tick_ < 0) return;
  const controller::MpcPlan& plan = plan_;

  const bool inject = timing_.inject_thoc_failure_from_s >= 0.0 && job.est.t_s >= timing_.inject_thoc_failure_from_s - 1e-9;
  if (!inject) last_good_ = wbc_.update(job.est, plan, job.cmd, timing_.period_s * timing_.thoc_divider);
  else last_good_.thoc_status = static_cast<std::uint8_t>(thoc::ThocStatus::kSolverFailed);  // WbcStage keeps the last torques
  const controller::TorqueCommand& tau = last_good_;
  ThocResult& r = links_.result.back();
  r.tick = job.tick;
  r.torque = tau;
  r.gait = wbc_.gait();
  r.plan_tick = plan_tick_;
  r.plan_age_ms = 1e3 * timing_.period_s * static_cast<double>(job.tick - plan_tick_);
  r.plan_valid = plan.valid;
  r.mpc_status = plan.mpc_status;
  r.mpc_solve_us = plan.solve_time_us;
  for (int i = 0; i < 8; ++i) r.f_mpc[i] = plan.f_mpc[i];
  for (int f = 0; f < 2; ++f)
    for (int i = 0; i < 3; ++i) r.foothold_W[3 * f + i] = plan.foothold_W[f][i];
  links_.result.publish();
  links_.plan_age_us.record(1e3 * r.plan_age_ms);
}

MpcLoop::MpcLoop(const model::Model& model, const controller::ControllerSettings& cs, const RateLoopTiming& timing,
                 Links links)
    : planner_(model, cs), timing_(timing), links_(links) {}

void MpcLoop::run() {
  run_released(links_, timing_.mpc_divider, timing_.period_s, [this](const MpcJob& job, std::int64_t woke) {
    if (job.reset) planner_.reset(job.est);
    MpcResult& r = links_.result.back();
    r.tick = job.tick;
    const bool inject = timing_.inject_mpc_failure_from_s >= 0.0 && job.est.t_s >= timing_.inject_mpc_failure_from_s - 1e-9;
    if (!inject) {
      last_good_ = planner_.update(job.est, job.gait, job.cmd);
    } else {  // as SrbMpc on a QP failure: the last good wrenches, status failed
      last_good_.mpc_status = static_cast<std::uint8_t>(mpc::MpcStatus::kQpFailed);
      last_good_.valid = false;
    }
    r.plan = last_good_;
    r.compute_us = 1e-3 * static_cast<double>(monotonic_ns() - woke);
    links_.result.publish();
  });
}

}  // namespace strider::daemon
