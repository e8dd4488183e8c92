#pragma once
// Ground-truth CSV log for the scenario tools (docs/plant.md lists the columns):
// one header line, then one row per write() that passes the decimation, e.g.
// every 2nd 1 ms period = 500 Hz. Columns (SI, frames as in GroundTruth):
//   t_s, p_WB_{x,y,z}_m, quat_WB_{w,x,y,z}, v_WB_W_{x,y,z}_mps, w_WB_B_{x,y,z}_radps,
//   q_<joint>_rad, qd_<joint>_rad_s, tau_<joint>_Nm for the 8 hydraulic joints then 2 ankles,
//   pA_<joint>_Pa, pB_<joint>_Pa (hydraulic joints),
//   f_{l,r}_{toe,heel}_W_{x,y,z}_N, dist_force_W_{x,y,z}_N, dist_point_W_{x,y,z}_m,
//   sole_z_{l,r}_m (the foot's lowest contact-sphere point above the floor)
#include <cstdio>
#include <string>

#include "sim_plant/plant/plant_types.h"

namespace strider::plant {

class TruthLog {
 public:
  /// Opens `path` for writing (throws naming the file). Every `decimation`-th write() is kept.
  TruthLog(const std::string& path, int decimation = 2);
  ~TruthLog();
  TruthLog(const TruthLog&) = delete;
  TruthLog& operator=(const TruthLog&) = delete;

  /// Append one row (buffered file IO: not for a hard real-time thread).
  void write(const GroundTruth& t);
  /// Flush to disk.
  void flush();
  /// Number of columns per row.
  static int columns();

 private:
  std::FILE* f_ = nullptr;
  int decimation_, count_ = 0;
};

}  // namespace strider::plant
