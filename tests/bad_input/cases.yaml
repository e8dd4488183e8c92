# The bad-input suite (issue 13): broken config, robot YAML, URDF, CAN map and scenario files.
# Each case names a loader and is either
#   base: a shipped file (path from the source root) with edits [{after, replace, with}]: the
#         first `replace` found after the first `after` ("" = from the start) becomes `with`, or
#   text: the whole file.
# The broken file is written into a fresh directory, under the base file's name (or `file:`),
# beside links to the base file's siblings, so the shipped relative paths still resolve.
# `expect` is the loader's whole message after "FILE: " ("..." at the end: a prefix of it).
# Loaders: daemon (striderd.yaml), robot (robot YAML), controller (controller settings),
# can_map, scenario (strider-scenario), plant_scenario (strider-plant --scenario),
# urdf (the controller's model), urdf_mujoco (the plant's MuJoCo model).
cases:
  # ---- striderd.yaml ---------------------------------------------------------------------------
  - name: daemon_empty_file
    loader: daemon
    text: ""
    expect: "robot: missing (required)"
  - name: daemon_top_level_list
    loader: daemon
    text: "- robot\n- controller\n"
    expect: "<root>: expected a mapping, got a list"
  - name: daemon_tab_indentation
    loader: daemon
    base: config/striderd.yaml
    edits: [{after: "threads:", replace: "\n  servo:", with: "\n\tservo:"}]
    expect: "cannot parse: line ..."
  - name: daemon_duplicate_key
    loader: daemon
    base: config/striderd.yaml
    edits: [{after: "", replace: "clock:", with: "clock: lockstep\nclock:"}]
    expect: "clock: duplicate key"
  - name: daemon_negative_period
    loader: daemon
    base: config/striderd.yaml
    edits: [{after: "  servo:", replace: "period_s: 0.001", with: "period_s: -0.001"}]
    expect: "threads.servo.period_s: expected a servo period in [0.0005, 0.005] s, got -0.001"
  - name: daemon_cpu_out_of_range
    loader: daemon
    base: config/striderd.yaml
    edits: [{after: "  servo:", replace: "cpu: -1", with: "cpu: 4096"}]
    expect: "threads.servo.cpu: expected an integer in -1..1023, got 4096"
  - name: daemon_missing_can_map
    loader: daemon
    base: config/striderd.yaml
    edits: [{after: "can_map:", replace: "can/can_map.yaml", with: "can/nope.yaml"}]
    expect: "can_map: expected an existing CAN map file, got {dir}/can/nope.yaml (no such file)"
  # ---- robot YAML ------------------------------------------------------------------------------
  - name: robot_missing_urdf_key
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "", replace: "urdf: strider.urdf\n", with: ""}]
    expect: "urdf: missing (required)"
  - name: robot_urdf_not_found
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "", replace: "urdf: strider.urdf", with: "urdf: other.urdf"}]
    expect: "urdf: expected an existing URDF file, got {dir}/other.urdf (no such file)"
  - name: robot_supply_pressure_nan
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "l_hip_yaw:", replace: "supply_pressure_Pa: 21.0e6", with: "supply_pressure_Pa: .nan"}]
    expect: "actuators.l_hip_yaw.supply_pressure_Pa: expected a supply pressure in [1e6, 5e7] Pa, got .nan"
  - name: robot_bulk_modulus_inf
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "l_hip_roll:", replace: "bulk_modulus_Pa: 1.2e9", with: "bulk_modulus_Pa: .inf"}]
    expect: "actuators.l_hip_roll.bulk_modulus_Pa: expected an oil bulk modulus in [1e8, 3e9] Pa, got .inf"
  - name: robot_bore_negative
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "l_knee:", replace: "bore_m: 0.028", with: "bore_m: -0.028"}]
    expect: "actuators.l_knee.cylinder.bore_m: expected a number > 0 (m), got -0.028"
  - name: robot_valve_order_text
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "l_hip_yaw:", replace: "order: 2", with: "order: second"}]
    expect: "actuators.l_hip_yaw.valve.order: expected an integer in 1..2, got 'second'"
  - name: robot_unknown_actuator_key
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "l_hip_yaw:", replace: "ideal_time_constant_s:", with: "ideal_time_constant: 0.005\n    ideal_time_constant_s:"}]
    expect: "actuators.l_hip_yaw.ideal_time_constant: unknown key (expected one of: supply_pressure_Pa,..."
  - name: robot_actuator_for_passive_joint
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "", replace: "  r_knee: *knee", with: "  r_knee: *knee\n  r_ankle_pitch: *knee"}]
    expect: "actuators.r_ankle_pitch: unknown key (expected one of: l_hip_yaw, l_hip_roll, l_hip_pitch, l_knee,..."
  - name: robot_missing_foot_motor
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "foot_motors:", replace: "  r_ankle_pitch: *foot_motor\n", with: ""}]
    expect: "foot_motors.r_ankle_pitch: missing (required)"
  - name: robot_sensor_rate_zero
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "joint_encoder:", replace: "rate_Hz: 1000.0", with: "rate_Hz: 0"}]
    expect: "sensors.joint_encoder.rate_Hz: expected a sample rate in [1, 1e5] Hz, got 0"
  - name: robot_pressure_range_inverted
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "pressure:", replace: "max_Pa: 25.0e6", with: "max_Pa: -1.0"}]
    expect: "sensors.pressure.max_Pa: expected a number > 0 (Pa), got -1.0"
  - name: robot_servo_gain_list
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "servo_law:", replace: "integrator_limit: 0.2", with: "integrator_limit: [0.2]"}]
    expect: "servo_law.integrator_limit: expected a spool bound in [0, 1], got a list"
  - name: robot_malformed_flow_mapping
    loader: robot
    base: config/robot/strider.yaml
    edits: [{after: "l_hip_yaw:", replace: "cylinder: {bore_m: 0.020,", with: "cylinder: {bore_m: 0.020"}]
    expect: "cannot parse: line 20, column 35: end of map flow not found"
  # ---- controller settings ---------------------------------------------------------------------
  - name: controller_unknown_lower_layer
    loader: controller
    text: "lower_layer: vmc\n"
    expect: "lower_layer: expected mpc_thoc | lmpc, got 'vmc'"
  - name: controller_unknown_key
    loader: controller
    text: "mpc:\n  horizon: 3\n"
    expect: "mpc.horizon: unknown key (expected one of: dt_s, horizon_prediction, horizon_control, mass_kg,..."
  - name: controller_mu_nan
    loader: controller
    text: "mpc:\n  mu: .nan\n"
    expect: "mpc.mu: expected a finite number > 0, got .nan"
  - name: controller_q_diag_short
    loader: controller
    text: "mpc:\n  q_diag: [1, 2, 3]\n"
    expect: "mpc.q_diag: expected a list of 13 numbers (each a finite number >= 0), got 3 elements"
  - name: controller_divider_zero
    loader: controller
    text: "thoc_divider: 0\n"
    expect: "thoc_divider: expected an integer in 1..1000, got 0"
  - name: controller_bool_as_number
    loader: controller
    text: "plan_next_while_swinging: 1\n"
    expect: "plan_next_while_swinging: expected true or false, got '1'"
  - name: controller_unclosed_flow_mapping
    loader: controller
    text: "mpc: {mu: 0.6\n"
    expect: "cannot parse: line ..."
  # ---- CAN map ---------------------------------------------------------------------------------
  - name: can_map_node_id_out_of_range
    loader: can_map
    base: config/can/can_map.yaml
    edits: [{after: "l_knee:", replace: "node_id: 0x14", with: "node_id: 0x80"}]
    expect: "nodes.l_knee.node_id: expected an integer in 1..127, got 0x80"
  - name: can_map_duplicate_node_id
    loader: can_map
    base: config/can/can_map.yaml
    edits: [{after: "l_knee:", replace: "node_id: 0x14", with: "node_id: 0x13"}]
    expect: "nodes.l_knee.node_id: duplicate node id 19 on bus 'left_leg'"
  - name: can_map_unknown_bus
    loader: can_map
    base: config/can/can_map.yaml
    edits: [{after: "l_knee:", replace: "bus: left_leg", with: "bus: tail"}]
    expect: "nodes.l_knee.bus: expected left_leg | right_leg | body, got 'tail'"
  - name: can_map_unknown_kind
    loader: can_map
    base: config/can/can_map.yaml
    edits: [{after: "imu:", replace: "kind: imu", with: "kind: lidar"}]
    expect: "nodes.imu.kind: expected valve | foot_motor | imu, got 'lidar'"
  - name: can_map_bitrate_text
    loader: can_map
    base: config/can/can_map.yaml
    edits: [{after: "body:", replace: "bitrate: 1000000", with: "bitrate: fast"}]
    expect: "buses.body.bitrate: expected an integer in 10000..1000000, got 'fast'"
  - name: can_map_leg_valve_missing
    loader: can_map
    base: config/can/can_map.yaml
    edits: [{after: "left:", replace: "l_knee]", with: "l_kneee]"}]
    expect: "legs.left.valves[3]: expected a node of the map, got 'l_kneee'"
  - name: can_map_missing_legs
    loader: can_map
    base: config/can/can_map.yaml
    edits: [{after: "", replace: "legs:", with: "limbs:"}]
    expect: "legs: missing (required)"
  # ---- scenario (strider-scenario) -------------------------------------------------------------
  - name: scenario_missing_duration
    loader: scenario
    base: config/scenarios/paper_case_b.yaml
    edits: [{after: "", replace: "duration_s: 12.0\n", with: ""}]
    expect: "duration_s: missing (required)"
  - name: scenario_command_time_backwards
    loader: scenario
    base: config/scenarios/paper_case_b.yaml
    edits: [{after: "command:", replace: "{t: 2.5,", with: "{t: -2.5,"}]
    expect: "command[1].t: expected a time in [0, 3600] s, got -2.5"
  - name: scenario_unknown_shape
    loader: scenario
    base: config/scenarios/paper_case_b.yaml
    edits: [{after: "command:", replace: "shape: quintic", with: "shape: cubic_spline"}]
    expect: "command[1].shape: expected step | linear | quintic, got 'cubic_spline'"
  - name: scenario_vx_inf
    loader: scenario
    base: config/scenarios/paper_case_b.yaml
    edits: [{after: "command:", replace: "vx: 1.0,", with: "vx: .inf,"}]
    expect: "command[1].vx: expected a number in [-4, 4] m/s, got .inf"
  - name: scenario_unknown_controller
    loader: scenario
    base: config/scenarios/paper_case_b.yaml
    edits: [{after: "", replace: "controller: mpc_thoc", with: "controller: nmpc"}]
    expect: "controller: expected mpc_thoc | lmpc, got 'nmpc'"
  - name: scenario_command_not_a_list
    loader: scenario
    text: "name: x\nduration_s: 1.0\ncommand: {t: 0.0, vx: 0.0}\n"
    expect: "command: expected a list, got a mapping"
  # ---- scenario, the plant's part (strider-plant --scenario) -----------------------------------
  - name: plant_force_two_components
    loader: plant_scenario
    base: config/scenarios/paper_case_b.yaml
    edits: [{after: "disturbances:", replace: "force_N: [60, 0, 0]", with: "force_N: [60, 0]"}]
    expect: "disturbances[0].force_N: expected a list of 3 numbers (each a force component in [-5000, 5000] N),..."
  - name: plant_push_ends_before_it_starts
    loader: plant_scenario
    base: config/scenarios/paper_case_b.yaml
    edits: [{after: "disturbances:", replace: "t1: 4.0", with: "t1: 3.0"}]
    expect: "disturbances[0].t1: expected an end time > t0 (s), got 3.0"
  - name: plant_unknown_actuator
    loader: plant_scenario
    base: config/scenarios/paper_case_b.yaml
    edits: [{after: "plant:", replace: "actuator: hydraulic", with: "actuator: pneumatic"}]
    expect: "plant.actuator: expected hydraulic | ideal, got 'pneumatic'"
  - name: plant_friction_zero
    loader: plant_scenario
    text: "plant:\n  friction: 0.0\n"
    expect: "plant.friction: expected a friction coefficient in (0, 2], got 0.0"
  - name: plant_force_nan
    loader: plant_scenario
    text: "disturbances:\n  - {t0: 1.0, t1: 1.5, force_N: [.nan, 0, 0]}\n"
    expect: "disturbances[0].force_N[0]: expected a force component in [-5000, 5000] N, got .nan"
  # ---- URDF (the controller's model and the plant's MuJoCo model) ------------------------------
  - name: urdf_not_xml
    loader: urdf
    text: "robot: strider\n"
    expect: "urdfdom could not parse the URDF (expected well-formed XML with a <robot> whose links and joints..."
  - name: urdf_truncated
    loader: urdf
    base: config/robot/strider.urdf
    edits: [{after: "l_hip_roll", replace: "</joint>", with: ""}]
    expect: "urdfdom could not parse the URDF (expected well-formed XML with a <robot> whose links and joints..."
  - name: urdf_mass_nan
    loader: urdf
    base: config/robot/strider.urdf
    edits: [{after: "", replace: "<mass value=\"31.0000\"/>", with: "<mass value=\"nan\"/>"}]
    expect: "link 'base': <mass> value reads as 0.000000, expected a finite number > 0"
  - name: urdf_negative_mass
    loader: urdf
    base: config/robot/strider.urdf
    edits: [{after: "", replace: "<mass value=\"31.0000\"/>", with: "<mass value=\"-31.0\"/>"}]
    expect: "link 'base': <mass> value reads as -31.000000, expected a finite number > 0"
  - name: urdf_joint_limit_text
    loader: urdf
    base: config/robot/strider.urdf
    edits: [{after: "l_hip_yaw", replace: "lower=\"-0.5000\"", with: "lower=\"low\""}]
    expect: "urdfdom could not parse the URDF (expected well-formed XML with a <robot> whose links and joints..."
  - name: urdf_mujoco_not_xml
    loader: urdf_mujoco
    text: "robot: strider\n"
    expect: "MuJoCo could not load the URDF (expected a URDF XML file): XML parse error 8: Error=XML_ERROR_PARSING_TEXT..."
  - name: urdf_mujoco_mass_nan
    loader: urdf_mujoco
    base: config/robot/strider.urdf
    edits: [{after: "", replace: "<mass value=\"31.0000\"/>", with: "<mass value=\"nan\"/>"}]
    expect: "MuJoCo rejected the floating-base model: Error: mass and inertia of moving bodies must be larger than mjMINVAL Object name = base..."

