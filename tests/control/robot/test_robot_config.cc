// load_robot_config: the shipped strider.yaml loads, agrees with the URDF, meets
// the actuator sizing requirement; bad files fail naming file, key and expectation.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "control/robot/load_robot_config.h"
#include "tests/support/test_paths.h"

namespace strider::robot {
namespace {

const std::string kYaml = test::source_path("config/robot/strider.yaml");
const std::string kUrdf = test::source_path("config/robot/strider.urdf");

TEST(RobotConfig, ShippedFileLoadsAndMatchesUrdf) {
  const RobotConfig cfg = load_robot_config(kYaml);
  EXPECT_EQ(std::filesystem::path(cfg.urdf_path), std::filesystem::path(kUrdf).lexically_normal());
  for (int i = 0; i < kNumHydraulicJoints; ++i) EXPECT_EQ(cfg.actuators[i].joint, kHydraulicJointNames[i]);
  // Limits copied from the URDF text (tools/robot/gen_urdf.py: knee 0..2.4 rad, 300 N m).
  EXPECT_DOUBLE_EQ(cfg.actuators[3].limits.lower_rad, 0.0);
  EXPECT_DOUBLE_EQ(cfg.actuators[3].limits.upper_rad, 2.4);
  EXPECT_DOUBLE_EQ(cfg.actuators[3].limits.effort_Nm, 300.0);
  EXPECT_DOUBLE_EQ(cfg.foot_motors[1].limits.effort_Nm, 10.0);
  EXPECT_EQ(cfg.foot_motors[1].joint, "r_ankle_pitch");
  // Aliased right-leg actuators carry the same numbers as the left.
  EXPECT_DOUBLE_EQ(cfg.actuators[7].cylinder.bore_m, cfg.actuators[3].cylinder.bore_m);
  EXPECT_DOUBLE_EQ(cfg.sensors.imu.orientation.rate_Hz, 500.0);
}

TEST(RobotConfig, MomentArmIsDerivativeOfCylinderLength) {
  const RobotConfig cfg = load_robot_config(kYaml);
  for (const auto& a : cfg.actuators) {
    for (double s = 0.05; s < 1.0; s += 0.1) {
      const double q = a.limits.lower_rad + s * (a.limits.upper_rad - a.limits.lower_rad);
      const double h = 1e-6;
      const double fd = (a.linkage.length_m(q + h) - a.linkage.length_m(q - h)) / (2 * h);
      // Central difference error ~ h^2 L''' ~ 1e-12 m; 1e-8 leaves room for rounding (eps L / h ~ 1e-10).
      EXPECT_NEAR(a.linkage.moment_arm_m(q), fd, 1e-8) << a.joint << " q=" << q;
    }
  }
}

// Sizing requirement (issue 2): hip-pitch and knee stall torque >= 250 N m over the
// walking range and unloaded speed >= 12 rad/s, recomputed from the YAML here
// independently of docs/robot.md.
TEST(RobotConfig, PitchActuatorsMeetStallTorqueAndSpeed) {
  const RobotConfig cfg = load_robot_config(kYaml);
  struct Range { int index; double lo, hi; };
  // Walking ranges (docs/robot.md): hip pitch -1.2..0.4 rad, knee 0.2..1.8 rad.
  for (const Range rg : {Range{2, -1.2, 0.4}, Range{3, 0.2, 1.8}, Range{6, -1.2, 0.4}, Range{7, 0.2, 1.8}}) {
    const auto& a = cfg.actuators[rg.index];
    const double ps = a.supply_pressure_Pa, pr = a.return_pressure_Pa;
    const double AA = a.cylinder.area_A_m2(), AB = a.cylinder.area_B_m2();
    const double K = a.valve.flow_coefficient() * (1.0 + a.valve.underlap);
    // Blocked, full opening: the loaded chamber reaches supply, the other return.
    const double f_weak_N = std::min(ps * AA - pr * AB, ps * AB - pr * AA);
    // No load, full opening, extension: Q_A = K sqrt(ps - pA) = AA v, Q_B = K sqrt(pB - pr) = AB v, pA AA = pB AB.
    const double al = AB / AA;
    const double pA = al * (al * al * ps + pr) / (1 + al * al * al);
    const double v_ext = K * std::sqrt(ps - pA) / AA;
    double r_min = 1e9, r_max = 0;
    for (int i = 0; i <= 100; ++i) {
      const double r = std::abs(a.linkage.moment_arm_m(rg.lo + (rg.hi - rg.lo) * i / 100.0));
      r_min = std::min(r_min, r);
      r_max = std::max(r_max, r);
    }
    EXPECT_GE(f_weak_N * r_min, 250.0) << a.joint;
    EXPECT_GE(v_ext / r_max, 12.0) << a.joint;
  }
}

// ---- bad files ---------------------------------------------------------------

class BadFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("strider_robot_cfg_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Writes the shipped YAML after `edit` (urdf made absolute) and returns the loader's message.
  std::string error_after(const std::function<void(YAML::Node&)>& edit) {
    YAML::Node root = YAML::LoadFile(kYaml);
    root["urdf"] = kUrdf;
    edit(root);
    const auto path = (dir_ / "robot.yaml").string();
    std::ofstream(path) << YAML::Dump(root);
    try {
      load_robot_config(path);
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path), std::string::npos) << "message must name the file: " << msg;
      return msg;
    }
    ADD_FAILURE() << "no error thrown";
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(BadFile, ServoGainPerJointKindBothSidesAndNamedWhenMissing) {
  YAML::Node root = YAML::LoadFile(kYaml);
  root["urdf"] = kUrdf;
  root["servo_law"]["kp"]["knee"] = 0.31;
  root["servo_law"]["kp"]["hip_yaw"] = 0.07;
  const auto path = (dir_ / "robot.yaml").string();
  std::ofstream(path) << YAML::Dump(root);
  const RobotConfig cfg = load_robot_config(path);
  for (int side : {0, 4}) {  // l_*, r_*
    EXPECT_DOUBLE_EQ(cfg.servo_law[side + 0].kp, 0.07);
    EXPECT_DOUBLE_EQ(cfg.servo_law[side + 3].kp, 0.31);
    EXPECT_DOUBLE_EQ(cfg.servo_law[side + 3].ki_per_s, cfg.servo_law[side + 0].ki_per_s);  // shared gains
  }
  const auto msg = error_after([](YAML::Node& r) { r["servo_law"]["kp"].remove("hip_pitch"); });
  EXPECT_NE(msg.find("servo_law.kp.hip_pitch: missing"), std::string::npos) << msg;
}

TEST_F(BadFile, FlowCompensationAndExtrapolationPerJointKind) {
  YAML::Node root = YAML::LoadFile(kYaml);
  root["urdf"] = kUrdf;
  root["servo_law"]["flow_compensation"]["hip_roll"] = 0.4;
  root["servo_law"]["extrapolate_velocity"]["knee"] = false;
  const auto path = (dir_ / "robot.yaml").string();
  std::ofstream(path) << YAML::Dump(root);
  const RobotConfig cfg = load_robot_config(path);
  for (int side : {0, 4}) {
    EXPECT_DOUBLE_EQ(cfg.servo_law[side + 1].flow_compensation, 0.4);
    EXPECT_DOUBLE_EQ(cfg.servo_law[side + 2].flow_compensation, 1.0);
    EXPECT_FALSE(cfg.servo_law[side + 3].extrapolate_velocity);
    EXPECT_TRUE(cfg.servo_law[side + 2].extrapolate_velocity);
  }
  auto msg = error_after([](YAML::Node& r) { r["servo_law"]["flow_compensation"] = 1.0; });
  EXPECT_NE(msg.find("servo_law.flow_compensation"), std::string::npos) << msg;
  msg = error_after([](YAML::Node& r) { r["servo_law"]["flow_compensation"]["knee"] = 1.5; });
  EXPECT_NE(msg.find("servo_law.flow_compensation.knee"), std::string::npos) << msg;
  msg = error_after([](YAML::Node& r) { r["servo_law"]["extrapolate_velocity"].remove("hip_yaw"); });
  EXPECT_NE(msg.find("servo_law.extrapolate_velocity.hip_yaw: missing"), std::string::npos) << msg;
}

TEST_F(BadFile, MissingField) {
  const auto msg = error_after([](YAML::Node& r) { r["actuators"]["l_knee"]["cylinder"].remove("bore_m"); });
  EXPECT_NE(msg.find("actuators.l_knee.cylinder.bore_m: missing"), std::string::npos) << msg;
}

TEST_F(BadFile, WrongType) {
  const auto msg = error_after([](YAML::Node& r) { r["sensors"]["pressure"]["max_Pa"] = "lots"; });
  EXPECT_NE(msg.find("sensors.pressure.max_Pa: expected a number"), std::string::npos) << msg;
}

TEST_F(BadFile, OutOfRange) {
  const auto msg = error_after([](YAML::Node& r) { r["actuators"]["l_hip_roll"]["valve"]["bandwidth_Hz"] = -5.0; });
  EXPECT_NE(msg.find("actuators.l_hip_roll.valve.bandwidth_Hz: expected a spool bandwidth"), std::string::npos) << msg;
  EXPECT_NE(msg.find("got -5"), std::string::npos) << msg;
}

TEST_F(BadFile, UnknownKey) {
  const auto msg = error_after([](YAML::Node& r) { r["sensors"]["imu"]["gyro"]["bias_sdt"] = 1.0; });
  EXPECT_NE(msg.find("sensors.imu.gyro.bias_sdt: unknown key"), std::string::npos) << msg;
}

TEST_F(BadFile, ReturnAboveSupply) {
  const auto msg = error_after([](YAML::Node& r) { r["actuators"]["l_hip_yaw"]["return_pressure_Pa"] = 4.9e6;
                                                     r["actuators"]["l_hip_yaw"]["supply_pressure_Pa"] = 4.0e6; });
  EXPECT_NE(msg.find("actuators.l_hip_yaw.return_pressure_Pa"), std::string::npos) << msg;
}

TEST_F(BadFile, StrokeTooShortForJointRange) {
  const auto msg = error_after([](YAML::Node& r) { r["actuators"]["l_knee"]["cylinder"]["stroke_m"] = 0.05; });
  EXPECT_NE(msg.find("actuators.l_knee.linkage: piston position"), std::string::npos) << msg;
}

TEST_F(BadFile, JointNotInUrdf) {
  // A URDF copy whose left knee is renamed: the YAML's l_knee no longer matches.
  std::ifstream in(kUrdf);
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t p; (p = urdf.find("\"l_knee\"")) != std::string::npos;) urdf.replace(p, 8, "\"l_knee2\"");
  const auto urdf_path = (dir_ / "renamed.urdf").string();
  std::ofstream(urdf_path) << urdf;
  const auto msg = error_after([&](YAML::Node& r) { r["urdf"] = urdf_path; });
  EXPECT_NE(msg.find("actuators.l_knee: joint 'l_knee' is not in"), std::string::npos) << msg;
}

TEST_F(BadFile, MissingUrdf) {
  const auto msg = error_after([](YAML::Node& r) { r["urdf"] = "no_such.urdf"; });
  EXPECT_NE(msg.find("urdf: expected an existing URDF file"), std::string::npos) << msg;
}

TEST(RobotConfig, MissingYamlNamesFile) {
  try {
    load_robot_config("/nonexistent/robot.yaml");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace strider::robot
