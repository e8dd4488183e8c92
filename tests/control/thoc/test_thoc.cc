// THOC (paper eq. 19-32) on the controller model of config/robot/strider.urdf.
// Independent truths: the model's own RNEA for the whole-body dynamics (eq. 9),
// the cone definition (eq. 14) evaluated directly, and the torque limits.
#include <gtest/gtest.h>

#include <random>

#include "control/model/algorithms.h"
#include <algorithm>
#include "control/thoc/thoc.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/test_paths.h"

namespace strider::thoc {
namespace {

model::Model controller_model() {
  model::ModelOptions opt;
  opt.locked_joints = {"l_ankle_pitch", "r_ankle_pitch"};
  return model::load_model(test::source_path("config/robot/strider.urdf"), opt);
}

// Standing pose: knees bent, base 0.75 m; small random perturbation of the
// joints and velocities so no test depends on a symmetric special case.
void standing_state(const model::Model& m, std::mt19937& rng, Eigen::VectorXd& q, Eigen::VectorXd& u,
                    double perturb) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  q.setZero(m.nq);
  u.setZero(m.nv);
  q[2] = 0.75;
  q[3] = 1.0;  // identity quaternion (w first)
  for (const char* side : {"l_", "r_"}) {
    q[7 + m.joint_id(std::string(side) + "hip_pitch")] = -0.64;
    q[7 + m.joint_id(std::string(side) + "knee")] = 1.28;
  }
  for (int i = 0; i < m.n_a; ++i) q[7 + i] += perturb * 0.1 * U(rng);
  for (int i = 0; i < m.nv; ++i) u[i] = perturb * 0.5 * U(rng);
}

class ThocTest : public ::testing::Test {
 protected:
  ThocTest() : model(controller_model()), data(model), thoc(model, ThocSettings{}) {}
  model::Model model;
  model::Data data;
  Thoc thoc;
  std::mt19937 rng{7};

  ThocInput input(std::array<bool, 2> stance) {
    ThocInput in;
    in.stance = stance;
    const int ns = (stance[0] ? 1 : 0) + (stance[1] ? 1 : 0);
    for (int f = 0; f < 2; ++f)
      if (stance[f]) in.f_mpc[4 * f + 3] = model.total_mass * 9.81 / ns;
    in.base.z_des_m = 0.75;
    for (int f = 0; f < 2; ++f) {
      const Eigen::Isometry3d X = model::frame_pose(model, data, model.frame_id(f ? "r_ankle_pitch" : "l_ankle_pitch"));
      in.swing[f].p_W_des = X.translation() + Eigen::Vector3d(0.05, 0.0, 0.03);
    }
    return in;
  }

  // Eq. 9 with the model's RNEA: M udot + h - S' tau - J_c' f  (nv).
  Eigen::VectorXd dynamics_residual(const ThocOutput& out) {
    model::rnea(model, data, out.udot);
    Eigen::VectorXd r = data.tau;
    r.tail(model.n_a) -= out.tau_Nm;
    Eigen::MatrixXd Jc(4, model.nv);
    for (int f = 0; f < 2; ++f) {
      model::contact_jacobian(model, data, model.frame_id(f ? "r_ankle_pitch" : "l_ankle_pitch"), Jc);
      r -= Jc.transpose() * out.f_total.segment<4>(4 * f);
    }
    return r;
  }
};

TEST_F(ThocTest, SatisfiesWholeBodyDynamicsAndEq32) {
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q, u;
    standing_state(model, rng, q, u, 1.0);
    model::compute_all(model, data, q, u);
    const std::array<bool, 2> stance = {trial % 3 != 1, trial % 3 != 2};
    ThocInput in = input(stance);
    for (int f = 0; f < 2; ++f)
      if (!stance[f]) in.f_mpc.segment<4>(4 * f) << 5.0, 10.0, -20.0, 150.0;
    const ThocOutput& out = thoc.update(data, in);
    ASSERT_EQ(out.status, ThocStatus::kOk) << "trial " << trial;
    // Level 1 is an exact equality and eq. 32 closes the actuated rows, so the
    // full eq. 9 holds to solver precision (forces ~ 450 N, M ~ 1: 1e-6 N absolute).
    EXPECT_LT(dynamics_residual(out).lpNorm<Eigen::Infinity>(), 1e-6) << "trial " << trial;
    EXPECT_LT(out.level_residual[0], 1e-6);
    // Swing feet carry no force (gait, eq. 15), even with a stale MPC wrench.
    for (int f = 0; f < 2; ++f)
      if (!stance[f]) {
        EXPECT_LT(out.f_total.segment<4>(4 * f).norm(), 1e-8);
      }
  }
}

