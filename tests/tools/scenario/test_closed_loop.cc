// Closed-loop SIL tests: plant (MuJoCo + actuator and sensor models) and the
// cascade controller in one process; judged on the plant's ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "control/controller/cascade_controller.h"
#include "control/controller/load_controller_settings.h"
#include "control/robot/load_robot_config.h"
#include "sim_plant/plant/plant_sim.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/file_text.h"
#include "tests/support/test_paths.h"
#include "tools/scenario/sil_run.h"

namespace strider::scenario {
namespace {

// The product configuration: compiled defaults (= config/controller/default.yaml), tuned on
// the hydraulic robot.
SilOptions options() {
  SilOptions o;
  o.robot_yaml = test::source_path("config/robot/strider.yaml");
  return o;
}

// The torque-source plant runs with its own settings file: the hydraulic tuning is unstable on it
// (docs/controller.md "Tuning").
SilOptions ideal_actuator_options() {
  SilOptions o = options();
  o.controller = controller::load_controller_settings(test::source_path("config/controller/ideal_actuator.yaml"));
  return o;
}

// Stepping in place with the torque-source actuator and the debugging
// ground-truth estimator: the controller core (gait, foot placement, MPC,
// THOC) must keep the robot up and at height.
TEST(ClosedLoop, SteppingInPlaceIdealActuatorGroundTruthEstimator) {
  const Scenario sc = parse_scenario(R"(
name: stepping_ideal_truth
duration_s: 6.0
height_m: 0.75
controller: mpc_thoc
estimator: ground_truth
command:
  - {t: 0.0, vx: 0.0}
plant: {actuator: ideal}
)", "stepping_ideal_truth");
  const SilResult r = run_sil(sc, ideal_actuator_options());
  ASSERT_TRUE(r.completed);
  EXPECT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  EXPECT_NEAR(r.metrics.duration_s, 6.0, 0.011);
  // THOC's height task (Kp = 300) holds the base within 1 cm of 0.75 m.
  EXPECT_NEAR(r.metrics.height_mean_m, 0.75, 0.01);
  EXPECT_GT(r.metrics.height_min_m, 0.72);
  EXPECT_LT(r.metrics.roll_abs_max_rad, 0.2);
  EXPECT_LT(r.metrics.pitch_abs_max_rad, 0.2);
  // Timing was recorded at both rates.
  EXPECT_GT(r.timing.mpc_solve_us.size(), 590u);
  EXPECT_GT(r.timing.thoc_solve_us.size(), 2990u);
}

// Walking forward at 0.5 m/s (quintic ramp over 4 s), same configuration: the
// robot stays up and follows the command.
TEST(ClosedLoop, WalksAtHalfMetrePerSecondIdealActuatorGroundTruthEstimator) {
  const Scenario sc = parse_scenario(R"(
name: walk_ideal_truth
duration_s: 8.0
height_m: 0.75
controller: mpc_thoc
estimator: ground_truth
command:
  - {t: 0.0, vx: 0.0}
  - {t: 4.0, vx: 0.5, shape: quintic}
  - {t: 8.0, vx: 0.5}
plant: {actuator: ideal}
)", "walk_ideal_truth");
  const SilResult r = run_sil(sc, ideal_actuator_options());
  EXPECT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  // Tracked within the report's 0.15 m/s tolerance up to the full command.
  EXPECT_GE(r.metrics.max_tracked_speed_mps, 0.45);
  EXPECT_NEAR(r.metrics.vx_mean_last2s_mps, 0.5, 0.15);
  EXPECT_NEAR(r.metrics.height_mean_m, 0.75, 0.01);
}

// The product configuration from here on: hydraulic actuators (plant default), the Kalman
// filter on the plant's sensor models (scenario default), the compiled controller defaults.
// Measured on sensor seeds 1-10 with the same margins (docs/results.md); seed 1 here.

TEST(ClosedLoop, SteppingInPlaceHydraulicKalmanFilter) {
  const Scenario sc = load_scenario(test::source_path("config/scenarios/stand.yaml"));
  ASSERT_EQ(sc.estimator, EstimatorKind::kKalman);
  ASSERT_EQ(sc.plant.actuator, ActuatorKind::kHydraulic);
  const SilResult r = run_sil(sc, options());
  EXPECT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  EXPECT_NEAR(r.metrics.height_mean_m, 0.75, 0.01);  // measured 0.751 (seeds 1-10)
  EXPECT_GT(r.metrics.height_min_m, 0.74);           // 0.749
  EXPECT_LT(r.metrics.roll_abs_max_rad, 0.1);        // 0.011-0.017
  EXPECT_LT(r.metrics.pitch_abs_max_rad, 0.2);       // 0.014-0.018: the passive-ankle stance pitches
}

// log.csv's truth actuator torque (taut_*, used by the mechanical cost of transport of
// tools/scenario/locomotion_suite.py) is the plant's: it correlates with the torque the
// controller measures from the chamber pressures, an independent path (sensor noise, the seal
// friction and a sample of latency apart), joint by joint. Its truth joint angle (qt_*) is
// checked against the truth joint velocity.
TEST(ClosedLoop, LogCarriesThePlantsActuatorTorque) {
  const Scenario sc = load_scenario(test::source_path("config/scenarios/walk_1mps.yaml"));
  SilOptions o = options();
  o.log_rate_Hz = 1000.0;
  const SilResult r = run_sil(sc, o);
  ASSERT_FALSE(r.metrics.fell);
  ASSERT_GT(r.log.size(), 1000u);
  const double n = static_cast<double>(r.log.size());
  for (int j = 0; j < 8; ++j) {
    double st = 0.0, sm = 0.0, stt = 0.0, smm = 0.0, stm = 0.0;
    for (const LogRow& row : r.log) {
      const double t = row.tau_true_Nm[j], m = row.tau_meas_Nm[j];
      ASSERT_TRUE(std::isfinite(t));
      st += t, sm += m, stt += t * t, smm += m * m, stm += t * m;
    }
    const double var_t = stt / n - (st / n) * (st / n), var_m = smm / n - (sm / n) * (sm / n);
    const double corr = (stm / n - (st / n) * (sm / n)) / std::sqrt(var_t * var_m);
    EXPECT_GT(std::sqrt(stt / n), 1.0) << "joint " << j;  // 6-69 Nm rms measured
    EXPECT_GT(corr, 0.9) << "joint " << j;  // 0.952 (hip yaw) - 0.972 (knee) measured, seed 1
    std::printf("joint %d: rms truth %.2f Nm, correlation with the pressure torque %.4f\n", j, std::sqrt(stt / n), corr);
    // Truth joint angle (qt_*): it is the time integral of the truth joint velocity (qd_*),
    // trapezoidal over the 1 kHz rows. Measured, seed 1: at most 0.004 rad of drift over the run
    // against angle spans of 0.055-0.25 rad (a central difference instead compares the velocity's
    // few-hundred-Hz content, a ratio that grows as a joint moves less).
    double integral = 0.0, drift = 0.0, q_min = r.log[0].q_true_rad[j], q_max = q_min;
    for (std::size_t i = 1; i < r.log.size(); ++i) {
      integral += 0.5 * (r.log[i].qd_true_rad_s[j] + r.log[i - 1].qd_true_rad_s[j]) *
                  (r.log[i].truth.t_s - r.log[i - 1].truth.t_s);
      drift = std::max(drift, std::abs(r.log[i].q_true_rad[j] - r.log[0].q_true_rad[j] - integral));
      q_min = std::min(q_min, r.log[i].q_true_rad[j]);
      q_max = std::max(q_max, r.log[i].q_true_rad[j]);
    }
    EXPECT_GT(q_max - q_min, 0.04) << "joint " << j << ": the truth angle hardly moves";
    EXPECT_LT(drift, 0.01) << "joint " << j << ": qt_ is not the integral of qd_";
  }
  // THOC's base yaw row (res_yaw, below the swing foot): in steady walking at 1 m/s it is nearly
  // met, though not exactly (measured, this run: mean 2.3 rad/s^2, peaks 20 at the steps; a
  // 86 N s lateral push at 1 m/s takes it to a mean of 39 over the push).
  double yaw_sum = 0.0, yaw_max = 0.0;
  for (const LogRow& row : r.log) {
    ASSERT_TRUE(std::isfinite(row.thoc_yaw_residual) && row.thoc_yaw_residual >= 0.0);
    yaw_sum += row.thoc_yaw_residual;
    yaw_max = std::max(yaw_max, row.thoc_yaw_residual);
  }
  EXPECT_LT(yaw_sum / n, 10.0);
  EXPECT_GT(yaw_max, 1.0) << "res_yaw is not wired to THOC's yaw row";
  // Truth foot-pitch angle (ankle_qt_*), checked against the contact geometry: while toe and heel
  // both carry load the sole lies on the flat floor, so the sagittal chain base pitch + hip pitch
  // + knee + ankle is ~0 (measured, seed 1: within 0.015 rad over ~3900 such rows per foot, the
  // ankle itself spanning -0.75..-0.47 rad); ankle_taut_* is the motor's truth torque.
  for (int f = 0; f < 2; ++f) {
    int flat = 0;
    double worst = 0.0, a_min = 1e9, a_max = -1e9, tau_ss = 0.0;
    for (const LogRow& row : r.log) {
      const double a = row.ankle_q_true_rad[f];
      a_min = std::min(a_min, a), a_max = std::max(a_max, a);
      tau_ss += row.ankle_tau_true_Nm[f] * row.ankle_tau_true_Nm[f];
      if (row.fz_toe_true_N[f] < 50.0 || row.fz_heel_true_N[f] < 50.0) continue;
      ++flat;
      worst = std::max(worst, std::abs(row.truth.rpy_rad.y() + row.q_true_rad[4 * f + 2] + row.q_true_rad[4 * f + 3] + a));
    }
    EXPECT_GT(flat, 1000) << "foot " << f;
    EXPECT_LT(worst, 0.03) << "foot " << f << ": ankle_qt_ does not close the sagittal chain of a flat foot";
    EXPECT_GT(a_max - a_min, 0.1) << "foot " << f << ": the truth ankle angle hardly moves";
    EXPECT_GT(std::sqrt(tau_ss / n), 0.1) << "foot " << f << ": no truth ankle torque";
  }
  std::printf("THOC yaw row residual: mean %.2f, max %.2f rad/s^2\n", yaw_sum / n, yaw_max);
}

TEST(ClosedLoop, WalksAtOneMetrePerSecondHydraulicKalmanFilter) {
  const Scenario sc = load_scenario(test::source_path("config/scenarios/walk_1mps.yaml"));
  const SilResult r = run_sil(sc, options());
  EXPECT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  EXPECT_GE(r.metrics.max_tracked_speed_mps, 0.95);    // measured 1.00 (the whole command)
  EXPECT_NEAR(r.metrics.vx_mean_last2s_mps, 1.0, 0.1); // 1.00-1.01 (seeds 1-10)
  EXPECT_NEAR(r.metrics.height_mean_m, 0.75, 0.02);
}

// stance_flow_reference (controller_settings.h): on a robot whose joint encoders lag 1 ms more
// than the model's (robot YAML sensors.joint_encoder.latency_s 0.001, the plant's only
// difference: the controller does not read sensor latencies), the stance legs' flow from the plan
// walks the 1 m/s scenario, where the defaults fall (the servo's flow compensation on a late
// encoder velocity, docs/results.md "Session 20"). Measured, seeds 1 / 2 / 3 / 101 / 102: no fall,
// last 2 s 1.08 / 1.03 / 1.07 / 1.06 / 1.11 m/s, height 0.726-0.771 m; the defaults fall at
// 1.2-2.1 s on every one. If the defaults ever walk here, the contrast has done its job: drop it.
TEST(ClosedLoop, StanceFlowFromThePlanWalksWithSlowerJointEncoders) {
  const std::string robot_text = test::read_text(test::source_path("config/robot/strider.yaml"));
  const std::string encoder = "joint_encoder: {counts_per_rev: 524288, rate_Hz: 1000.0, latency_s: 0.0}";
  const std::string urdf = "urdf: strider.urdf";
  const auto e = robot_text.find(encoder), u = robot_text.find(urdf);
  ASSERT_NE(e, std::string::npos) << "config/robot/strider.yaml: the joint encoder line changed; update the test";
  ASSERT_NE(u, std::string::npos) << "config/robot/strider.yaml: the urdf line changed; update the test";
  std::string slow = robot_text;
  slow.replace(e, encoder.size(), "joint_encoder: {counts_per_rev: 524288, rate_Hz: 1000.0, latency_s: 0.001}");
  slow.replace(slow.find(urdf), urdf.size(), "urdf: " + test::source_path("config/robot/strider.urdf"));
  const std::string path = ::testing::TempDir() + "/strider_slow_encoders.yaml";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr) << path;
  std::fputs(slow.c_str(), f);
  std::fclose(f);
  const Scenario sc = load_scenario(test::source_path("config/scenarios/walk_1mps.yaml"));
  SilOptions o = options();
  o.robot_yaml = path;
  const SilResult defaults = run_sil(sc, o);
  EXPECT_TRUE(defaults.metrics.fell) << "the defaults walk with 1 ms slower encoders: see the comment above";
  o.controller.stance_flow_reference = 1.0;
  const SilResult r = run_sil(sc, o);
  EXPECT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  EXPECT_NEAR(r.metrics.vx_mean_last2s_mps, 1.0, 0.15);
  EXPECT_NEAR(r.metrics.height_mean_m, 0.75, 0.02);
  std::printf("1 ms slower encoders: defaults %s, stance flow from the plan: last 2 s %.3f m/s, height %.3f m\n",
              defaults.metrics.fell ? "fell" : "walked", r.metrics.vx_mean_last2s_mps, r.metrics.height_mean_m);
  std::remove(path.c_str());
}

// Paper case A shortened to 1.5 m/s (config/scenarios/paper_case_a_short.yaml), asserting the
// issue's case A thresholds at this speed: no fall, tracked to the full command (the 1 s mean
// within 0.15 m/s of it throughout), last-2 s mean within 0.1 m/s of it, height 0.75 +- 0.02 m,
// |roll| <= 0.05 rad. Measured on seeds 1-10: tracked 1.5, last 2 s 1.50-1.51 m/s, height
// 0.749-0.756 m, |roll| <= 0.021 rad.
TEST(ClosedLoop, PaperCaseAShortHydraulicKalmanFilter) {
  const Scenario sc = load_scenario(test::source_path("config/scenarios/paper_case_a_short.yaml"));
  const SilResult r = run_sil(sc, options());
  EXPECT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  EXPECT_NEAR(r.metrics.height_mean_m, 0.75, 0.02);
  EXPECT_GT(r.metrics.height_min_m, 0.73);
  EXPECT_LE(r.metrics.roll_abs_max_rad, 0.05);
  EXPECT_GE(r.metrics.max_tracked_speed_mps, 1.5 - 1e-9);
  EXPECT_NEAR(r.metrics.vx_mean_last2s_mps, 1.5, 0.1);
}

// Paper case A in full (config/scenarios/paper_case_a.yaml: 0 -> 2.5 m/s in 15 s, held to 20 s),
// asserting the issue's case A thresholds: no fall in 20 s, tracked to 2.5 m/s, the last 2 s
// within 0.1 m/s of 2.5, the height within 0.75 +- 0.02 m and |roll| <= 0.05 rad throughout
// (after the first 2 s). Measured on seeds 1-10: 2.45-2.47 m/s over the last 2 s, height
// 0.749-0.765 m, |roll| <= 0.025 rad.
TEST(ClosedLoop, PaperCaseAHydraulicKalmanFilter) {
  const Scenario sc = load_scenario(test::source_path("config/scenarios/paper_case_a.yaml"));
  const SilResult r = run_sil(sc, options());
  EXPECT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  EXPECT_GE(r.metrics.max_tracked_speed_mps, 2.5 - 1e-9);
  EXPECT_NEAR(r.metrics.vx_mean_last2s_mps, 2.5, 0.1);
  EXPECT_NEAR(r.metrics.height_min_m, 0.75, 0.02);
  EXPECT_NEAR(r.metrics.height_max_m, 0.75, 0.02);
  EXPECT_LE(r.metrics.roll_abs_max_rad, 0.05);
}

// Paper case B (config/scenarios/paper_case_b.yaml), asserting the issue's case B thresholds:
// all three pushes (30 N s +x, 57.5 N s +y, 75 N s -z at 1 m/s) survived, no fall, and the
// commanded speed regained within the paper's 3 s of each. Measured on seeds 1-10: no fall,
// recovery 1.0-1.1 / 1.2-1.3 / 1.4-1.8 s.
TEST(ClosedLoop, PaperCaseBHydraulicKalmanFilter) {
  const Scenario sc = load_scenario(test::source_path("config/scenarios/paper_case_b.yaml"));
  const SilResult r = run_sil(sc, options());
  EXPECT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  ASSERT_EQ(r.metrics.disturbances.size(), 3u);
  const double impulses_Ns[3] = {30.0, 57.5, 75.0};
  for (int k = 0; k < 3; ++k) {
    const DisturbanceOutcome& d = r.metrics.disturbances[k];
    EXPECT_NEAR(d.disturbance.impulse_Ns(), impulses_Ns[k], 1e-9);
    EXPECT_TRUE(d.survived) << "push of " << impulses_Ns[k] << " N s";
    ASSERT_TRUE(d.recovery_s.has_value()) << "push of " << impulses_Ns[k] << " N s: speed not regained";
    EXPECT_LE(*d.recovery_s, 3.0) << "push of " << impulses_Ns[k] << " N s";
  }
  EXPECT_NEAR(r.metrics.height_mean_m, 0.75, 0.02);
}

// Lockstep runs are deterministic: the same scenario twice gives bit-identical
// ground truth (STYLE.md 10).
TEST(ClosedLoop, LockstepRunIsBitIdenticalWhenRepeated) {
  const Scenario sc = parse_scenario(R"(
name: determinism
duration_s: 1.0
command:
  - {t: 0.0, vx: 0.0}
plant: {actuator: hydraulic, seed: 7}
)", "determinism");
  const SilResult a = run_sil(sc, options());
  const SilResult b = run_sil(sc, options());
  ASSERT_EQ(a.log.size(), b.log.size());
  ASSERT_FALSE(a.log.empty());
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    ASSERT_EQ(a.log[i].truth.p_WB, b.log[i].truth.p_WB) << "row " << i;
    ASSERT_EQ(a.log[i].truth.v_WB_W, b.log[i].truth.v_WB_W) << "row " << i;
    ASSERT_EQ(a.log[i].tau_Nm, b.log[i].tau_Nm) << "row " << i;
  }
}

