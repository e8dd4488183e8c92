#pragma once
// Predicted contact state of both feet over the MPC horizon (which foot is in
// stance at each predicted step). Produced by GaitScheduler::predict_contacts,
// consumed by SrbMpc (gait equality eq. 15). Plain fixed-size data, real-time safe.
#include <array>

namespace strider::gait {

/// Foot indices used throughout gait and MPC: left first, then right.
inline constexpr int kLeft = 0;
inline constexpr int kRight = 1;
inline constexpr int kNumFeet = 2;

/// Longest horizon any consumer may ask for (steps).
inline constexpr int kMaxHorizonSteps = 32;

/// stance[j][foot] is true when the foot is predicted in stance during step j
/// (time [j*dt, (j+1)*dt) from now); step 0 is the current contact state.
struct ContactSchedule {
  int steps = 0;  ///< number of valid entries, 0..kMaxHorizonSteps
  std::array<std::array<bool, kNumFeet>, kMaxHorizonSteps> stance{};

  /// Every step both feet in stance (standing), for n steps (clamped to the maximum).
  static ContactSchedule all_stance(int n) {
    ContactSchedule s;
    s.steps = n < kMaxHorizonSteps ? (n < 0 ? 0 : n) : kMaxHorizonSteps;
    for (auto& st : s.stance) st = {true, true};
    return s;
  }
};

}  // namespace strider::gait