TEST_F(ThocTest, RespectsTorqueLimitsAndFrictionCone) {
  const ThocSettings& s = thoc.settings();
  // Eq. 14a-c written out directly (independent of the solver's row builder), in the foot's
  // frame: the world force rotated by hand by the stance foot's yaw (the random poses turn it).
  auto cone_violation = [&](const Eigen::Vector4d& w, int foot) {
    const Eigen::Matrix3d R = model::frame_pose(model, data, model.frame_id(foot == 0 ? "l_ankle_pitch" : "r_ankle_pitch")).linear();
    const double yaw = std::atan2(R(1, 0), R(0, 0)), c = std::cos(yaw), sn = std::sin(yaw);
    const double tz = w[0], fx = c * w[1] + sn * w[2], fy = -sn * w[1] + c * w[2], fz = w[3], mf = s.mu * fz;
    double v = std::max({s.fz_min_N - fz, fz - s.fz_max_N, std::abs(fx) - mf, std::abs(fy) - mf,
                         std::abs(tz / s.l_toe_m + fy) - mf, std::abs(-tz / s.l_heel_m + fy) - mf});
    return std::max(v, 0.0);
  };
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q, u;
    standing_state(model, rng, q, u, 1.0);
    model::compute_all(model, data, q, u);
    ThocInput in = input({true, trial % 2 == 0});
    // An MPC force that violates the cone (large lateral force): delta_f must fix it.
    in.f_mpc[2] = 0.9 * in.f_mpc[3];
    in.base.z_des_m = 0.80;  // demanding height task
    const ThocOutput& out = thoc.update(data, in);
    ASSERT_EQ(out.status, ThocStatus::kOk) << "trial " << trial << " failed level " << out.failed_level;
    for (int i = 0; i < model.n_a; ++i)
      EXPECT_LE(std::abs(out.tau_Nm[i]), model.limits.tau_max_Nm[i] + 1e-6) << model.joint_names[i];
    for (int f = 0; f < 2; ++f)
      if (in.stance[f]) {
        EXPECT_LT(cone_violation(out.f_total.segment<4>(4 * f), f), 1e-6);
      }
  }
}

TEST_F(ThocTest, ForeAftMuScaleSetsTheFxLimit) {
  // A plan with f_x = 0.8 f_z on both feet: the posture level cuts it to what keeps the pitch
  // (a few % of f_z) under the square pyramid (scale 1). With scale 0.02 (|f_x| <= 0.012 f_z)
  // the limit is below that, so the result must sit on the narrower bound: eq. 31d uses the scale.
  Eigen::VectorXd q, u;
  standing_state(model, rng, q, u, 0.0);
  model::compute_all(model, data, q, u);
  ThocInput in = input({true, true});
  for (int f = 0; f < 2; ++f) in.f_mpc[4 * f + 1] = 0.8 * in.f_mpc[4 * f + 3];
  double max_ratio[2] = {0.0, 0.0};
  const double scales[2] = {1.0, 0.02};
  for (int k = 0; k < 2; ++k) {
    ThocSettings s;
    s.fore_aft_mu_scale = scales[k];
    Thoc t(model, s);
    const ThocOutput& out = t.update(data, in);
    ASSERT_EQ(out.status, ThocStatus::kOk) << "scale " << scales[k] << " failed level " << out.failed_level;
    for (int f = 0; f < 2; ++f) {
      const Eigen::Vector4d w = out.f_total.segment<4>(4 * f);
      EXPECT_LE(std::abs(w[1]), scales[k] * s.mu * w[3] + 1e-6) << "scale " << scales[k];
      max_ratio[k] = std::max(max_ratio[k], std::abs(w[1]) / w[3]);
    }
  }
  EXPECT_GT(max_ratio[0], 0.012 + 0.005);  // the square pyramid does not bind here
  EXPECT_NEAR(max_ratio[1], 0.012, 1e-6);  // the narrow one does
}