// plan_next_while_swinging: in single support the stance leg's foothold is planned ahead (eq. 17
// at its coming touchdown, ~0.1 m or more ahead of where it stands when walking at 0.5 m/s), so
// its swing starts toward it (the default); off, a stance leg's foothold is its own contact point.
TEST(ClosedLoop, StanceLegFootholdIsPlannedAheadWithPlanNextWhileSwinging) {
  const Scenario sc = parse_scenario(R"(
name: plan_next
duration_s: 3.0
command:
  - {t: 0.0, vx: 0.0}
  - {t: 1.5, vx: 0.5, shape: quintic}
  - {t: 3.0, vx: 0.5}
)", "plan_next");
  for (const bool on : {false, true}) {
    SilOptions o = options();
    o.controller.plan_next_while_swinging = on;
    const SilResult r = run_sil(sc, o);
    double ahead_sum = 0.0;
    int n = 0;
    for (const LogRow& row : r.log) {
      if (row.truth.t_s < 2.0 || row.stance[0] == row.stance[1]) continue;
      const int f = row.stance[0] ? 0 : 1;  // the stance leg while the other swings
      ahead_sum += row.foothold_W[f].x() - row.p_WA[f].x();
      ++n;
    }
    ASSERT_GT(n, 50) << on;
    // Off, only the ticks between a touchdown and the next plan (<= 10 ms) show a foothold
    // (the swing target the plan still holds): a mean of a few mm.
    RecordProperty(on ? "ahead_on_m" : "ahead_off_m", std::to_string(ahead_sum / n));
    if (on) EXPECT_GT(ahead_sum / n, 0.05);
    else EXPECT_LT(std::abs(ahead_sum / n), 0.01);
  }
}

