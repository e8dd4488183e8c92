// THOC benchmarks: the six-level hierarchy (eq. 31) built from a real robot
// state of the controller model, and one full controller update.
#include <benchmark/benchmark.h>

#include <string>

#include "control/model/algorithms.h"
#include "control/thoc/thoc.h"

namespace {

using namespace strider;

struct ThocFixture {
  model::Model model;
  model::Data data;
  thoc::Thoc thoc;
  thoc::ThocInput in;

  static model::Model controller_model() {
    model::ModelOptions opt;
    opt.locked_joints = {"l_ankle_pitch", "r_ankle_pitch"};
    return model::load_model(std::string(STRIDER_SOURCE_DIR) + "/config/robot/strider.urdf", opt);
  }

  // Mid-swing walking state at ~1 m/s: right foot in stance, left foot swinging forward.
  ThocFixture() : model(controller_model()), data(model), thoc(model, thoc::ThocSettings{}) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq), u = Eigen::VectorXd::Zero(model.nv);
    q[2] = 0.75;
    q[3] = 1.0;
    const auto j = [&](const char* n) { return 7 + model.joint_id(n); };
    q[j("r_hip_pitch")] = -0.45;
    q[j("r_knee")] = 1.1;
    q[j("l_hip_pitch")] = -0.9;
    q[j("l_knee")] = 1.6;
    u[3] = 1.0;                          // base forward velocity
    u[6 + model.joint_id("l_hip_pitch")] = -4.0;
    u[6 + model.joint_id("r_hip_pitch")] = 1.5;
    model::compute_all(model, data, q, u);
    in.stance = {false, true};
    in.f_mpc.setZero();
    in.f_mpc.segment<4>(4) << 2.0, 20.0, -10.0, 440.0;
    in.base.z_des_m = 0.75;
    const Eigen::Isometry3d X = model::frame_pose(model, data, model.frame_id("l_ankle_pitch"));
    in.swing[0].p_W_des = X.translation() + Eigen::Vector3d(0.05, 0.0, 0.02);
    in.swing[0].v_W_des = Eigen::Vector3d(2.0, 0.0, 0.0);
  }
};

// The hierarchy alone is most of THOC's cost; this is the whole 500 Hz update
// (task assembly from the model + hierarchical QP + eq. 32).
void BM_ThocHierarchy(benchmark::State& state) {
  ThocFixture f;
  for (auto _ : state) {
    const thoc::ThocOutput& out = f.thoc.update(f.data, f.in);
    benchmark::DoNotOptimize(out.tau_Nm.data());
  }
}
BENCHMARK(BM_ThocHierarchy)->Unit(benchmark::kMicrosecond);

// Full controller update as THOC runs it each tick: whole-body dynamics at the
// estimate (compute_all) followed by the hierarchy.
void BM_ThocStep(benchmark::State& state) {
  ThocFixture f;
  Eigen::VectorXd q = f.data.q, u = f.data.u;
  for (auto _ : state) {
    model::compute_all(f.model, f.data, q, u);
    const thoc::ThocOutput& out = f.thoc.update(f.data, f.in);
    benchmark::DoNotOptimize(out.tau_Nm.data());
  }
}
BENCHMARK(BM_ThocStep)->Unit(benchmark::kMicrosecond);

}  // namespace