TEST_F(ThocTest, DoubleStanceTracksBaseTaskExactly) {
  // In double support at rest the base posture/height task (4 rows) is
  // achievable with the 12 contact constraints' remaining freedom: its
  // residual must vanish, and the no-slip level too.
  Eigen::VectorXd q, u;
  standing_state(model, rng, q, u, 0.0);
  model::compute_all(model, data, q, u);
  ThocInput in = input({true, true});
  in.base.z_des_m = 0.76;
  const ThocOutput& out = thoc.update(data, in);
  ASSERT_EQ(out.status, ThocStatus::kOk);
  EXPECT_LT(out.level_residual[1], 1e-7);
  EXPECT_LT(out.level_residual[2], 1e-7);
  EXPECT_LT(out.yaw_residual, 1e-7);  // base yaw row (its own level below the swing foot)
  // Height error 1 cm with Kp = 300: commanded base z acceleration 3 m/s^2.
  EXPECT_NEAR(out.udot[5], 300.0 * 0.01, 1e-6);
}

TEST_F(ThocTest, LowerLevelsNeverDegradeHigherOnes) {
  // Changing the swing reference (level 4) wildly must not change levels 1-3.
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q, u;
    standing_state(model, rng, q, u, 1.0);
    model::compute_all(model, data, q, u);
    ThocInput in = input({true, false});
    const ThocOutput a = thoc.update(data, in);
    in.swing[1].p_W_des += Eigen::Vector3d(0.3, -0.2, 0.2);
    in.swing[1].a_W_des = Eigen::Vector3d(40, 10, -30);
    const ThocOutput b = thoc.update(data, in);
    ASSERT_EQ(a.status, ThocStatus::kOk);
    ASSERT_EQ(b.status, ThocStatus::kOk);
    for (int lvl = 0; lvl < 3; ++lvl)
      EXPECT_NEAR(a.level_residual[lvl], b.level_residual[lvl], 1e-6 * (1.0 + a.level_residual[lvl]))
          << "level " << lvl + 1;
    EXPECT_GT((a.tau_Nm - b.tau_Nm).norm(), 1e-3);  // the swing leg did react
  }
}

TEST_F(ThocTest, UpdateDoesNotAllocate) {
  Eigen::VectorXd q, u;
  standing_state(model, rng, q, u, 1.0);
  model::compute_all(model, data, q, u);
  const ThocInput in1 = input({true, false});
  const ThocInput in2 = input({true, true});
  thoc.update(data, in1);  // warm-up: first solve of each level size
  thoc.update(data, in2);
  test::AllocationGuard guard;
  thoc.update(data, in1);
  thoc.update(data, in2);
  EXPECT_EQ(guard.count(), 0u);
}

TEST_F(ThocTest, NanInputIsReportedNotPropagated) {
  Eigen::VectorXd q, u;
  standing_state(model, rng, q, u, 0.0);
  model::compute_all(model, data, q, u);
  ThocInput in = input({true, true});
  in.f_mpc[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(thoc.update(data, in).status, ThocStatus::kBadInput);
}

}  // namespace
}  // namespace strider::thoc

