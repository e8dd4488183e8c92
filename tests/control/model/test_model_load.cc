// load_model: the tree, frames and mass properties built from the URDF, and one
// test per loading error (small broken URDFs written to a temp directory).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "control/model/algorithms.h"
#include "tests/support/test_paths.h"

namespace strider::model {
namespace {

const std::string kUrdf = strider::test::source_path("config/robot/strider.urdf");

TEST(LoadModel, FullTreeMatchesTheUrdf) {
  const Model m = load_model(kUrdf);
  EXPECT_EQ(m.source, kUrdf);
  ASSERT_EQ(m.n_a, 10);
  EXPECT_EQ(m.nq, 17);
  EXPECT_EQ(m.nv, 16);
  ASSERT_EQ(m.bodies.size(), 11u);
  EXPECT_EQ(m.bodies[0].name, "base");
  EXPECT_EQ(m.bodies[0].parent, -1);
  const std::vector<std::string> order{"l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee", "l_ankle_pitch",
                                       "r_hip_yaw", "r_hip_roll", "r_hip_pitch", "r_knee", "r_ankle_pitch"};
  EXPECT_EQ(m.joint_names, order);
  for (std::size_t i = 1; i < m.bodies.size(); ++i) EXPECT_LT(m.bodies[i].parent, static_cast<int>(i));
  // URDF values (gen_urdf.py): base 31 kg with CoM 0.04 m up; legs 7 kg each.
  EXPECT_DOUBLE_EQ(m.bodies[0].mass, 31.0);
  EXPECT_NEAR(m.bodies[0].com_B.z(), 0.04, 1e-15);
  EXPECT_NEAR(m.total_mass, 45.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.limits.q_min_rad[m.joint_id("l_knee")], 0.0);
  EXPECT_DOUBLE_EQ(m.limits.q_max_rad[m.joint_id("l_knee")], 2.4);
  EXPECT_DOUBLE_EQ(m.limits.tau_max_Nm[m.joint_id("l_hip_yaw")], 80.0);
  EXPECT_DOUBLE_EQ(m.limits.qdot_max_radps[m.joint_id("l_hip_yaw")], 14.0);
  const Body& knee = m.bodies[4];
  EXPECT_EQ(knee.joint_name, "l_knee");
  EXPECT_TRUE(knee.axis_J.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(knee.X_PJ.translation().isApprox(Eigen::Vector3d(0, 0, -0.38)));
}

TEST(LoadModel, ContactAndSoleFramesAtZeroPose) {
  const Model m = load_model(kUrdf, ModelOptions{{"l_ankle_pitch", "r_ankle_pitch"}});
  Data d(m);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq), u = Eigen::VectorXd::Zero(m.nv);
  q[3] = 1.0;
  forward_kinematics(m, d, q, u);
  // Zero pose, base at the origin: hip at (0, 0.1, -0.05), hip-roll -0.03, thigh
  // and shank 0.38 each -> ankle at z = -0.84; toe sphere 0.12 ahead and 0.04
  // below the ankle, radius 0.02 -> sole at z = -0.90.
  // A copy: translation() of the temporary pose would dangle (AddressSanitizer: stack-use-after-scope).
  const auto p = [&](const char* name) -> Eigen::Vector3d { return frame_pose(m, d, m.frame_id(name)).translation(); };
  EXPECT_TRUE(p("l_ankle_pitch").isApprox(Eigen::Vector3d(0, 0.1, -0.84), 1e-12));
  EXPECT_TRUE(p("l_toe").isApprox(Eigen::Vector3d(0.12, 0.1, -0.88), 1e-12));
  EXPECT_TRUE(p("l_heel").isApprox(Eigen::Vector3d(-0.08, 0.1, -0.88), 1e-12));
  EXPECT_TRUE(p("r_sole").isApprox(Eigen::Vector3d(0, -0.1, -0.90), 1e-12));
  for (const char* name : {"base", "l_foot", "r_shank", "l_knee", "r_toe", "l_sole"}) EXPECT_GE(m.frame_id(name), 0);
  EXPECT_EQ(m.frame_id("nonexistent"), -1);
  // Locked ankles: the foot frames now ride on the shank bodies.
  EXPECT_EQ(m.bodies[m.frames[m.frame_id("l_toe")].body].name, "l_shank");
  EXPECT_EQ(m.bodies[m.frames[m.frame_id("l_ankle_pitch")].body].name, "l_shank");
}

TEST(LoadModel, LockedJointMergesMassPropertiesIntoParent) {
  // Shank 1.5 kg (CoM -0.152) + foot 0.5 kg (CoM (0.02, 0, -0.04) below the ankle at -0.38).
  const Model m = load_model(kUrdf, ModelOptions{{"l_ankle_pitch"}});
  const Body& shank = m.bodies[4];
  ASSERT_EQ(shank.name, "l_shank");
  EXPECT_NEAR(shank.mass, 2.0, 1e-15);
  const Eigen::Vector3d c(0.5 * 0.02 / 2.0, 0.0, (1.5 * -0.152 + 0.5 * -0.42) / 2.0);
  EXPECT_TRUE(shank.com_B.isApprox(c, 1e-12));
  // Parallel-axis theorem by hand for the x-x entry: sum I_xx + m (dy^2 + dz^2).
  const double Ixx = 0.018388 + 1.5 * std::pow(-0.152 - c.z(), 2) + 0.000142 + 0.5 * std::pow(-0.42 - c.z(), 2);
  EXPECT_NEAR(shank.I_com_B(0, 0), Ixx, 1e-12);
  // Locked at a nonzero angle the foot rotates about the ankle axis before merging.
  const Model bent = load_model(kUrdf, ModelOptions{{"l_ankle_pitch"}, 0.5});
  const Eigen::Vector3d foot_c = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()) * Eigen::Vector3d(0.02, 0, -0.04);
  const Eigen::Vector3d c_bent = (1.5 * Eigen::Vector3d(0, 0, -0.152) + 0.5 * (Eigen::Vector3d(0, 0, -0.38) + foot_c)) / 2;
  EXPECT_TRUE(bent.bodies[4].com_B.isApprox(c_bent, 1e-12));
}

// ---- loading errors ----------------------------------------------------------

class BrokenUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("strider_model_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& xml) {
    const std::string path = (dir_ / "robot.urdf").string();
    std::ofstream(path) << xml;
    return path;
  }

