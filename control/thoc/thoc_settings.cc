#include "control/thoc/thoc_settings.h"

#include <stdexcept>
#include <string>

namespace strider::thoc {
namespace {
void require(bool ok, const char* field, const char* expected) {
  if (!ok) throw std::invalid_argument(std::string("ThocSettings.") + field + ": expected " + expected);
}
}  // namespace

void validate(const ThocSettings& s) {
  require((s.kp_posture.array() >= 0).all() && (s.kd_posture.array() >= 0).all(), "kp_posture/kd_posture", ">= 0");
  require(s.kp_height >= 0 && s.kd_height >= 0, "kp_height/kd_height", ">= 0");
  require((s.kp_swing.array() >= 0).all() && (s.kd_swing.array() >= 0).all(), "kp_swing/kd_swing", ">= 0");
  require(s.mu > 0 && s.mu <= 2, "mu", "0 < mu <= 2");
  require(s.fore_aft_mu_scale > 0 && s.fore_aft_mu_scale * s.mu <= 2, "fore_aft_mu_scale", "> 0 with scale * mu <= 2");
  require(s.fz_min_N >= 0 && s.fz_max_N > s.fz_min_N, "fz_min_N/fz_max_N", "0 <= fz_min_N < fz_max_N");
  require(s.l_toe_m > 0 && s.l_heel_m > 0, "l_toe_m/l_heel_m", "> 0");
  require(s.torque_limit_fraction > 0 && s.torque_limit_fraction <= 1, "torque_limit_fraction", "in (0, 1]");
  require(s.regularization >= 0, "regularization", ">= 0");
}

}  // namespace strider::thoc
