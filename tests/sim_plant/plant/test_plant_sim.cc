// PlantSim: standing under a test PD (ideal and hydraulic actuators), IMU at rest,
// contact forces, disturbance impulse (gravity off), determinism, no allocation, truth log.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "control/hydraulics/servo_law.h"
#include "control/robot/load_robot_config.h"
#include "sim_plant/plant/plant_sim.h"
#include "sim_plant/plant/truth_log.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/test_paths.h"

namespace strider::plant {
namespace {

const robot::RobotConfig& config() {
  static const auto cfg = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  return cfg;
}

// Test helper (not the controller): joint PD to the standing pose from the sensor
// readings; hydraulic joints through the real servo law when the plant is hydraulic.
class StandingPd {
 public:
  explicit StandingPd(const PlantSim& sim) : sim_(sim) {
    for (int i = 0; i < kNumHydraulic; ++i) servo_.emplace_back(config().actuators[i], config().servo_law[i]);
  }
  ActuatorCommands command() {
    const SensorReadings& s = sim_.sensors();
    ActuatorCommands c;
    for (int i = 0; i < kNumHydraulic; ++i) {
      const double tau = kp * (sim_.standing_q()[i] - s.q_rad[i]) - kd * s.qd_rad_s[i];
      c.tau_des_Nm[i] = tau;
      c.spool[i] = servo_[i].update({tau, s.q_rad[i], s.qd_rad_s[i], s.p_A_Pa[i], s.p_B_Pa[i], s.qd_rad_s[i]}, 1e-3).spool;
    }
    // The ankles are the only pitch actuation about the ankle axis (passive joint + 10 N m
    // motor): 2 x 300 N m/rad exceeds the gravity stiffness m g h ~ 330 N m/rad.
    for (int i = 0; i < kNumAnkles; ++i)
      c.ankle_tau_Nm[i] = 300.0 * (sim_.standing_ankle_q()[i] - s.ankle_q_rad[i]) - 30.0 * s.ankle_qd_rad_s[i];
    return c;
  }
  double kp = 1500.0, kd = 40.0;

 private:
  const PlantSim& sim_;
  std::vector<hydraulics::HydraulicServoLaw> servo_;
};

double tilt_rad(const GroundTruth& t) {
  const Eigen::Vector3d z_B = t.quat_WB * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(z_B.z(), -1.0, 1.0));
}

void expect_stands(ActuatorKind kind) {
  PlantOptions opt;
  opt.actuator = kind;
  PlantSim sim;
  sim.configure(config(), opt);
  StandingPd pd(sim);
  const double z0 = sim.truth().p_WB_m.z();
  // The standing pose is within the URDF limits and near the YAML height.
  EXPECT_NEAR(z0, config().standing_base_height_m, 0.02);
  double z_min = 1e9, tilt_max = 0;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(sim.step(pd.command()), PlantStatus::kOk);
    z_min = std::min(z_min, sim.truth().p_WB_m.z());
    tilt_max = std::max(tilt_max, tilt_rad(sim.truth()));
  }
  // PD sag under 45 kg: tau ~ 100 N m at the knee / 1500 N m/rad -> ~0.07 rad, a few cm of height.
  EXPECT_GT(z_min, z0 - 0.06);
  EXPECT_LT(tilt_max, 0.1);
  EXPECT_LT(sim.truth().v_WB_W_mps.norm(), 0.05);  // at rest at the end
  // Time is the step count times the timestep (not a running sum), so the sensor samples keep
  // their place in the servo period however long the run (test_sampled_channel).
  EXPECT_EQ(sim.truth().t_s, 2000 * 2 * opt.timestep_s);
}

TEST(PlantSim, StandsTwoSecondsWithIdealActuatorAndPd) { expect_stands(ActuatorKind::kIdeal); }
TEST(PlantSim, StandsTwoSecondsWithHydraulicActuatorServoLawAndPd) { expect_stands(ActuatorKind::kHydraulic); }