  // Expect ModelError whose message contains the file and every given fragment.
  void expect_error(const std::string& path, const std::vector<std::string>& fragments,
                    const ModelOptions& options = {}) {
    try {
      load_model(path, options);
      FAIL() << "no ModelError for " << path;
    } catch (const ModelError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      for (const auto& frag : fragments) EXPECT_NE(what.find(frag), std::string::npos) << "'" << frag << "' in: " << what;
    }
  }

  static std::string link(const std::string& name, const std::string& inertial) {
    return "<link name=\"" + name + "\">" + inertial + "</link>";
  }
  static std::string inertial(const std::string& mass = "<mass value=\"1\"/>",
                              const std::string& inertia = R"(<inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>)") {
    return "<inertial><origin xyz=\"0 0 0\"/>" + mass + inertia + "</inertial>";
  }
  static std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                           const std::string& child) {
    return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" +
           child + "\"/><origin xyz=\"0 0 -0.1\"/><axis xyz=\"0 1 0\"/>"
           "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"5\"/></joint>";
  }
  static std::string robot(const std::string& body) { return "<?xml version=\"1.0\"?><robot name=\"t\">" + body + "</robot>"; }

  std::filesystem::path dir_;
};

TEST_F(BrokenUrdf, ValidTwoLinkRobotLoads) {
  const Model m = load_model(write(robot(link("base", inertial()) + link("leg", inertial()) +
                                          joint("hinge", "revolute", "base", "leg"))));
  EXPECT_EQ(m.n_a, 1);
  EXPECT_DOUBLE_EQ(m.total_mass, 2.0);
}

