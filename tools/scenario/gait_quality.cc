#include "tools/scenario/gait_quality.h"

#include <algorithm>

namespace strider::scenario {

void GaitQualityMeter::add(double t_s, const std::array<double, 2>& fz_N, const std::array<double, 2>& sole_z_m) {
  const bool judged = t_s >= settle_s_;
  for (int f = 0; f < 2; ++f) {
    Foot& ft = feet_[f];
    if (judged) peak_fz_N_ = std::max(peak_fz_N_, fz_N[f]);
    const bool raw = fz_N[f] > kStanceForce_N;
    if (raw == ft.stance) {
      ft.change_t_s = -1.0;
    } else if (ft.change_t_s < 0.0) {  // a change starts: an unloading may be a lift-off
      ft.change_t_s = t_s;
      if (!raw) {
        ft.lift_t_s = t_s;
        ft.apex_m = sole_z_m[f];
      }
    }
    if (!raw) ft.apex_m = std::max(ft.apex_m, sole_z_m[f]);
    if (ft.change_t_s >= 0.0 && t_s - ft.change_t_s >= kDebounce_s - 1e-9) {  // the change holds
      if (raw && ft.seen_stance && ft.change_t_s - ft.lift_t_s >= kMinSwing_s - 1e-9 && judged)
        apexes_m_.push_back(ft.apex_m);  // touchdown at change_t_s ends the swing
      ft.stance = raw;
      ft.change_t_s = -1.0;
    }
    if (ft.stance && ft.change_t_s < 0.0) ft.seen_stance = true;
  }
}

GaitQuality GaitQualityMeter::result() const {
  GaitQuality q;
  q.peak_fz_N = peak_fz_N_;
  q.swings = static_cast<int>(apexes_m_.size());
  if (apexes_m_.empty()) return q;
  std::vector<double> a = apexes_m_;
  std::sort(a.begin(), a.end());
  q.apex_min_m = a.front();
  q.apex_p50_m = a[a.size() / 2];
  return q;
}

}  // namespace strider::scenario
