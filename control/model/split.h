#pragma once
// Paper eq. 10 split of the floating-base dynamics: rows 0..5 are the unactuated
// floating base (M_b, h_b, J_cb^T), rows 6..nv-1 the actuated joints (M_a, h_a,
// J_ca^T). Zero-cost Eigen block views; real-time safe.
#include <Eigen/Core>

namespace strider::model {

inline constexpr int kBaseDofs = 6;  ///< u[0..5] = [w_WB_W; v_WB_W]

/// Floating-base rows (eq. 10, first line) of M (nv x nv) or h (nv): M_b = base_rows(data.M).
template <typename Derived>
auto base_rows(Eigen::MatrixBase<Derived>& X) { return X.topRows(kBaseDofs); }
template <typename Derived>
auto base_rows(const Eigen::MatrixBase<Derived>& X) { return X.topRows(kBaseDofs); }

/// Actuated rows (eq. 10, second line): M_a = actuated_rows(data.M), n_a rows.
template <typename Derived>
auto actuated_rows(Eigen::MatrixBase<Derived>& X) { return X.bottomRows(X.rows() - kBaseDofs); }
template <typename Derived>
auto actuated_rows(const Eigen::MatrixBase<Derived>& X) { return X.bottomRows(X.rows() - kBaseDofs); }

/// Base columns of a Jacobian J (k x nv): J_cb, so J_cb^T are the base rows of J^T.
template <typename Derived>
auto base_cols(const Eigen::MatrixBase<Derived>& J) { return J.leftCols(kBaseDofs); }

/// Actuated columns of a Jacobian J (k x nv): J_ca.
template <typename Derived>
auto actuated_cols(const Eigen::MatrixBase<Derived>& J) { return J.rightCols(J.cols() - kBaseDofs); }

}  // namespace strider::model
