// The model adapter on the real robot description, checked against the model's
// frame poses at another base pose and against finite differences of them.
#include "control/estimation/contact_force_estimator.h"
#include "control/estimation/leg_kinematics_adapter.h"
#include "control/model/algorithms.h"
#include "tests/support/alloc_counter.h"
#include "controller_model.h"
#include "expect_invalid_setting.h"

#include <gtest/gtest.h>

#include <random>

namespace strider::estimation::test {
namespace {

struct Pose {
  Eigen::Vector3d p_WB;
  Eigen::Matrix3d R_WB;
  Eigen::VectorXd q_a, qdot_a;
};

Pose random_pose(const model::Model& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Pose s;
  s.p_WB = {u(rng), u(rng), 0.8 + 0.1 * u(rng)};
  s.R_WB = (Eigen::AngleAxisd(u(rng), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2 * u(rng), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(0.2 * u(rng), Eigen::Vector3d::UnitX())).toRotationMatrix();
  s.q_a.resize(m.n_a);
  s.qdot_a.resize(m.n_a);
  for (int j = 0; j < m.n_a; ++j) {
    s.q_a(j) = 0.4 * u(rng);
    s.qdot_a(j) = 2.0 * u(rng);
  }
  s.q_a(m.joint_id("l_knee")) = 0.6 + 0.3 * u(rng);  // bent knees, as in walking
  s.q_a(m.joint_id("r_knee")) = 0.6 + 0.3 * u(rng);
  return s;
}

// Pose of frame F in W with the base at (p_WB, R_WB), from the model directly.
Eigen::Isometry3d frame_in_world(const model::Model& m, model::Data& d, const Pose& s, const Eigen::VectorXd& q_a,
                                 int frame) {
  Eigen::VectorXd q(m.nq), u = Eigen::VectorXd::Zero(m.nv);
  const Eigen::Quaterniond quat(s.R_WB);
  q << s.p_WB, quat.w(), quat.x(), quat.y(), quat.z(), q_a;
  model::forward_kinematics(m, d, q, u);
  return model::frame_pose(m, d, frame);
}

TEST(LegKinematicsAdapter, MatchesModelPosesAndFiniteDifferences) {
  const model::Model m = load_controller_model();
  model::Data d(m);
  LegKinematicsAdapter adapter(m);
  // Ankle axis 0.06 m above the sole (docs/model.md: ankle -0.84 m, sole -0.90 m at the zero pose).
  EXPECT_NEAR(adapter.foot_point_height_m(), 0.06, 1e-9);
  std::mt19937 rng(31);
  LegMeasurements out;
  for (int trial = 0; trial < 20; ++trial) {
    const Pose s = random_pose(m, rng);
    adapter.compute(s.q_a, s.qdot_a, s.R_WB, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), out);
    const double h = 1e-6;
    for (int i = 0; i < kNumFeet; ++i) {
      const int frame = m.frame_id(i == 0 ? "l_ankle_pitch" : "r_ankle_pitch");
      // p_WF = p_WB + R_WB p_BF_B with the base elsewhere: rigid-motion identity, rounding only.
      const Eigen::Isometry3d X = frame_in_world(m, d, s, s.q_a, frame);
      EXPECT_LT((X.translation() - (s.p_WB + s.R_WB * out.feet[i].p_BF_B)).norm(), 1e-12);
      // v_BF_B: central difference of p_BF_B along q_a + qdot_a t (O(h^2) ~ 1e-12 truncation, 1e-10 rounding).
      const Eigen::Vector3d p1 = s.R_WB.transpose() * (frame_in_world(m, d, s, s.q_a + h * s.qdot_a, frame).translation() - s.p_WB);
      const Eigen::Vector3d p0 = s.R_WB.transpose() * (frame_in_world(m, d, s, s.q_a - h * s.qdot_a, frame).translation() - s.p_WB);
      EXPECT_LT((out.feet[i].v_BF_B - (p1 - p0) / (2 * h)).norm(), 1e-7);
      // J_ca' by virtual work: column k of J_ca is d(foot position)/dq_k (linear rows) and the world-z
      // component of the foot's rotation rate (yaw row); central differences per joint.
      for (int j = 0; j < 4; ++j) {
        const int k = m.joint_id(std::string(i == 0 ? "l_" : "r_") + (j == 0 ? "hip_yaw" : j == 1 ? "hip_roll" : j == 2 ? "hip_pitch" : "knee"));
        Eigen::VectorXd qp = s.q_a, qm = s.q_a;
        qp(k) += h;
        qm(k) -= h;
        const Eigen::Isometry3d Xp = frame_in_world(m, d, s, qp, frame), Xm = frame_in_world(m, d, s, qm, frame);
        const Eigen::AngleAxisd dR(Xp.linear() * Xm.linear().transpose());
        Eigen::Vector4d col;
        col << (dR.angle() * dR.axis()).z() / (2 * h), (Xp.translation() - Xm.translation()) / (2 * h);
        EXPECT_LT((out.J_ca_T[i].row(j).transpose() - col).norm(), 1e-7) << "leg " << i << " joint " << j;
      }
    }
  }
}

TEST(LegKinematicsAdapter, ContactForceRecoveredFromModelTorques) {
  const model::Model m = load_controller_model();
  LegKinematicsAdapter adapter(m);
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  LegMeasurements out;
  ContactForceSettings cs;
  cs.damping_ratio = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Pose s = random_pose(m, rng);
    adapter.compute(s.q_a, s.qdot_a, s.R_WB, Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(1.0, 0.0, -0.1), out);
    for (int i = 0; i < kNumFeet; ++i) {
      const Eigen::Vector4d f(10 * u(rng), 50 * u(rng), 50 * u(rng), 250 + 100 * u(rng));
      // Quasi-static eq. 10 (udot = 0): tau = h_a - J_ca' f_c.
      const Eigen::Vector4d tau = out.h_a_Nm[i] - out.J_ca_T[i] * f;
      ContactForceEstimator est(cs);
      const ContactForceEstimate& e = est.update(out.J_ca_T[i], tau, out.h_a_Nm[i], 1e-3);
      // Leg J_ca' is well conditioned at bent knees (sigma_min reported); SVD solve to ~kappa eps |f|.
      EXPECT_GT(e.sigma_min, 1e-3);
      EXPECT_LT((e.f_c - f).norm(), 1e-8 * f.norm() / e.sigma_min) << trial;
    }
  }
}

TEST(LegKinematicsAdapter, ComputeDoesNotAllocate) {
  const model::Model m = load_controller_model();
  LegKinematicsAdapter adapter(m);
  std::mt19937 rng(33);
  const Pose s = random_pose(m, rng);
  LegMeasurements out;
  strider::test::AllocationGuard guard;
  adapter.compute(s.q_a, s.qdot_a, s.R_WB, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), out);
  EXPECT_EQ(guard.count(), 0u);
}

TEST(LegKinematicsAdapter, MissingJointIsNamed) {
  model::Model m = load_controller_model();
  m.joint_names[m.joint_id("r_knee")] = "renamed";
  expect_invalid_setting([&] { LegKinematicsAdapter a(m); }, "r_knee");
}

}  // namespace
}  // namespace strider::estimation::test
