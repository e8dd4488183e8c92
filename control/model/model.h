#pragma once
// Rigid-body tree of the robot, built once from the URDF (constant description;
// STYLE.md 1). Everything that changes per tick lives in Data (data.h).
//
// Coordinates (paper eq. 1-4, with a quaternion instead of Euler angles for the
// base orientation so the model has no singularity; Euler angles are derived):
//   q = [p_WB (3), quat_WB (w, x, y, z) (4), q_a (n_a)]           size nq = 7 + n_a
//   u = [w_WB_W (3), v_WB_W (3), qdot_a (n_a)]                      size nv = 6 + n_a
// W = world (z up), B = base link frame. w_WB_W is the base angular velocity and
// v_WB_W the velocity of the base-frame origin, both expressed in W (paper eq. 3).
// Note: MuJoCo's free joint uses qvel = [v_WB_W, w_WB_B]; tests convert.
#include <Eigen/Geometry>

#include <stdexcept>
#include <string>
#include <vector>

namespace strider::model {

/// Loading error: what() names the URDF file, the link or joint, and what was expected.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One rigid body; its joint connects it to `parent` (-1: the floating base itself).
struct Body {
  std::string name;
  int parent = -1;                     ///< index into Model::bodies, -1 for the base
  Eigen::Isometry3d X_PJ;              ///< joint frame J in parent body frame P at q_a = 0
  Eigen::Vector3d axis_J;              ///< revolute axis in J (unit)
  int joint_index = -1;                ///< index into q_a / qdot_a, -1 for base or a locked joint
  std::string joint_name;
  double mass = 0.0;                   ///< kg (with locked children merged)
  Eigen::Vector3d com_B;               ///< centre of mass in this body's frame, m
  Eigen::Matrix3d I_com_B;             ///< rotational inertia about the CoM, in this body's frame, kg m^2
};

/// A named frame rigidly attached to a body: one per URDF link (its link frame),
/// one per joint (the joint frame = child link frame; on the parent body when the
/// joint is fixed or locked), one per named collision element (its origin, e.g. the
/// toe/heel sphere centres) and "<side>_sole" for each "<side>_foot" link (the sole
/// point directly below the link origin = ankle axis, oriented like the foot).
struct Frame {
  std::string name;
  int body = 0;
  Eigen::Isometry3d X_BF;              ///< frame F in its body's frame
};

/// Actuated-joint limits from the URDF, indexed like q_a.
struct JointLimits {
  Eigen::VectorXd q_min_rad, q_max_rad, qdot_max_radps, tau_max_Nm;
};

struct ModelOptions {
  /// Joints removed from the model: held at `locked_position_rad` and their child
  /// body merged into the parent (the controller locks the passive ankles, docs/model.md).
  std::vector<std::string> locked_joints;
  double locked_position_rad = 0.0;
  std::string root_link = "base";   ///< must be the URDF's tree root; empty: accept whatever the root is
};

struct Model {
  std::string source;                  ///< URDF path it was loaded from
  std::vector<Body> bodies;            ///< bodies[0] is the base; parents precede children
  std::vector<Frame> frames;
  std::vector<std::string> joint_names;  ///< actuated/modelled joints in q_a order
  JointLimits limits;
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};  ///< m/s^2
  int n_a = 0;                         ///< modelled joints
  int nq = 7;                          ///< 7 + n_a
  int nv = 6;                          ///< 6 + n_a
  double total_mass = 0.0;             ///< kg
  std::vector<std::string> locked_joints;  ///< joints merged away (ModelOptions), for the record

  int frame_id(const std::string& name) const;   ///< -1 when absent
  int joint_id(const std::string& name) const;   ///< index in q_a, -1 when absent
};

/// Load `urdf_path` with urdfdom (set-up only: allocates, throws). Base = the root
/// link (floating); revolute/continuous joints become bodies in depth-first order
/// (children by joint name); fixed and locked joints merge the child subtree into
/// the parent (mass, CoM, parallel-axis inertia) and re-attach its frames.
/// The controller model is load_model(urdf, {{"l_ankle_pitch", "r_ankle_pitch"}}):
/// n_a = 8, contact wrench f_c = [tau_yaw, f_x, f_y, f_z] at frame "<side>_ankle_pitch"
/// (see contact_jacobian and docs/model.md for what this neglects).
/// Throws ModelError (what() names the file, the link/joint and what was expected)
/// on a missing file, bad XML (urdfdom's reason included), missing/non-positive mass,
/// non-positive-definite inertia, non-revolute/fixed joint, unknown locked joint,
/// or a root link other than ModelOptions::root_link.
Model load_model(const std::string& urdf_path, const ModelOptions& options = {});

}  // namespace strider::model
