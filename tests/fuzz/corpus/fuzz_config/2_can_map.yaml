2# strider CAN map: bus assignment and CANopen node ids (docs/can-protocol.md).
# One CAN FD bus per leg (valves + foot motor) and a body bus for the IMU.
# Leg command COB-ID = 0x200 + group_id (a node id no device uses on that bus).
controller_node_id: 1          # controller heartbeat 0x701 on every bus

buses:
  left_leg:  {socketcan: can0, bitrate: 1000000, dbitrate: 5000000}
  right_leg: {socketcan: can1, bitrate: 1000000, dbitrate: 5000000}
  body:      {socketcan: can2, bitrate: 1000000, dbitrate: 5000000}

nodes:
  l_hip_yaw:     {bus: left_leg,  node_id: 0x11, kind: valve}
  l_hip_roll:    {bus: left_leg,  node_id: 0x12, kind: valve}
  l_hip_pitch:   {bus: left_leg,  node_id: 0x13, kind: valve}
  l_knee:        {bus: left_leg,  node_id: 0x14, kind: valve}
  l_ankle_pitch: {bus: left_leg,  node_id: 0x15, kind: foot_motor}
  r_hip_yaw:     {bus: right_leg, node_id: 0x21, kind: valve}
  r_hip_roll:    {bus: right_leg, node_id: 0x22, kind: valve}
  r_hip_pitch:   {bus: right_leg, node_id: 0x23, kind: valve}
  r_knee:        {bus: right_leg, node_id: 0x24, kind: valve}
  r_ankle_pitch: {bus: right_leg, node_id: 0x25, kind: foot_motor}
  imu:           {bus: body,      node_id: 0x31, kind: imu}

legs:
  left:  {bus: left_leg,  group_id: 0x10, valves: [l_hip_yaw, l_hip_roll, l_hip_pitch, l_knee], foot: l_ankle_pitch}
  right: {bus: right_leg, group_id: 0x20, valves: [r_hip_yaw, r_hip_roll, r_hip_pitch, r_knee], foot: r_ankle_pitch}
