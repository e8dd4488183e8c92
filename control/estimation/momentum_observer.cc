#include "control/estimation/momentum_observer.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace strider::estimation {

LegMomentumObserver::LegMomentumObserver(int nv, double gain_per_s) : gain_per_s_(gain_per_s) {
  if (nv < 1) throw std::invalid_argument("LegMomentumObserver: nv must be >= 1, got " + std::to_string(nv));
  if (!(std::isfinite(gain_per_s) && gain_per_s > 0.0))
    throw std::invalid_argument("LegMomentumObserver: gain_per_s must be a finite number > 0, got " +
                                std::to_string(gain_per_s));
  M_prev_.setZero(4, nv);
  u_prev_.setZero(nv);
  du_.setZero(nv);
}

void LegMomentumObserver::reset() {
  r_.setZero();
  u_prev_.setZero();
  M_prev_.setZero();
  initialised_ = false;
}

const Eigen::Vector4d& LegMomentumObserver::update(const Eigen::Ref<const LegRows>& M_a,
                                                   const Eigen::Ref<const Eigen::VectorXd>& u,
                                                   const Eigen::Vector4d& h_a, const Eigen::Vector4d& tau_Nm,
                                                   double dt_s) {
  if (M_a.cols() != M_prev_.cols() || u.size() != M_prev_.cols() || !(dt_s > 0.0) || !std::isfinite(dt_s))
    return r_;
  if (initialised_) {
    // d/dt(M_a u) - Mdot_a u by backward differences: M_a,k-1 (u_k - u_k-1) / dt.
    Eigen::Vector4d y = h_a - tau_Nm;
    du_ = (u - u_prev_) / dt_s;
    y.noalias() += M_prev_ * du_;
    if (y.allFinite()) r_ += (1.0 - std::exp(-gain_per_s_ * dt_s)) * (y - r_);
  }
  u_prev_ = u;
  M_prev_ = M_a;
  initialised_ = true;
  return r_;
}

}  // namespace strider::estimation
