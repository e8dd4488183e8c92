#pragma once
// Goldfarb-Idnani dual active-set method (Goldfarb & Idnani 1983) for a strictly convex QP
//
//   minimise 1/2 w' G w + a' w   subject to  lo_i <= N_i w <= hi_i   (i < m, +-inf allowed)
//
// with G positive definite (DenseQp passes its regularised reduced Hessian). Keeps
// J = L^-T Q and the upper-triangular R of the active normals (J' N_A = [R; 0]) and updates
// them by Givens rotations on every add/drop. Internal building block of DenseQp; all
// storage is allocated in the constructor, every other call is real-time safe.
#include <Eigen/Dense>

namespace strider::qp {

class DualActiveSet {
 public:
  enum class Outcome { kOptimal, kInfeasible, kIterationLimit };

  DualActiveSet(int max_n, int max_m);

  /// Set the dimensions; clears the active set. Returns the block to fill with the rows N_i.
  Eigen::Block<Eigen::MatrixXd> resize(int n, int m);
  Eigen::Block<Eigen::MatrixXd> N() { return N_.topLeftCorner(m_, n_); }  ///< m x n constraint rows
  Eigen::VectorBlock<Eigen::VectorXd> lo() { return lo_.head(m_); }   ///< m lower limits
  Eigen::VectorBlock<Eigen::VectorXd> hi() { return hi_.head(m_); }   ///< m upper limits

  /// Cholesky-factor G (n x n) and reset the active set. False if G is not positive definite.
  bool factor(const Eigen::Ref<const Eigen::MatrixXd>& G);

  /// Clear the active set (keeps the factor of G).
  void clear_active();
  /// Try to put row i on the given side (+1 lower, -1 upper) into the active set (warm start).
  /// Skipped (returns false) if already active, that limit is infinite, or the row is linearly
  /// dependent on the active rows.
  bool push_active(int i, int side);

  /// Solve for the linear term a (n), starting from the current active set: the minimiser on
  /// that set is recomputed, rows with negative multipliers dropped, then dual iterations run
  /// until every row holds within tol (scaled by the row norm). iterations counts adds+drops.
  Outcome solve(const Eigen::Ref<const Eigen::VectorXd>& a, int max_iterations, double tol, int& iterations);

  const Eigen::VectorBlock<const Eigen::VectorXd> w() const { return w_.head(n_); }  ///< solution (n)
  int active_count() const { return q_; }
  int active_row(int k) const { return active_(k); }    ///< row index of the k-th active row
  int active_side(int k) const { return side_(k); }     ///< +1: lower limit active, -1: upper
  double active_multiplier(int k) const { return u_(k); }  ///< >= 0 at an optimum

 private:
  void normal(int i, int side, Eigen::Ref<Eigen::VectorXd> out) const;  // side * N_i'
  double limit(int i, int side) const { return side > 0 ? lo_(i) : -hi_(i); }
  void add_column();      // append d_ (= J' n) as a new active column
  void drop(int k);       // remove the k-th active row
  void primal_dual_from_active(const Eigen::Ref<const Eigen::VectorXd>& a);
  void step_directions(); // z_ = J2 d2, r_ = R^-1 d1 from d_

  int n_ = 0, m_ = 0, q_ = 0;
  Eigen::MatrixXd N_, J_, R_, L_;
  Eigen::VectorXd lo_, hi_, row_norm_, w_, u_, d_, z_, r_, np_, tmp_;
  Eigen::VectorXi active_, side_, state_;  // state_(i): 0 inactive, +1/-1 active side
};

}  // namespace strider::qp
