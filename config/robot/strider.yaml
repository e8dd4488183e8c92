# strider robot parameters that URDF cannot hold. SI units (Pa, m, m^3, s, N).
# Read by strider::robot::load_robot_config() (control/robot/load_robot_config.h);
# every key is required and unknown keys are errors. The sizing arithmetic is in
# docs/robot.md. Left and right legs share one actuator design (YAML anchors).
urdf: strider.urdf

standing:
  base_height_m: 0.75          # plant reset pose: feet flat, knees bent

# ---- hydraulic actuators, one per active joint --------------------------------
# linkage: two-pivot slider-crank, L(q) = sqrt(a^2 + b^2 - 2ab cos(phi0 + dir*q)),
# moment arm r = dL/dq; piston x = L - retracted_length_m, must stay in [0, stroke].
actuators:
  l_hip_yaw: &hip_yaw
    supply_pressure_Pa: 21.0e6
    return_pressure_Pa: 0.5e6
    bulk_modulus_Pa: 1.2e9       # mineral oil 1.5 GPa, softened by hose compliance
    line_volume_m3: 4.0e-6       # manifold-mounted valve, short drillings
    leakage_m3_s_Pa: 2.0e-13     # across the piston seal: 0.25 L/min at 21 MPa
    cylinder: {bore_m: 0.020, rod_m: 0.010, stroke_m: 0.040, dead_volume_m3: 1.0e-6}
    linkage: {base_pivot_m: 0.120, rod_pivot_m: 0.035, angle_offset_rad: 1.5708, direction: 1, retracted_length_m: 0.105}
    valve:
      rated_flow_m3_s: 1.667e-4      # 10 L/min per edge at 3.5 MPa per edge (70 bar valve drop)
      rated_pressure_drop_Pa: 3.5e6
      rated_current_mA: 10.0
      bandwidth_Hz: 200.0
      damping_ratio: 0.7
      order: 2
      underlap: 0.002
      laminar_pressure_Pa: 1.0e5
    friction: {viscous_N_s_m: 300.0, coulomb_N: 40.0, coulomb_velocity_m_s: 0.005}
    ideal_time_constant_s: 0.005
  l_hip_roll: &hip_roll
    supply_pressure_Pa: 21.0e6
    return_pressure_Pa: 0.5e6
    bulk_modulus_Pa: 1.2e9
    line_volume_m3: 4.0e-6
    leakage_m3_s_Pa: 2.0e-13
    cylinder: {bore_m: 0.025, rod_m: 0.010, stroke_m: 0.050, dead_volume_m3: 1.0e-6}
    linkage: {base_pivot_m: 0.160, rod_pivot_m: 0.045, angle_offset_rad: 1.5708, direction: 1, retracted_length_m: 0.141}
    valve: &valve_15
      rated_flow_m3_s: 2.5e-4        # 15 L/min per edge at 3.5 MPa per edge
      rated_pressure_drop_Pa: 3.5e6
      rated_current_mA: 10.0
      bandwidth_Hz: 200.0
      damping_ratio: 0.7
      order: 2
      underlap: 0.002
      laminar_pressure_Pa: 1.0e5
    friction: &friction_25 {viscous_N_s_m: 400.0, coulomb_N: 60.0, coulomb_velocity_m_s: 0.005}
    ideal_time_constant_s: 0.005
  l_hip_pitch: &hip_pitch
    supply_pressure_Pa: 21.0e6
    return_pressure_Pa: 0.5e6
    bulk_modulus_Pa: 1.2e9
    line_volume_m3: 4.0e-6
    leakage_m3_s_Pa: 2.0e-13
    cylinder: {bore_m: 0.028, rod_m: 0.012, stroke_m: 0.105, dead_volume_m3: 1.0e-6}
    linkage: {base_pivot_m: 0.200, rod_pivot_m: 0.050, angle_offset_rad: 1.9708, direction: 1, retracted_length_m: 0.148}
    valve: &valve_20
      rated_flow_m3_s: 3.333e-4      # 20 L/min per edge at 3.5 MPa per edge
      rated_pressure_drop_Pa: 3.5e6
      rated_current_mA: 10.0
      bandwidth_Hz: 200.0
      damping_ratio: 0.7
      order: 2
      underlap: 0.002
      laminar_pressure_Pa: 1.0e5
    friction: &friction_28 {viscous_N_s_m: 500.0, coulomb_N: 80.0, coulomb_velocity_m_s: 0.005}
    ideal_time_constant_s: 0.005
  l_knee: &knee
    supply_pressure_Pa: 21.0e6
    return_pressure_Pa: 0.5e6
    bulk_modulus_Pa: 1.2e9
    line_volume_m3: 4.0e-6
    leakage_m3_s_Pa: 2.0e-13
    cylinder: {bore_m: 0.028, rod_m: 0.012, stroke_m: 0.100, dead_volume_m3: 1.0e-6}
    linkage: {base_pivot_m: 0.220, rod_pivot_m: 0.050, angle_offset_rad: 0.5708, direction: 1, retracted_length_m: 0.177}
    valve: *valve_20
    friction: *friction_28
    ideal_time_constant_s: 0.005
  r_hip_yaw: *hip_yaw
  r_hip_roll: *hip_roll
  r_hip_pitch: *hip_pitch
  r_knee: *knee

