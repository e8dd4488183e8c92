// Whole-body model timings on the controller model (ankles locked, nv = 14):
// the per-tick work of the THOC thread (500 Hz). Target: BM_ComputeAll < 10 us.
#include <benchmark/benchmark.h>

#include <random>

#include "control/model/algorithms.h"

namespace {

using namespace strider::model;

struct ModelFixture {
  Model model = load_model(STRIDER_SOURCE_DIR "/config/robot/strider.urdf",
                           ModelOptions{{"l_ankle_pitch", "r_ankle_pitch"}});
  Data data{model};
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq), u = Eigen::VectorXd::Zero(model.nv);

  ModelFixture() {
    // A generic walking-like state: tilted base, bent knees, nonzero rates.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    q.head<3>() << 0.1, -0.05, 0.75;
    q.segment<4>(3) = Eigen::Vector4d(1.0, 0.05, -0.03, 0.1).normalized();
    for (int j = 0; j < model.n_a; ++j) q[7 + j] = 0.3 * unit(rng);
    q[7 + model.joint_id("l_knee")] = q[7 + model.joint_id("r_knee")] = 0.6;
    for (int k = 0; k < model.nv; ++k) u[k] = unit(rng);
    compute_all(model, data, q, u);
  }
};

void BM_Crba(benchmark::State& state) {
  ModelFixture f;
  for (auto _ : state) {
    crba(f.model, f.data);
    benchmark::DoNotOptimize(f.data.M.data());
  }
}
BENCHMARK(BM_Crba);

void BM_Rnea(benchmark::State& state) {
  ModelFixture f;
  const Eigen::VectorXd udot = Eigen::VectorXd::Constant(f.model.nv, 0.5);
  for (auto _ : state) {
    rnea(f.model, f.data, udot);
    benchmark::DoNotOptimize(f.data.tau.data());
  }
}
BENCHMARK(BM_Rnea);

// Both feet: 6 x nv frame Jacobian and Jdot u of each ankle contact frame.
void BM_ContactJacobians(benchmark::State& state) {
  ModelFixture f;
  const int left = f.model.frame_id("l_ankle_pitch"), right = f.model.frame_id("r_ankle_pitch");
  Eigen::MatrixXd J_l(6, f.model.nv), J_r(6, f.model.nv);
  for (auto _ : state) {
    frame_jacobian(f.model, f.data, left, J_l);
    frame_jacobian(f.model, f.data, right, J_r);
    auto a_l = frame_jdot_u(f.model, f.data, left);
    auto a_r = frame_jdot_u(f.model, f.data, right);
    benchmark::DoNotOptimize(J_l.data());
    benchmark::DoNotOptimize(J_r.data());
    benchmark::DoNotOptimize(a_l);
    benchmark::DoNotOptimize(a_r);
  }
}
BENCHMARK(BM_ContactJacobians);

// The full dynamics update: FK + M + h + CoM and its Jacobian.
void BM_ComputeAll(benchmark::State& state) {
  ModelFixture f;
  for (auto _ : state) {
    compute_all(f.model, f.data, f.q, f.u);
    benchmark::DoNotOptimize(f.data.M.data());
    benchmark::DoNotOptimize(f.data.h.data());
  }
}
BENCHMARK(BM_ComputeAll);

}  // namespace
