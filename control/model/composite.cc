#include "control/model/composite.h"

namespace strider::model {

void accumulate_subtrees(const Model& model, Data& data) {
  const std::size_t n = model.bodies.size();
  // Each body alone: I about p_WB = I_com + m (|r|^2 1 - r r^T) (parallel axis).
  for (std::size_t i = 0; i < n; ++i) {
    const double m = model.bodies[i].mass;
    const Eigen::Vector3d& r = data.r_com_W[i];
    data.m_sub[i] = m;
    data.mc_sub[i] = m * r;
    data.I_sub[i] = data.I_com_W[i] + m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  // Children precede nothing: parents come first in Model::bodies, so sum backwards.
  for (std::size_t i = n - 1; i > 0; --i) {
    const int p = model.bodies[i].parent;
    data.m_sub[p] += data.m_sub[i];
    data.mc_sub[p] += data.mc_sub[i];
    data.I_sub[p] += data.I_sub[i];
  }
}

}  // namespace strider::model