TEST(PlantSim, ContactForcesCarryTheWeightAndImuReportsGravity) {
  PlantOptions opt;
  opt.actuator = ActuatorKind::kIdeal;
  PlantSim sim;
  sim.configure(config(), opt);
  StandingPd pd(sim);
  for (int k = 0; k < 3000; ++k) sim.step(pd.command());  // let the ankle sway decay
  Eigen::Vector3d f_sum = Eigen::Vector3d::Zero(), acc_err = f_sum, gyro_err = f_sum, w_true = f_sum, acc = f_sum;
  const int n = 1000;
  for (int k = 0; k < n; ++k) {
    sim.step(pd.command());
    const GroundTruth& t = sim.truth();
    f_sum += t.f_foot_W_N[0] + t.f_foot_W_N[1];
    // Specific force at rest = R_BW (0, 0, +9.81) + bias: the IMU reports gravity as +z up.
    acc_err += sim.sensors().f_B_mps2 - (t.quat_WB.conjugate() * Eigen::Vector3d(0, 0, 9.81) + t.accel_bias_B);
    acc += sim.sensors().f_B_mps2;
    gyro_err += sim.sensors().gyro_B_radps - t.gyro_bias_B;
    w_true += t.w_WB_B_radps;
  }
  f_sum /= n, acc_err /= n, gyro_err /= n, w_true /= n, acc /= n;
  const double mg = sim.total_mass_kg() * 9.81;
  ASSERT_LT(w_true.norm(), 2e-3);  // the robot is at rest (residual sway)
  // At rest the floor carries the weight: 1 % (residual sway) of m g.
  EXPECT_NEAR(f_sum.z(), mg, 0.01 * mg);
  EXPECT_LT(f_sum.head<2>().norm(), 0.01 * mg);
  // Averaged accel noise std 0.032/sqrt(1000) = 1e-3; residual sway accelerations are
  // ~ w^2 x 1 m ~ 1e-3 m/s^2 at 0.03 rad/s sway: 0.01 m/s^2.
  EXPECT_LT(acc_err.norm(), 0.01) << acc_err.transpose();
  EXPECT_NEAR(acc.z(), 9.81, 0.05);  // tilt < 0.1 rad: cos > 0.995, plus bias 0.02
  // Zero rate within noise: gyro mean = bias (noise std 5.4e-3/sqrt(1000) = 1.7e-4) + sway < 2e-3.
  EXPECT_LT(gyro_err.norm(), 3e-3) << gyro_err.transpose();
  // Both feet on the floor: the lowest sphere point at the floor, within the soft contact's
  // penetration (a few tenths of a mm at this load).
  for (int f = 0; f < kNumFeet; ++f) EXPECT_NEAR(sim.truth().sole_z_W_m[f], 0.0, 2e-3) << f;
}

