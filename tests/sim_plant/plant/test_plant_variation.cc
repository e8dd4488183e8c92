// Plant variations (issue 16), each against an expectation computed independently of the code
// that applies it: MuJoCo masses and friction of a nominal twin, chamber pressures against the
// YAML supply, the spool's measured phase lag at its natural frequency, sensor readings of a
// deterministic nominal twin one servo period earlier, and the IMU's mean attitude error.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "control/robot/load_robot_config.h"
#include "sim_plant/hydraulics/hydraulic_actuator.h"
#include "sim_plant/plant/plant_sim.h"
#include "tests/support/test_paths.h"

namespace strider::plant {
namespace {

const robot::RobotConfig& config() {
  static const auto cfg = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  return cfg;
}

PlantOptions with(const PlantVariation& v, bool noise = false) {
  PlantOptions o;
  o.variation = v;
  o.sensor_noise = noise;
  return o;
}

int base_body(const PlantSim& sim) { return sim.model()->jnt_bodyid[mj_name2id(sim.model(), mjOBJ_JOINT, "root")]; }

TEST(PlantVariation, BaseMassScalesOnlyTheBaseLinkInMujoco) {
  PlantSim nominal, heavy;
  nominal.configure(config());
  PlantVariation v;
  v.base_mass_scale = 1.15;
  heavy.configure(config(), with(v));
  const int b = base_body(nominal);
  EXPECT_NEAR(heavy.model()->body_mass[b], 1.15 * nominal.model()->body_mass[b], 1e-12);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(heavy.model()->body_inertia[3 * b + k], 1.15 * nominal.model()->body_inertia[3 * b + k], 1e-12);
  EXPECT_NEAR(heavy.total_mass_kg() - nominal.total_mass_kg(), 0.15 * nominal.model()->body_mass[b], 1e-9);
  // The controller's robot (the argument) is untouched; the plant's copy says what it simulates.
  EXPECT_EQ(config().actuators[0].valve.bandwidth_Hz, heavy.robot().actuators[0].valve.bandwidth_Hz);
}

TEST(PlantVariation, FrictionIsEveryContactsSlidingCoefficient) {
  PlantVariation v;
  v.friction = 0.45;
  PlantSim sim;
  sim.configure(config(), with(v));
  for (int g = 0; g < sim.model()->ngeom; ++g) EXPECT_EQ(sim.model()->geom_friction[3 * g], 0.45);
}

TEST(PlantVariation, LowerSupplyPressureBoundsTheChambers) {
  PlantVariation v;
  v.supply_pressure_scale = 0.85;
  PlantSim sim;
  sim.configure(config(), with(v));
  // reset() holds every piston at null with p_A + p_B = p_s + p_r (reset_to_force).
  for (int i = 0; i < kNumHydraulic; ++i) {
    const auto& a = config().actuators[i];
    EXPECT_NEAR(sim.truth().p_A_Pa[i] + sim.truth().p_B_Pa[i], 0.85 * a.supply_pressure_Pa + a.return_pressure_Pa,
                1e-6 * a.supply_pressure_Pa);
  }
  // A blocked piston with the valve wide open: the cap side rises to the (lowered) supply, no higher.
  HydraulicActuator act(sim.robot().actuators[3]);
  const auto& nominal = config().actuators[3];
  const double x_mid = 0.5 * nominal.cylinder.stroke_m;
  for (int k = 0; k < 2000; ++k) act.step_piston(1.0, x_mid, 0.0, 1e-4);
  EXPECT_NEAR(act.state().p_A_Pa, 0.85 * nominal.supply_pressure_Pa, 0.01 * nominal.supply_pressure_Pa);
}

// Phase of the spool against its command, sinusoid at f_Hz through the plant (gravity off,
// robot floating), corrected for the command's zero-order hold (half a servo period).
double spool_phase_deg(double bandwidth_scale, double f_Hz) {
  PlantVariation v;
  v.valve_bandwidth_scale = bandwidth_scale;
  PlantOptions o = with(v);
  o.gravity = false;
  PlantSim sim;
  sim.configure(config(), o);
  sim.set_state(Eigen::Vector3d(0, 0, 3), Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                Eigen::Vector3d::Zero());
  const double T = o.servo_period_s, w = 2 * std::numbers::pi * f_Hz;
  const int settle = 200, n = 1000;  // f n T is an integer number of cycles for the f below
  std::complex<double> c_cmd = 0, c_out = 0;
  ActuatorCommands cmd;
  for (int k = 0; k < settle + n; ++k) {
    cmd.spool[2] = 0.02 * std::sin(w * k * T);
    sim.step(cmd);
    if (k < settle) continue;
    const std::complex<double> e = std::exp(std::complex<double>(0, -w * k * T));
    c_cmd += cmd.spool[2] * e;
    c_out += sim.truth().spool[2] * e;  // sampled at (k + 1) T
  }
  const double measured = std::arg(c_out / c_cmd);
  // The held command's fundamental lags its samples by w T / 2; the output sample is one T later.
  return (measured - w * T / 2.0) * 180.0 / std::numbers::pi;
}

TEST(PlantVariation, ValveBandwidthScaleMovesTheSpoolsNaturalFrequency) {
  const auto& valve = config().actuators[2].valve;
  ASSERT_EQ(valve.order, 2);  // a second-order spool lags 90 degrees at its natural frequency
  const double f = 0.7 * valve.bandwidth_Hz;  // 140 Hz: 140 cycles in 1 s
  EXPECT_NEAR(spool_phase_deg(0.7, f), -90.0, 3.0);
  const double nominal = spool_phase_deg(1.0, f);  // below its natural frequency: less lag
  const double z = valve.damping_ratio, r = 0.7;
  EXPECT_NEAR(nominal, -std::atan2(2 * z * r, 1 - r * r) * 180.0 / std::numbers::pi, 3.0);
}

// Twin plants, noise off, same commands: physics does not depend on the sensors, so the varied
// plant's readings at step k are the nominal plant's at step k - n for n ms more latency. (The
// controller reads at servo ticks, so latency shows up in whole servo periods.)
void expect_readings_delayed_by(int n_periods) {
  PlantVariation v;
  v.extra_sensor_latency_s = 1e-3 * n_periods;
  PlantSim nominal, late;
  nominal.configure(config(), with({}));
  late.configure(config(), with(v));
  ActuatorCommands cmd;
  std::vector<SensorReadings> history{nominal.sensors()};
  int compared = 0;
  for (int k = 0; k < 300; ++k) {
    for (int i = 0; i < kNumHydraulic; ++i) cmd.spool[i] = 0.05 * std::sin(0.05 * k + i);
    nominal.step(cmd);
    late.step(cmd);
    history.push_back(nominal.sensors());
    const SensorReadings& a = late.sensors();
    const SensorReadings& earlier = history[history.size() - 1 - n_periods];
    if (k >= 2 + n_periods) {
      for (int i = 0; i < kNumHydraulic; ++i) {
        EXPECT_EQ(a.q_rad[i], earlier.q_rad[i]);
        EXPECT_EQ(a.p_A_Pa[i], earlier.p_A_Pa[i]);
      }
      EXPECT_EQ(a.gyro_B_radps, earlier.gyro_B_radps);
      EXPECT_EQ(a.f_B_mps2, earlier.f_B_mps2);
      EXPECT_EQ(a.quat_WB.coeffs(), earlier.quat_WB.coeffs());
      EXPECT_NEAR(a.encoder_stamp_s, earlier.encoder_stamp_s, 1e-12);
      // ... and not the reading one period later (the robot moves: the readings differ).
      EXPECT_NE(a.q_rad[3], history[history.size() - n_periods].q_rad[3]);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 298 - n_periods);
}

TEST(PlantVariation, ExtraLatencyDelaysEverySensorByExactlyThatMuch) {
  expect_readings_delayed_by(1);
  expect_readings_delayed_by(2);
}

// Roll and pitch of the IMU's reported attitude relative to the true one (small angles).
Eigen::Vector2d attitude_error_rad(const Eigen::Quaterniond& q_true, const Eigen::Quaterniond& q_imu) {
  const Eigen::Vector3d e = Eigen::AngleAxisd(q_true.conjugate() * q_imu).angle() *
                            Eigen::AngleAxisd(q_true.conjugate() * q_imu).axis();
  return e.head<2>();
}

TEST(PlantVariation, ImuMountingBiasOffsetsTheMeanAttitudeAndRotatesRatesAndForce) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  PlantVariation v;
  v.imu_roll_bias_rad = 0.5 * kDeg;
  v.imu_pitch_bias_rad = -0.5 * kDeg;
  // Noise on, gravity off, robot floating at rest: mean attitude error over 1 s = the bias
  // (orientation noise 2e-3 rad / sqrt(500 samples) = 9e-5 rad).
  PlantOptions o = with(v, true);
  o.gravity = false;
  o.actuator = ActuatorKind::kIdeal;  // relaxes to zero torque: the floating robot comes to rest
  PlantSim noisy;
  noisy.configure(config(), o);
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 0.3, 1.0).normalized()));
  noisy.set_state(Eigen::Vector3d(0, 0, 3), q0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  ActuatorCommands hold;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  const int n = 1000;
  for (int k = 0; k < 200 + n; ++k) {
    noisy.step(hold);
    if (k >= 200) mean += attitude_error_rad(noisy.truth().quat_WB, noisy.sensors().quat_WB);
  }
  mean /= n;
  EXPECT_NEAR(mean.x(), 0.5 * kDeg, 4e-4);
  EXPECT_NEAR(mean.y(), -0.5 * kDeg, 4e-4);

  // Noise off, nominal twin: gyro and specific force are the nominal ones in the tilted axes.
  PlantSim nominal, tilted;
  nominal.configure(config(), with({}));
  tilted.configure(config(), with(v));
  const Eigen::Quaterniond R_BI = v.imu_mount_BI();
  for (int k = 0; k < 200; ++k) {
    nominal.step(hold);
    tilted.step(hold);
    const SensorReadings &a = nominal.sensors(), &b = tilted.sensors();
    ASSERT_LT((b.f_B_mps2 - R_BI.conjugate() * a.f_B_mps2).norm(), 1e-9);
    ASSERT_LT((b.gyro_B_radps - R_BI.conjugate() * a.gyro_B_radps).norm(), 1e-12);
    ASSERT_LT(b.quat_WB.angularDistance(a.quat_WB * R_BI), 1e-9);
  }
  // At rest the accelerometer sees gravity tilted by the mounting error: f_x = -g sin(pitch) ...
  const Eigen::Vector3d f = tilted.sensors().f_B_mps2, f0 = nominal.sensors().f_B_mps2;
  EXPECT_GT((f - f0).norm(), 0.5 * 9.81 * 0.5 * kDeg);
}

TEST(PlantVariation, OutOfRangeVariationThrowsNamingTheField) {
  PlantVariation v;
  v.valve_bandwidth_scale = 0.0;
  PlantSim sim;
  try {
    sim.configure(config(), with(v));
    FAIL() << "configure accepted a zero valve bandwidth";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("PlantVariation.valve_bandwidth_scale"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace strider::plant
