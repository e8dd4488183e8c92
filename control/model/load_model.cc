// URDF -> rigid-body tree (load time only; allocates and throws freely).
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "control/model/model.h"

namespace strider::model {
namespace {

// Collects urdfdom's console_bridge messages while parsing, so a parse failure
// can be reported with urdfdom's own reason (which names the link or joint).
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

// Accumulated mass properties of one body: mass, first moment and rotational
// inertia about the body origin, all in the body frame.
struct MassAccumulator {
  double m = 0.0;
  Eigen::Vector3d mc = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_O = Eigen::Matrix3d::Zero();

  // Parallel-axis theorem: I_O = R I_com R^T + m (|c|^2 1 - c c^T).
  void add(double mass, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_com) {
    m += mass;
    mc += mass * c;
    I_O += I_com + mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
};

class TreeBuilder {
 public:
  TreeBuilder(const std::string& file, const ModelOptions& options, Model& model)
      : file_(file), options_(options), model_(model) {}

  void build(const urdf::LinkConstSharedPtr& root) {
    Body base;
    base.name = root->name;
    base.X_PJ = Eigen::Isometry3d::Identity();
    base.axis_J = Eigen::Vector3d::Zero();
    model_.bodies.push_back(base);
    mass_.emplace_back();
    visit(root, 0, Eigen::Isometry3d::Identity(), true);
    finish_bodies();
  }

  const std::set<std::string>& locked_seen() const { return locked_seen_; }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw ModelError(file_ + ": " + what); }

  bool is_locked(const std::string& joint) const {
    return std::find(options_.locked_joints.begin(), options_.locked_joints.end(), joint) !=
           options_.locked_joints.end();
  }

  void add_frame(const std::string& name, int body, const Eigen::Isometry3d& X_BF) {
    if (model_.frame_id(name) >= 0) fail("frame name '" + name + "' is used twice (link, joint or collision names)");
    model_.frames.push_back(Frame{name, body, X_BF});
  }

  // Inertial of one link, expressed in the body frame through X_BL.
  void add_inertial(const urdf::LinkConstSharedPtr& link, int body, const Eigen::Isometry3d& X_BL, bool own_body) {
    if (!link->inertial) {
      // A frame-only link welded on (fixed joint) carries no mass; a link that is
      // its own moving body must have one.
      if (own_body) fail("link '" + link->name + "': expected an <inertial> with <mass> > 0 and an inertia");
      return;
    }
    const urdf::Inertial& in = *link->inertial;
    if (!(in.mass > 0.0) || !std::isfinite(in.mass))
      fail("link '" + link->name + "': <mass> value reads as " + std::to_string(in.mass) +
           ", expected a finite number > 0");
    Eigen::Matrix3d I_L;
    I_L << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I_L, Eigen::EigenvaluesOnly);
    if (!I_L.allFinite() || !(eig.eigenvalues().minCoeff() > 0.0))
      fail("link '" + link->name + "': <inertia> is not positive definite (smallest eigenvalue " +
           std::to_string(eig.eigenvalues().minCoeff()) + " kg m^2), expected a positive-definite tensor");
    const Eigen::Isometry3d X_BI = X_BL * to_isometry(in.origin);
    mass_[body].add(in.mass, X_BI.translation(), X_BI.linear() * I_L * X_BI.linear().transpose());
  }