// Gravity off, robot floating: total linear momentum changes by F (t1 - t0).
TEST(PlantSim, DisturbanceImpulseChangesMomentumByForceTimesDuration) {
  PlantOptions opt;
  opt.actuator = ActuatorKind::kIdeal;
  opt.gravity = false;
  PlantSim sim;
  sim.configure(config(), opt);
  sim.set_state(Eigen::Vector3d(0, 0, 3.0), Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                Eigen::Vector3d::Zero());
  const auto momentum = [&]() {
    mjData* d = mj_copyData(nullptr, sim.model(), sim.data());
    mj_subtreeVel(sim.model(), d);
    const Eigen::Vector3d p = sim.total_mass_kg() * Eigen::Vector3d(d->subtree_linvel[0], d->subtree_linvel[1], d->subtree_linvel[2]);
    mj_deleteData(d);
    return p;
  };
  ActuatorCommands zero;  // ideal actuators relax to 0 torque
  for (int k = 0; k < 100; ++k) sim.step(zero);
  for (int f = 0; f < kNumFeet; ++f) EXPECT_GT(sim.truth().sole_z_W_m[f], 2.0) << f;  // base at 3 m, legs < 1 m
  const Eigen::Vector3d p0 = momentum();
  Disturbance dist;
  dist.t0_s = sim.time_s() + 0.05;
  dist.t1_s = dist.t0_s + 0.25;
  dist.force_W_N = Eigen::Vector3d(60, -30, 115);
  dist.point_B_m = Eigen::Vector3d(0.05, 0.02, 0.04);
  ASSERT_TRUE(sim.add_disturbance(dist));
  bool seen = false;
  for (int k = 0; k < 400; ++k) {
    sim.step(zero);
    if (sim.truth().disturbance_force_W_N.norm() > 0) seen = true;
  }
  EXPECT_TRUE(seen);
  EXPECT_EQ(sim.truth().disturbance_force_W_N.norm(), 0.0);
  const Eigen::Vector3d dp = momentum() - p0;
  const Eigen::Vector3d expect = dist.force_W_N * (dist.t1_s - dist.t0_s);
  // The window [t0, t1) is an exact multiple of the 0.5 ms step and internal forces
  // cancel; Euler integration in generalized coordinates (free-joint velocity at the base
  // origin, not the CoM) conserves momentum only to O(h) while the off-CoM force spins the
  // robot: measured 4e-4 relative, bound 1e-3.
  EXPECT_LT((dp - expect).norm(), 1e-3 * expect.norm()) << dp.transpose() << " vs " << expect.transpose();
}

TEST(PlantSim, SameSeedIsBitIdenticalDifferentSeedChangesSensors) {
  const auto run = [](std::uint64_t seed, std::vector<double>& out) {
    PlantOptions opt;
    opt.seed = seed;
    PlantSim sim;
    sim.configure(config(), opt);
    StandingPd pd(sim);
    for (int k = 0; k < 300; ++k) {
      sim.step(pd.command());
      for (int i = 0; i < sim.model()->nq; ++i) out.push_back(sim.data()->qpos[i]);
      for (int i = 0; i < kNumHydraulic; ++i) out.push_back(sim.sensors().p_A_Pa[i]);
      out.push_back(sim.sensors().gyro_B_radps.x());
    }
  };
  std::vector<double> a, b, c;
  run(11, a);
  run(11, b);
  run(12, c);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
}

TEST(PlantSim, StepDoesNotAllocate) {
  PlantSim sim;
  sim.configure(config(), PlantOptions{});
  StandingPd pd(sim);
  Disturbance dist;
  dist.t0_s = 0.01, dist.t1_s = 0.05, dist.force_W_N = Eigen::Vector3d(10, 0, 0);
  test::AllocationGuard guard;
  sim.add_disturbance(dist);
  for (int k = 0; k < 100; ++k) sim.step(pd.command());
  EXPECT_EQ(guard.count(), 0u);
}

TEST(PlantSim, BadOptionsThrow) {
  PlantSim sim;
  PlantOptions opt;
  opt.timestep_s = 0.001;
  EXPECT_THROW(sim.configure(config(), opt), std::runtime_error);
  opt.timestep_s = 0.0003;  // 1 ms is not a multiple
  EXPECT_THROW(sim.configure(config(), opt), std::runtime_error);
}

TEST(TruthLog, WritesDocumentedColumnsAtDecimatedRate) {
  PlantSim sim;
  sim.configure(config(), PlantOptions{});
  const std::string path = test::binary_path("truth_log_test.csv");
  {
    TruthLog log(path, 2);
    for (int k = 0; k < 100; ++k) {
      sim.step(ActuatorCommands{});
      log.write(sim.truth());
    }
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(std::count(line.begin(), line.end(), ',') + 1, TruthLog::columns());
  EXPECT_EQ(line.rfind("t_s,p_WB_x_m", 0), 0u);
  int rows = 0;
  double t_prev = -1;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ',') + 1, TruthLog::columns());
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_NEAR(t - t_prev, t_prev < 0 ? t + 1 : 0.002, 1e-9);  // 500 Hz
    t_prev = t;
  }
  EXPECT_EQ(rows, 50);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace strider::plant