namespace strider::thoc {
namespace {
TEST_F(ThocTest, SingleStanceSwingTaskIsAchievable) {
  // With one foot pinned, levels 1-3 (roll, pitch, height) leave the swing
  // leg's four joints free (the stance wrench's horizontal part steers the
  // base attitude), so the swing task (level 4) is met exactly when no limit
  // binds: a gentle target keeps the yaw reaction inside the strip-foot cone.
  Eigen::VectorXd q, u;
  standing_state(model, rng, q, u, 0.0);
  model::compute_all(model, data, q, u);
  ThocInput in = input({false, true});
  const ThocOutput& out = thoc.update(data, in);
  ASSERT_EQ(out.status, ThocStatus::kOk);
  EXPECT_LT(out.level_residual[2], 1e-6);
  // Level 4 holds the swing foot and the base yaw row; the foot part must be met.
  // Here the foot error is 5 cm x, 3 cm z from rest with Kp = 900 (45 m/s^2
  // commanded): check that the foot's task-space acceleration is achieved.
  Eigen::MatrixXd J(4, model.nv);
  model::contact_jacobian(model, data, model.frame_id("l_ankle_pitch"), J);
  const Eigen::Vector3d a_foot = J.bottomRows<3>() * out.udot + model::contact_jdot_u(model, data,
                                   model.frame_id("l_ankle_pitch")).tail<3>();
  const Eigen::Vector3d a_cmd = thoc.settings().kp_swing.head<3>().cwiseProduct(Eigen::Vector3d(0.05, 0.0, 0.03));
  EXPECT_LT((a_foot - a_cmd).norm(), 1e-6 * a_cmd.norm()) << a_foot.transpose() << " vs " << a_cmd.transpose();
}
// settings.swing_yaw_with_base_yaw: the swing foot's yaw row leaves the swing level for the
// base yaw level. A base yaw error of 1.5 rad in single support asks more yaw moment than
// the stance foot's cone (eq. 14c) gives: by default the swing foot's yaw is met exactly and the
// base yaw is not; with the option the two rows are solved together (the swing hip yaw as a
// reaction wheel), so their joint residual is no larger (the level above lost a row: a larger
// null space) and the base yaw gets closer. Levels 1-3 and the swing foot's x, y, z are met in
// both. Independent check: the task accelerations from udot and the model's contact Jacobian.
TEST_F(ThocTest, SwingYawWithBaseYawTradesSwingFootYawForBaseYaw) {
  Eigen::VectorXd q, u;
  standing_state(model, rng, q, u, 0.0);
  model::compute_all(model, data, q, u);
  ThocInput in = input({false, true});
  const double yaw_err = 1.5;
  in.base.R_WB_des = Eigen::AngleAxisd(yaw_err, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const int foot = model.frame_id("l_ankle_pitch");
  Eigen::MatrixXd J(4, model.nv);
  model::contact_jacobian(model, data, foot, J);
  const Eigen::Vector4d jdot_u = model::contact_jdot_u(model, data, foot);
  const Eigen::Isometry3d X = model::frame_pose(model, data, foot);
  const double foot_yaw = std::atan2(X.linear()(1, 0), X.linear()(0, 0));
  struct Result {
    double base_err, swing_err, reported;
  };
  Result r[2];
  for (int k = 0; k < 2; ++k) {
    ThocSettings s;
    s.swing_yaw_with_base_yaw = k == 1;
    Thoc t(model, s);
    const ThocOutput& out = t.update(data, in);
    ASSERT_EQ(out.status, ThocStatus::kOk) << "option " << k << " failed level " << out.failed_level;
    EXPECT_LT(out.level_residual[2], 1e-6) << "option " << k;  // roll, pitch, height
    const Eigen::Vector4d a = J * out.udot + jdot_u;                // [yaw, x, y, z] of the swing foot
    const Eigen::Vector3d a_cmd = s.kp_swing.head<3>().cwiseProduct(in.swing[0].p_W_des - X.translation());
    EXPECT_LT((a.tail<3>() - a_cmd).norm(), 1e-6 * a_cmd.norm()) << "option " << k;
    const double base_target = s.kp_posture.z() * yaw_err, swing_target = s.kp_swing[3] * (0.0 - foot_yaw);
    r[k] = {out.udot[2] - base_target, a[0] - swing_target, out.yaw_residual};
  }
  EXPECT_LT(std::abs(r[0].swing_err), 1e-6);   // default: the swing foot's yaw met exactly ...
  EXPECT_GT(std::abs(r[0].base_err), 1.0);     // ... the base yaw not (the cone binds)
  EXPECT_NEAR(r[0].reported, std::abs(r[0].base_err), 1e-6);
  const double joint_on = std::hypot(r[1].base_err, r[1].swing_err);
  EXPECT_NEAR(r[1].reported, joint_on, 1e-6);  // the level's residual covers both rows
  EXPECT_LE(joint_on, std::hypot(r[0].base_err, r[0].swing_err) + 1e-9);
  // Measured: 31.00 -> 30.65 rad/s^2 for 3.3 rad/s^2 of swing foot yaw (the leg's yaw inertia
  // is small beside the base's: a weak lever at rest; in walking it is the swing leg's own yaw
  // reaction that the base no longer has to absorb, docs/controller.md).
  EXPECT_LT(std::abs(r[1].base_err), std::abs(r[0].base_err) - 0.1);
  EXPECT_GT(std::abs(r[1].swing_err), 0.1);
  std::printf("base yaw accel error %.2f -> %.2f rad/s^2, swing foot yaw %.2e -> %.2f rad/s^2\n", r[0].base_err,
              r[1].base_err, r[0].swing_err, r[1].swing_err);
}
}  // namespace
}  // namespace strider::thoc
