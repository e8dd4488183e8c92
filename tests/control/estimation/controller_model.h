#pragma once
// The controller model of the real robot description (ankles locked, docs/model.md), for tests.
#include "control/model/model.h"
#include "tests/support/test_paths.h"

namespace strider::estimation::test {

inline model::Model load_controller_model() {
  return model::load_model(strider::test::source_path("config/robot/strider.urdf"),
                           model::ModelOptions{{"l_ankle_pitch", "r_ankle_pitch"}});
}

}  // namespace strider::estimation::test
