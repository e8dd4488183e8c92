// State estimation per servo tick (1 kHz budget: well under 1 ms on one core).
#include "control/estimation/contact_force_estimator.h"
#include "control/estimation/leg_kinematics_adapter.h"
#include "control/estimation/momentum_observer.h"
#include "control/estimation/state_estimator.h"
#include "control/model/model.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace strider::estimation;

// One StateEstimator update in single support (7 + 3 = 10 measurement rows) or double support (14).
void BM_StateEstimatorUpdate(benchmark::State& state) {
  StateEstimator est;
  ImuSample imu;
  imu.f_B_mps2 = {0.0, 0.0, 9.81};
  FeetKinematics feet;
  feet[0] = {{0.0, 0.1, -0.75}, Eigen::Vector3d::Zero(), 1.0};
  feet[1] = {{0.0, -0.1, -0.75}, Eigen::Vector3d::Zero(), state.range(0) == 2 ? 1.0 : 0.0};
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    imu.gyro_B_radps = {0.01 * std::sin(t), 0.0, 0.0};
    benchmark::DoNotOptimize(est.update(imu, feet, 1e-3));
  }
}
BENCHMARK(BM_StateEstimatorUpdate)->Arg(1)->Arg(2)->ArgName("stance_feet");

void BM_ContactForceUpdate(benchmark::State& state) {
  ContactForceEstimator est;
  Eigen::Matrix4d J_T;
  J_T << 1.0, 0.1, -0.3, 0.05, 0.2, 0.0, 0.6, 0.1, 0.1, 0.7, 0.0, 0.2, 0.0, 0.4, 0.0, 0.3;
  const Eigen::Vector4d tau_model(1.0, 20.0, 30.0, 40.0), tau_meas(0.5, -10.0, 5.0, -60.0);
  for (auto _ : state) benchmark::DoNotOptimize(est.update(J_T, tau_meas, tau_model, 1e-3));
}
BENCHMARK(BM_ContactForceUpdate);

// One leg's momentum-observer update (nv = 14); the CRBA it needs per tick is BM_Crba.
void BM_LegMomentumObserver(benchmark::State& state) {
  constexpr int kNv = 14;
  LegMomentumObserver obs(kNv, 100.0);
  const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(kNv, kNv) + Eigen::MatrixXd::Constant(kNv, kNv, 0.1);
  Eigen::VectorXd u = Eigen::VectorXd::Constant(kNv, 0.5);
  const Eigen::Vector4d h_a(1.0, 20.0, 30.0, 40.0), tau(0.5, -10.0, 5.0, -60.0);
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    u[8] = std::sin(t);
    benchmark::DoNotOptimize(obs.update(M.middleRows(6, 4), u, h_a, tau, 1e-3));
  }
}
BENCHMARK(BM_LegMomentumObserver);

void BM_LegKinematicsAdapter(benchmark::State& state) {
  const strider::model::Model m = strider::model::load_model(
      std::string(STRIDER_SOURCE_DIR) + "/config/robot/strider.urdf",
      strider::model::ModelOptions{{"l_ankle_pitch", "r_ankle_pitch"}});
  LegKinematicsAdapter adapter(m);
  Eigen::VectorXd q_a = Eigen::VectorXd::Constant(m.n_a, 0.2), qdot_a = Eigen::VectorXd::Constant(m.n_a, 0.5);
  LegMeasurements out;
  for (auto _ : state) {
    adapter.compute(q_a, qdot_a, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_LegKinematicsAdapter);

}  // namespace