TEST_F(BrokenUrdf, MissingFile) { expect_error((dir_ / "absent.urdf").string(), {"cannot open"}); }

TEST_F(BrokenUrdf, MalformedXml) { expect_error(write("<robot name=\"t\"><link name=\"base\">"), {"could not parse"}); }

TEST_F(BrokenUrdf, InertialWithoutMass) {
  // urdfdom rejects this itself; its captured reason names the link.
  expect_error(write(robot(link("base", inertial()) + link("leg", inertial("")) +
                           joint("hinge", "revolute", "base", "leg"))),
               {"leg", "mass"});
}

TEST_F(BrokenUrdf, LinkWithoutInertial) {
  expect_error(write(robot(link("base", inertial()) + link("leg", "") + joint("hinge", "revolute", "base", "leg"))),
               {"link 'leg'", "<inertial>"});
}

TEST_F(BrokenUrdf, NegativeMass) {
  expect_error(write(robot(link("base", inertial()) + link("leg", inertial("<mass value=\"-2\"/>")) +
                           joint("hinge", "revolute", "base", "leg"))),
               {"link 'leg'", "<mass>", "> 0"});
}

TEST_F(BrokenUrdf, InertiaNotPositiveDefinite) {
  expect_error(write(robot(link("base", inertial()) +
                           link("leg", inertial("<mass value=\"1\"/>",
                                                R"(<inertia ixx="0.1" ixy="0" ixz="0" iyy="-0.1" iyz="0" izz="0.1"/>)")) +
                           joint("hinge", "revolute", "base", "leg"))),
               {"link 'leg'", "positive definite"});
}

TEST_F(BrokenUrdf, UnsupportedJointType) {
  expect_error(write(robot(link("base", inertial()) + link("leg", inertial()) +
                           joint("slider", "prismatic", "base", "leg"))),
               {"joint 'slider'", "revolute"});
}

TEST_F(BrokenUrdf, UnknownLockedJoint) {
  expect_error(write(robot(link("base", inertial()) + link("leg", inertial()) +
                           joint("hinge", "revolute", "base", "leg"))),
               {"locked joint 'ankle'"}, ModelOptions{{"ankle"}});
}

TEST_F(BrokenUrdf, MissingRootLink) {
  expect_error(write(robot(link("torso", inertial()) + link("leg", inertial()) +
                           joint("hinge", "revolute", "torso", "leg"))),
               {"'torso'", "'base'", "no link of that name"});
}

TEST_F(BrokenUrdf, FixedJointMergesLikeALockedOne) {
  // The same child welded by a fixed joint or by locking a revolute joint at 0
  // must give identical mass properties and frames.
  const std::string fixed = write(robot(link("base", inertial()) + link("leg", inertial()) +
                                        joint("weld", "fixed", "base", "leg")));
  const Model a = load_model(fixed);
  const std::string hinge = (dir_ / "hinge.urdf").string();
  std::ofstream(hinge) << robot(link("base", inertial()) + link("leg", inertial()) +
                                joint("weld", "revolute", "base", "leg"));
  const Model b = load_model(hinge, ModelOptions{{"weld"}});
  ASSERT_EQ(a.n_a, 0);
  ASSERT_EQ(b.n_a, 0);
  EXPECT_DOUBLE_EQ(a.bodies[0].mass, 2.0);
  EXPECT_TRUE(a.bodies[0].com_B.isApprox(Eigen::Vector3d(0, 0, -0.05)));
  EXPECT_TRUE(a.bodies[0].I_com_B.isApprox(b.bodies[0].I_com_B));
  // Two 1 kg points 0.1 m apart about their midpoint: 2 * 1 * 0.05^2 added to I_xx.
  EXPECT_NEAR(a.bodies[0].I_com_B(0, 0), 0.2 + 2 * 0.05 * 0.05, 1e-15);
  EXPECT_EQ(a.frames[a.frame_id("leg")].body, 0);
}

}  // namespace
}  // namespace strider::model
