// SrbMpc::update from a walking state at 1.5 m/s: left foot in stance, right foot in swing
// at m = 0.7 (lands 75 ms from now), small attitude and velocity errors.
#include <benchmark/benchmark.h>

#include "control/mpc/srb_mpc.h"

namespace {

using strider::mpc::MpcInput;
using strider::mpc::MpcSettings;
using strider::mpc::SrbMpc;

MpcInput walking_input(int n_p, double dt_s) {
  MpcInput in;
  in.state.rpy_rad = {0.02, -0.03, 0.01};
  in.state.p_WB_W = {3.0, 0.01, 0.745};
  in.state.w_WB_W = {0.1, -0.05, 0.02};
  in.state.v_WB_W = {1.45, 0.05, -0.02};
  in.desired.p_WB_W = {3.0, 0.0, 0.75};
  in.desired.v_WB_W = {1.5, 0.0, 0.0};
  in.p_WF_W = {Eigen::Vector3d(3.02, 0.10, 0.0), Eigen::Vector3d(3.25, -0.10, -0.01)};
  in.contacts = strider::gait::ContactSchedule::all_stance(n_p);
  for (int j = 0; j < n_p; ++j) in.contacts.stance[j][strider::gait::kRight] = j * dt_s >= 0.075 - 1e-9;
  return in;
}

void run(benchmark::State& state, int n_p, int n_c) {
  MpcSettings s;
  s.horizon_prediction = n_p;
  s.horizon_control = n_c;
  SrbMpc mpc(s);
  MpcInput in = walking_input(n_p, s.dt_s);
  double iters = 0, solve_us = 0;
  for (auto _ : state) {
    const auto& out = mpc.update(in);
    benchmark::DoNotOptimize(out.f_c.data());
    iters += out.iterations;
    solve_us += out.solve_time_us;
    if (out.status != strider::mpc::MpcStatus::kOk) state.SkipWithError("MPC not solved");
  }
  state.counters["qp_iterations"] = benchmark::Counter(iters, benchmark::Counter::kAvgIterations);
  state.counters["qp_solve_us"] = benchmark::Counter(solve_us, benchmark::Counter::kAvgIterations);
}

void BM_MpcStep(benchmark::State& state) { run(state, 3, 1); }
void BM_MpcStep_N10(benchmark::State& state) { run(state, 10, 10); }
void BM_MpcStep_N10_Nc3(benchmark::State& state) { run(state, 10, 3); }
void BM_MpcStep_N20_Nc5(benchmark::State& state) { run(state, 20, 5); }

}  // namespace

BENCHMARK(BM_MpcStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcStep_N10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcStep_N10_Nc3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcStep_N20_Nc5)->Unit(benchmark::kMicrosecond);
