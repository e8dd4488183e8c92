#include "sim_plant/plant/truth_log.h"

#include <stdexcept>

namespace strider::plant {

TruthLog::TruthLog(const std::string& path, int decimation) : decimation_(decimation < 1 ? 1 : decimation) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error(path + ": cannot open the ground-truth log for writing");
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 16);
  // Header built with fprintf (GCC 12 warns falsely on chained std::string concatenation).
  std::fprintf(f_, "t_s,p_WB_x_m,p_WB_y_m,p_WB_z_m,quat_WB_w,quat_WB_x,quat_WB_y,quat_WB_z,"
                   "v_WB_W_x_mps,v_WB_W_y_mps,v_WB_W_z_mps,w_WB_B_x_radps,w_WB_B_y_radps,w_WB_B_z_radps");
  const char* kinds[3][2] = {{"q", "rad"}, {"qd", "rad_s"}, {"tau", "Nm"}};
  for (const auto& k : kinds) {
    for (auto j : robot::kHydraulicJointNames) std::fprintf(f_, ",%s_%.*s_%s", k[0], int(j.size()), j.data(), k[1]);
    for (auto j : robot::kFootMotorJointNames) std::fprintf(f_, ",%s_%.*s_%s", k[0], int(j.size()), j.data(), k[1]);
  }
  for (const char* kind : {"pA", "pB"})
    for (auto j : robot::kHydraulicJointNames) std::fprintf(f_, ",%s_%.*s_Pa", kind, int(j.size()), j.data());
  for (const char* foot : {"l", "r"})
    for (const char* pt : {"toe", "heel"})
      for (const char* ax : {"x", "y", "z"}) std::fprintf(f_, ",f_%s_%s_W_%s_N", foot, pt, ax);
  std::fprintf(f_, ",dist_force_W_x_N,dist_force_W_y_N,dist_force_W_z_N,dist_point_W_x_m,dist_point_W_y_m,dist_point_W_z_m");
  std::fprintf(f_, ",sole_z_l_m,sole_z_r_m\n");
}

TruthLog::~TruthLog() {
  if (f_) std::fclose(f_);
}

int TruthLog::columns() { return 14 + 3 * (kNumHydraulic + kNumAnkles) + 2 * kNumHydraulic + 12 + 6 + kNumFeet; }

void TruthLog::write(const GroundTruth& t) {
  if (count_++ % decimation_ != 0) return;
  const auto v3 = [&](const Eigen::Vector3d& v) { std::fprintf(f_, ",%.9g,%.9g,%.9g", v.x(), v.y(), v.z()); };
  std::fprintf(f_, "%.6f", t.t_s);
  v3(t.p_WB_m);
  std::fprintf(f_, ",%.9g,%.9g,%.9g,%.9g", t.quat_WB.w(), t.quat_WB.x(), t.quat_WB.y(), t.quat_WB.z());
  v3(t.v_WB_W_mps);
  v3(t.w_WB_B_radps);
  const auto joints = [&](const auto& hyd, const auto& ankle) {
    for (double x : hyd) std::fprintf(f_, ",%.9g", x);
    for (double x : ankle) std::fprintf(f_, ",%.9g", x);
  };
  joints(t.q_rad, t.ankle_q_rad);
  joints(t.qd_rad_s, t.ankle_qd_rad_s);
  joints(t.tau_Nm, t.ankle_tau_Nm);
  for (double x : t.p_A_Pa) std::fprintf(f_, ",%.9g", x);
  for (double x : t.p_B_Pa) std::fprintf(f_, ",%.9g", x);
  for (int f = 0; f < kNumFeet; ++f) {
    v3(t.f_toe_W_N[f]);
    v3(t.f_heel_W_N[f]);
  }
  v3(t.disturbance_force_W_N);
  v3(t.disturbance_point_W_m);
  std::fprintf(f_, ",%.9g,%.9g\n", t.sole_z_W_m[0], t.sole_z_W_m[1]);
}

void TruthLog::flush() { std::fflush(f_); }

}  // namespace strider::plant
