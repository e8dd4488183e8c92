#pragma once
// Generalised-momentum observer of one leg's external joint torque (docs/estimation.md §3).
// The leg's actuated rows of eq. 9-10, M_a udot + h_a = tau + J_ca' f_c, written with the leg's
// generalised momentum p_a = M_a u (M_a: the leg's 4 rows of the floating-base mass matrix, u
// the whole velocity, base included) as
//   J_ca' f_c = d/dt(p_a) - Mdot_a u + h_a - tau,
// need no joint acceleration. Discretised with backward differences,
//   d/dt(p_a) - Mdot_a u ~ ((p_a,k - p_a,k-1) - (M_a,k - M_a,k-1) u_k) / dt = M_a,k-1 (u_k - u_k-1) / dt,
// and the observer's first-order lag (bandwidth K, 1/s) gives
//   r_k = r_{k-1} + alpha (y_k - r_{k-1}),  alpha = 1 - exp(-K dt),
//   y_k = M_a,k-1 (u_k - u_k-1) / dt + h_a,k - tau_k.
// Unlike the quasi-static estimate (tau_model = h_a) it does not read a swinging leg's own
// inertia, nor the coupling to the base's acceleration, as a contact force; K trades the
// noise of the differenced velocities against detection delay (a step is at 63 % after 1/K).
// Lifecycle: construct with nv; reset() on start-up; update() per servo tick: real-time safe
// (no allocation after construction, no throw).
#include <Eigen/Core>

namespace strider::estimation {

class LegMomentumObserver {
 public:
  using LegRows = Eigen::Matrix<double, 4, Eigen::Dynamic>;

  /// nv: the model's velocity dimension; gain_per_s: K (1/s), > 0 and finite. Throws
  /// std::invalid_argument naming the parameter otherwise.
  LegMomentumObserver(int nv, double gain_per_s);

  /// Forget the history: the next update() only initialises (its residual is zero).
  void reset();

  /// M_a: 4 x nv (the leg's rows of M); u: nv; h_a, tau_Nm: 4 (N m); dt_s > 0. Returns the
  /// residual r (N m, an estimate of J_ca' f_c on the leg's joints). Inputs of the wrong size or
  /// a non-positive dt keep the previous residual. Real-time safe.
  const Eigen::Vector4d& update(const Eigen::Ref<const LegRows>& M_a, const Eigen::Ref<const Eigen::VectorXd>& u,
                                const Eigen::Vector4d& h_a, const Eigen::Vector4d& tau_Nm, double dt_s);

  const Eigen::Vector4d& residual() const { return r_; }
  double gain_per_s() const { return gain_per_s_; }

 private:
  double gain_per_s_;
  LegRows M_prev_;
  Eigen::VectorXd u_prev_;
  Eigen::VectorXd du_;  ///< workspace: (u_k - u_k-1) / dt
  Eigen::Vector4d r_ = Eigen::Vector4d::Zero();
  bool initialised_ = false;
};

}  // namespace strider::estimation