// The controller's estimate is not the truth in the default configuration:
// with the Kalman filter the estimated and true base velocities differ by the
// sensor noise (if they were identical the controller would be reading truth).
TEST(ClosedLoop, DefaultEstimatorIsNotGroundTruth) {
  const Scenario sc = parse_scenario(R"(
name: kf
duration_s: 0.3
command:
  - {t: 0.0, vx: 0.0}
)", "kf");
  ASSERT_EQ(sc.estimator, EstimatorKind::kKalman);
  SilOptions o = options();
  o.controller.walk_start_s = 1.0;  // stay in double support for the whole 0.3 s
  const SilResult r = run_sil(sc, o);
  double diff = 0.0;
  for (const LogRow& row : r.log) diff = std::max(diff, (row.v_est_W - row.truth.v_WB_W).norm());
  EXPECT_GT(diff, 1e-4);
  // While standing it tracks the truth: the base drifts backwards at up to
  // ~0.1 m/s (passive ankles); the filter follows within 5 cm/s.
  EXPECT_LT(diff, 0.05);
}

// The whole controller tick (estimation, MPC, THOC, servo) allocates nothing
// once constructed, on the ticks where every rate group runs (STYLE.md 2).
TEST(ClosedLoop, ControllerTickDoesNotAllocate) {
  const robot::RobotConfig robot = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  const model::Model model = controller::load_controller_model(robot);
  plant::PlantSim sim;
  sim.configure(robot, plant::PlantOptions{});
  sim.reset();
  controller::CascadeController ctrl(model, robot, controller::ControllerSettings{});
  controller::SensorFrame frame;
  to_frame(sim.sensors(), frame);
  ctrl.reset(frame, 0.75);
  controller::MotionCommand cmd;
  plant::ActuatorCommands pc;
  auto tick = [&] {
    to_frame(sim.sensors(), frame);
    to_plant(ctrl.tick(frame, cmd), pc);
    sim.step(pc);
  };
  for (int k = 0; k < 200; ++k) tick();  // past start-up: stepping, swing and stance both seen
  test::AllocationGuard guard;
  for (int k = 0; k < 100; ++k) tick();
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace strider::scenario
