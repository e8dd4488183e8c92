#pragma once
// Gait quality from the plant's ground truth (never the estimator), for report.json `gait`:
// the peak vertical contact force and each swing's apex clearance. Fed at the plant's
// truth rate (SIL: every 1 ms period; HIL: the truth log's rows), since a touchdown's force
// peak lasts a few milliseconds and 100 Hz samples miss it.
//
// A foot changes between stance (vertical ground force above kStanceForce_N) and swing when the
// force has stayed on the other side of that bound for kDebounce_s; a swing is the time between
// two stances of one foot, counted if it lasts kMinSwing_s, and its apex the highest sole point
// (GroundTruth sole_z_W_m, above the floor) in it. So a toe grazing the floor mid-swing does not
// split a swing and a stance foot rocking toe to heel makes none: a shuffling gait shows as a
// low apex, not as many short swings.
#include <array>
#include <optional>
#include <vector>

namespace strider::scenario {

struct GaitQuality {
  double peak_fz_N = 0.0;                ///< largest vertical contact force of either foot after settle_s
  int swings = 0;                        ///< swings that ended after settle_s
  std::optional<double> apex_p50_m;      ///< median swing apex clearance (none: no swing)
  std::optional<double> apex_min_m;      ///< lowest swing apex clearance
};

class GaitQualityMeter {
 public:
  /// N: a foot carrying more than this is in stance (about a third of the robot's weight).
  static constexpr double kStanceForce_N = 150.0;
  static constexpr double kDebounce_s = 0.010;   ///< s, a change of contact must last this long
  static constexpr double kMinSwing_s = 0.040;   ///< s, shorter unloaded spells are not swings

  /// settle_s: samples before this time are not judged (the report's 2 s settle).
  explicit GaitQualityMeter(double settle_s = 2.0) : settle_s_(settle_s) {}

  /// One truth sample: time, vertical ground force on each foot (N) and sole height (m).
  void add(double t_s, const std::array<double, 2>& fz_N, const std::array<double, 2>& sole_z_m);

  GaitQuality result() const;

 private:
  double settle_s_;
  double peak_fz_N_ = 0.0;
  struct Foot {
    bool stance = true;         ///< debounced contact state
    bool seen_stance = false;   ///< a swing counts only after a stance
    double change_t_s = -1.0;   ///< when the raw state first differed from `stance`, -1: it does not
    double lift_t_s = 0.0;      ///< start of the unloaded spell (swing start)
    double apex_m = 0.0;        ///< highest sole point since the unloaded spell began
  };
  std::array<Foot, 2> feet_{};
  std::vector<double> apexes_m_;
};

}  // namespace strider::scenario
