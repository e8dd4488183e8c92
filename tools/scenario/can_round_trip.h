#pragma once
// SIL's stand-in for the CAN frames between the controller and the robot's nodes
// (docs/can-protocol.md): values are encoded into the frames the nodes and the
// controller send (drivers/protocol codecs, frame_table.cc scales and ranges) and
// decoded back, so the controller sees the bus's quantisation and saturation
// (e.g. joint velocity 1e-3 rad/s, pressures 500 Pa, IMU quaternion 1/32767) and
// the plant gets the commands as the nodes decode them. Counters, COB-IDs and
// timing are not modelled here (the cycle is run_sil's). Real-time safe.
#include "control/controller/stage_types.h"
#include "sim_plant/plant/plant_types.h"

namespace strider::scenario {

/// Plant sensor read-out -> TPDO1 frames (valve nodes, foot motors, IMU) -> controller frame
/// `s`, as the driver (drivers/robot/robot_bus.cc) fills it: quaternion re-normalised. A value
/// the node could not send (not finite) or the decoder rejects keeps its previous value in `s`.
void sensors_through_can(const plant::SensorReadings& r, controller::SensorFrame& s);

/// Controller output -> the two leg command frames -> what the valve nodes and foot motors
/// apply (spool set-point, desired torque, foot torque). A leg whose frame would not be sent
/// (not finite) keeps its previous values in `c`.
void command_through_can(const controller::ActuatorCommand& a, plant::ActuatorCommands& c);

}  // namespace strider::scenario