  void add_link_frames(const urdf::LinkConstSharedPtr& link, int body, const Eigen::Isometry3d& X_BL) {
    add_frame(link->name, body, X_BL);
    double sole_z = std::numeric_limits<double>::infinity();
    for (const auto& col : link->collision_array) {
      if (!col || col->name.empty()) continue;
      add_frame(col->name, body, X_BL * to_isometry(col->origin));
      if (col->geometry && col->geometry->type == urdf::Geometry::SPHERE) {
        const double r = static_cast<const urdf::Sphere&>(*col->geometry).radius;
        sole_z = std::min(sole_z, col->origin.position.z - r);
      }
    }
    // "<side>_foot" with contact spheres: the sole point below the link origin
    // (the ankle axis), at the lowest sphere bottom, oriented like the foot.
    const std::string suffix = "_foot";
    if (std::isfinite(sole_z) && link->name.size() > suffix.size() &&
        link->name.compare(link->name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();
      X_LS.translation().z() = sole_z;
      add_frame(link->name.substr(0, link->name.size() - suffix.size()) + "_sole", body, X_BL * X_LS);
    }
  }

  void visit(const urdf::LinkConstSharedPtr& link, int body, const Eigen::Isometry3d& X_BL, bool own_body) {
    add_inertial(link, body, X_BL, own_body);
    add_link_frames(link, body, X_BL);

    // Children in joint-name order (urdfdom keeps joints in a name-keyed map;
    // sorting makes the order explicit and independent of its internals).
    std::vector<urdf::JointSharedPtr> joints = link->child_joints;
    std::sort(joints.begin(), joints.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& joint : joints) {
      urdf::LinkConstSharedPtr child_link;
      for (const auto& c : link->child_links)
        if (c->name == joint->child_link_name) child_link = c;
      if (!child_link) fail("joint '" + joint->name + "': child link '" + joint->child_link_name + "' not found");

      const Eigen::Isometry3d X_BJ = X_BL * to_isometry(joint->parent_to_joint_origin_transform);
      const bool revolute = joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS;
      if (!revolute && joint->type != urdf::Joint::FIXED)
        fail("joint '" + joint->name + "': unsupported type, expected revolute, continuous or fixed");
      Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (revolute) {
        if (!(axis.norm() > 1e-9)) fail("joint '" + joint->name + "': <axis> is zero, expected a direction");
        axis.normalize();
      }

      if (joint->type == urdf::Joint::FIXED || is_locked(joint->name)) {
        // Welded: the child link joins this body (at the locked angle).
        Eigen::Isometry3d X_BC = X_BJ;
        if (revolute) {
          locked_seen_.insert(joint->name);
          X_BC = X_BJ * Eigen::AngleAxisd(options_.locked_position_rad, axis);
        }
        add_frame(joint->name, body, X_BC);
        visit(child_link, body, X_BC, false);
        continue;
      }

      Body b;
      b.name = child_link->name;
      b.parent = body;
      b.X_PJ = X_BJ;
      b.axis_J = axis;
      b.joint_index = model_.n_a++;
      b.joint_name = joint->name;
      model_.joint_names.push_back(joint->name);
      double lo = -std::numeric_limits<double>::infinity(), hi = -lo, vmax = hi, tmax = hi;
      if (joint->limits) {
        vmax = joint->limits->velocity > 0.0 ? joint->limits->velocity : vmax;
        tmax = joint->limits->effort > 0.0 ? joint->limits->effort : tmax;
        if (joint->type == urdf::Joint::REVOLUTE) {
          lo = joint->limits->lower;
          hi = joint->limits->upper;
        }
      }
      limits_.push_back({lo, hi, vmax, tmax});
      const int id = static_cast<int>(model_.bodies.size());
      model_.bodies.push_back(b);
      mass_.emplace_back();
      add_frame(joint->name, id, Eigen::Isometry3d::Identity());
      visit(child_link, id, Eigen::Isometry3d::Identity(), true);
    }
  }

  // Convert accumulated mass properties into CoM + inertia about the CoM.
  void finish_bodies() {
    model_.total_mass = 0.0;
    for (std::size_t i = 0; i < model_.bodies.size(); ++i) {
      Body& b = model_.bodies[i];
      const MassAccumulator& acc = mass_[i];
      if (!(acc.m > 0.0)) fail("link '" + b.name + "': body has no mass, expected an <inertial> with <mass> > 0");
      b.mass = acc.m;
      b.com_B = acc.mc / acc.m;
      b.I_com_B = acc.I_O - acc.m * (b.com_B.squaredNorm() * Eigen::Matrix3d::Identity() - b.com_B * b.com_B.transpose());
      b.I_com_B = 0.5 * (b.I_com_B + b.I_com_B.transpose());
      model_.total_mass += b.mass;
    }
    const int n = model_.n_a;
    model_.limits.q_min_rad.resize(n);
    model_.limits.q_max_rad.resize(n);
    model_.limits.qdot_max_radps.resize(n);
    model_.limits.tau_max_Nm.resize(n);
    for (int j = 0; j < n; ++j) {
      model_.limits.q_min_rad[j] = limits_[j][0];
      model_.limits.q_max_rad[j] = limits_[j][1];
      model_.limits.qdot_max_radps[j] = limits_[j][2];
      model_.limits.tau_max_Nm[j] = limits_[j][3];
    }
  }

  std::string file_;
  const ModelOptions& options_;
  Model& model_;
  std::vector<MassAccumulator> mass_;
  std::vector<std::array<double, 4>> limits_;
  std::set<std::string> locked_seen_;
};

}  // namespace

int Model::frame_id(const std::string& name) const {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == name) return static_cast<int>(i);
  return -1;
}

int Model::joint_id(const std::string& name) const {
  for (std::size_t i = 0; i < joint_names.size(); ++i)
    if (joint_names[i] == name) return static_cast<int>(i);
  return -1;
}

Model load_model(const std::string& urdf_path, const ModelOptions& options) {
  std::ifstream in(urdf_path);
  if (!in) throw ModelError(urdf_path + ": cannot open the URDF file (expected a readable file)");
  std::stringstream xml;
  xml << in.rdbuf();

  // Parse, capturing urdfdom's diagnostics instead of letting them go to stderr.
  CapturingHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(xml.str());
  console_bridge::useOutputHandler(previous);
  if (!urdf_model)
    throw ModelError(urdf_path + ": urdfdom could not parse the URDF (expected well-formed XML with a <robot> "
                     "whose links and joints are complete): " +
                     (handler.messages.empty() ? std::string("no reason given") : handler.messages));

  const urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  if (!root) throw ModelError(urdf_path + ": no root link, expected one link that is no joint's child");
  if (!options.root_link.empty() && root->name != options.root_link) {
    throw ModelError(urdf_path + ": root link is '" + root->name + "', expected the floating base '" +
                     options.root_link + "' (ModelOptions::root_link)" +
                     (urdf_model->getLink(options.root_link) ? "" : "; no link of that name exists"));
  }

  Model model;
  model.source = urdf_path;
  model.locked_joints = options.locked_joints;
  TreeBuilder builder(urdf_path, options, model);
  builder.build(root);

  for (const auto& name : options.locked_joints) {
    if (!builder.locked_seen().count(name))
      throw ModelError(urdf_path + ": locked joint '" + name +
                       "' (ModelOptions::locked_joints) is not a revolute joint of the URDF");
  }
  model.nq = 7 + model.n_a;
  model.nv = 6 + model.n_a;
  return model;
}

}  // namespace strider::model