# ---- passive ankle pitch: small torque motor ----------------------------------
foot_motors:
  l_ankle_pitch: &foot_motor
    max_torque_Nm: 10.0          # = URDF effort
    max_velocity_rad_s: 20.0
    damping_Nm_s_rad: 0.05
    time_constant_s: 0.001
  r_ankle_pitch: *foot_motor

# ---- sensors ------------------------------------------------------------------
sensors:
  joint_encoder: {counts_per_rev: 524288, rate_Hz: 1000.0, latency_s: 0.0}     # 19-bit absolute
  ankle_encoder: {counts_per_rev: 16384, rate_Hz: 1000.0, latency_s: 0.0}      # 14-bit magnetic
  pressure:                      # 0-25 MPa transducer, 12-bit ADC
    min_Pa: 0.0
    max_Pa: 25.0e6
    resolution_Pa: 6.1e3
    noise_std_Pa: 2.0e4
    rate_Hz: 1000.0
    latency_s: 0.0
  imu:                           # at the base origin, axes = base frame
    gyro: {noise_density: 1.7e-4, bias_std: 2.0e-3, rate_Hz: 1000.0, latency_s: 0.001}     # rad/s/sqrt(Hz), rad/s
    accel: {noise_density: 1.0e-3, bias_std: 0.02, rate_Hz: 1000.0, latency_s: 0.001}      # m/s^2/sqrt(Hz), m/s^2
    orientation: {noise_std_rad: 2.0e-3, yaw_drift_rad_s: 1.0e-4, rate_Hz: 500.0, latency_s: 0.002}

# ---- hydraulic torque servo law (control/hydraulics/servo_law.h) --------------
servo_law:
  # Searched with the controller (tools/tune/robust_center.json, docs/controller.md "A climb that
  # keeps case A's speed"; session 6's values were kp 0.111 / 0.16 / 0.209, ki 22.3), rounded to
  # four digits; the servo closes its loop on the state predicted one period ahead (ServoStage).
  kp: {hip_yaw: 0.1370, hip_roll: 0.1370, hip_pitch: 0.1165, knee: 0.1981}  # per joint kind, left and right alike: spool per (force error / stall force); see docs/plant.md
  ki_per_s: 7.758   # integral zero at ki/kp = 39 rad/s (knee) to 67 rad/s (hip pitch)
  integrator_limit: 0.2
  # Per joint kind. The hip yaw's load can be light (a swinging leg about its vertical axis, a stance
  # foot slipping in yaw): flow compensation on the extrapolated velocity is then a loop of gain
  # fc through the bus delay, z^3 - 2 fc z + fc = 0, unstable for fc > 0.33 (docs/results.md, the
  # turn); on the measured velocity z^2 = fc, stable below 1.
  flow_compensation: {hip_yaw: 0.95, hip_roll: 1.0, hip_pitch: 1.0, knee: 1.0}
  extrapolate_velocity: {hip_yaw: false, hip_roll: true, hip_pitch: true, knee: true}
  friction_compensation: 0.0     # fraction of the seal friction (actuators above) added to the force set-point; 0: off (SIL: the tuned gains rely on the friction's damping)
  spool_limit: 1.0
