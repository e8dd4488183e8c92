#pragma once
// Subtree (composite) mass properties about p_WB, world axes, shared by the
// CRBA and the CoM Jacobian. Real-time safe; needs forward_kinematics.
#include "control/model/data.h"
#include "control/model/model.h"

namespace strider::model {

/// data.m_sub, data.mc_sub (first moment about p_WB) and data.I_sub (inertia about p_WB) of every subtree.
void accumulate_subtrees(const Model& model, Data& data);

}  // namespace strider::model
