#pragma once
// Loads the robot URDF into MuJoCo as a floating-base model.
//
// MuJoCo 2.2.2 compiles a URDF with its root link welded to the world. We
// compile it once, save the equivalent MJCF, give the root body a free joint
// (qpos = [p_WB (3), quat_WB (w,x,y,z)], qvel = [v_WB_W (3), w_WB_B (3)]) and
// splice in the caller's extra world elements (floor, lights) and options,
// then compile again. The URDF stays the single robot description.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace strider::plant {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// What to add around the robot when compiling. Strings are raw MJCF fragments.
struct FloatingModelOptions {
  std::string option_xml;      ///< e.g. R"(<option timestep="0.0005" integrator="implicit"/>)"
  std::string world_xml;       ///< children of <worldbody>, e.g. a floor plane
  std::string default_xml;     ///< children of <default>, e.g. geom contact settings
  std::string free_joint_name = "root";
};

/// Compile `urdf_path` with a free joint on its root link.
/// Throws std::runtime_error naming the file and MuJoCo's message on failure.
MjModelPtr load_floating_model(const std::string& urdf_path, const FloatingModelOptions& options = {});

}  // namespace strider::plant
