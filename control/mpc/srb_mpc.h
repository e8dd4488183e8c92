#pragma once
// Linear MPC on the single rigid body model (paper section 5.1, eq. 11-16), 100 Hz layer.
//
// Condensed QP over N_p prediction steps and N_c control moves (eq. 16a-c); moves after N_c
// are held at the last move. A foot predicted in swing at a step exerts no wrench there (its
// B columns are zero) and a move whose own step has the foot in swing is forced to zero
// (gait equality, eq. 15). Per stance foot per move: 0 <= f_z <= f_z,max (14a), friction
// pyramid (14b), strip-foot yaw cone (14c). Lifecycle: construct (allocates, sized for
// kMaxHorizon), then update() per tick: real-time safe, allocation-free, never throws.
#include <Eigen/Dense>

#include <array>
#include <cstdint>

#include "control/gait/contact_schedule.h"
#include "control/mpc/mpc_settings.h"
#include "control/mpc/srb_model.h"
#include "control/qp/dense_qp.h"

namespace strider::mpc {

/// Floating-base state in the MPC's coordinates (world W, SI).
struct SrbState {
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();  ///< ZYX Euler angles [roll, pitch, yaw]
  Eigen::Vector3d p_WB_W = Eigen::Vector3d::Zero();   ///< CoM position (m)
  Eigen::Vector3d w_WB_W = Eigen::Vector3d::Zero();   ///< angular velocity (rad/s)
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();   ///< CoM linear velocity (m/s)
};

/// Packs a state into the 13-vector [rpy, p, w, v, g].
StateVector to_state_vector(const SrbState& s, double gravity_mps2);

struct MpcInput {
  SrbState state;    ///< estimated current state x(k|t)
  SrbState desired;  ///< desired state now; X_ref integrates rpy and p with w, v over the horizon
  /// Foot contact point (ankle ground projection) in W (m): stance foot's current point,
  /// swing foot's planned foothold. Left, right.
  std::array<Eigen::Vector3d, 2> p_WF_W{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  /// Foot yaw about W z (rad), the frame of its strip-foot cone (eq. 14b-c): stance foot's
  /// present yaw, swing foot's yaw at touchdown. Left, right.
  std::array<double, 2> yaw_WF_rad{0.0, 0.0};
  gait::ContactSchedule contacts;  ///< needs contacts.steps >= N_p
};

enum class MpcStatus : std::uint8_t {
  kOk = 0,
  kBadInput,     ///< NaN/Inf in the input, schedule shorter than N_p, or invalid horizons
  kQpFailed,     ///< QP not solved (see qp_status); f_c holds the last good f_c (zeros at start)
};
const char* to_string(MpcStatus s);

struct MpcOutput {
  MpcStatus status = MpcStatus::kBadInput;
  qp::QpStatus qp_status = qp::QpStatus::kBadInput;
  InputVector f_c = InputVector::Zero();  ///< first move u(k) (eq. 16d): [tau_yaw, f] left, right (W)
  int horizon = 0;                        ///< N_p used
  std::array<StateVector, kMaxHorizon> x_pred{};  ///< x(k+1..k+N_p | t) from the solved moves
  int iterations = 0;                     ///< QP active-set iterations
  double solve_time_us = 0.0;             ///< QP solve time
  double update_time_us = 0.0;            ///< whole update (build + condense + solve)
};

/// Preallocated workspace (Model/Data split); readable for tests and telemetry.
struct MpcData {
  StateMatrix A = StateMatrix::Zero();             ///< A_k (same at every step)
  std::array<InputMatrix, kMaxHorizon> B{};        ///< B_{k+j}, j < N_p
  Eigen::MatrixXd Psi;    ///< 13 N_p x 13 (eq. 16a)
  Eigen::MatrixXd Theta;  ///< 13 N_p x 8 N_c (eq. 16a, held moves)
  Eigen::VectorXd X_ref;  ///< 13 N_p reference trajectory
  Eigen::VectorXd x0;     ///< 13, current state
  Eigen::MatrixXd H;      ///< 8 N_c square, Theta' Q Theta + R (eq. 16b); cost U'HU + G'U
  Eigen::VectorXd G;      ///< 8 N_c, 2 Theta' Q (Psi x0 - X_ref) - 2 R U_w
  Eigen::VectorXd U_w;    ///< 8 N_c input-cost reference (weight share, or 0; see MpcSettings)
  int n_p = 0, n_c = 0;

  // The matrices are allocated for kMaxHorizon; these views are the valid parts.
  auto Psi_view() const { return Psi.topRows(kStateDim * n_p); }
  auto Theta_view() const { return Theta.topLeftCorner(kStateDim * n_p, kInputDim * n_c); }
  auto X_ref_view() const { return X_ref.head(kStateDim * n_p); }
  auto H_view() const { return H.topLeftCorner(kInputDim * n_c, kInputDim * n_c); }
  auto G_view() const { return G.head(kInputDim * n_c); }
  auto U_w_view() const { return U_w.head(kInputDim * n_c); }
};

class SrbMpc {
 public:
  /// Validates settings (throws std::invalid_argument naming the field) and allocates.
  explicit SrbMpc(const MpcSettings& settings, qp::QpSettings qp_settings = {});

  /// One MPC tick: build model, condense, solve. Real-time safe (no allocation, no throw).
  const MpcOutput& update(const MpcInput& in);

  /// Change N_p, N_c at run time (1 <= N_c <= N_p <= kMaxHorizon). Returns false if out of range.
  bool set_horizons(int n_p, int n_c);

  const MpcSettings& settings() const { return settings_; }
  const MpcData& data() const { return data_; }
  const MpcOutput& output() const { return out_; }
  const qp::DenseQp& qp() const { return qp_; }

 private:
  void build_model(const MpcInput& in);
  void condense(const MpcInput& in);
  void build_constraints(const MpcInput& in);

  MpcSettings settings_;
  MpcData data_;
  qp::DenseQp qp_;
  MpcOutput out_;
};

}  // namespace strider::mpc
