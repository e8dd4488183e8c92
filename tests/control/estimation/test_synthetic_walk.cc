// The synthetic truth is itself checked before the estimator is judged on it:
// its analytic derivatives must match central finite differences.
#include "synthetic_walk.h"

#include <gtest/gtest.h>

namespace strider::estimation::test {
namespace {

// Log map of a rotation matrix, for the finite-difference angular velocity.
Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

TEST(SyntheticWalk, AnalyticDerivativesMatchFiniteDifferences) {
  const SyntheticWalk walk;
  const double h = 1e-6;
  // Central differences have O(h^2) truncation (~1e-10 here) and ~1e-16/h = 1e-10 rounding:
  // 1e-6 leaves a wide margin while catching any wrong analytic term (those are O(0.1-10)).
  for (double t : {0.07, 0.41, 1.33, 2.9}) {
    const Truth x0 = walk.truth(t - h), x = walk.truth(t), x1 = walk.truth(t + h);
    EXPECT_LT((x.v_WB_W - (x1.p_WB - x0.p_WB) / (2 * h)).norm(), 1e-6) << t;
    EXPECT_LT((x.a_WB_W - (x1.v_WB_W - x0.v_WB_W) / (2 * h)).norm(), 1e-6) << t;
    const Eigen::Vector3d w_fd = log_so3(x1.R_WB * x0.R_WB.transpose()) / (2 * h);
    EXPECT_LT((x.w_WB_W - w_fd).norm(), 1e-6) << t;
    for (int i = 0; i < kNumFeet; ++i) {
      if (x0.stance[i] != x1.stance[i]) continue;  // derivative undefined across a phase switch
      EXPECT_LT((x.v_WF_W[i] - (x1.p_WF[i] - x0.p_WF[i]) / (2 * h)).norm(), 1e-6) << t << " foot " << i;
    }
  }
}

TEST(SyntheticWalk, FeetAlternateAndStanceFeetDoNotMove) {
  const SyntheticWalk walk;
  int single_support = 0, double_support = 0;
  for (int k = 0; k < 3000; ++k) {
    const Truth x = walk.truth(k * 1e-3);
    const int n = int(x.stance[0]) + int(x.stance[1]);
    EXPECT_GE(n, 1);  // walking gait: never a flight phase
    single_support += n == 1;
    double_support += n == 2;
    for (int i = 0; i < kNumFeet; ++i) {
      if (x.stance[i]) {
        EXPECT_EQ(x.v_WF_W[i].norm(), 0.0);
        EXPECT_EQ(x.p_WF[i].z(), 0.0);
      }
    }
  }
  // Per 0.3 s step: 0.25 s single support, 0.05 s double support.
  EXPECT_NEAR(single_support, 2500, 10);
  EXPECT_NEAR(double_support, 500, 10);
}

}  // namespace
}  // namespace strider::estimation::test
