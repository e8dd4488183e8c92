# strider cascade-controller settings (docs/controller-config.md). Every key is optional: an absent
# key keeps the compiled default. Regenerate this list of defaults with
#   strider-controller-config --dump-defaults > config/controller/default.yaml

# lower layer: mpc_thoc (THOC, section 5.3) | lmpc (J' f baseline, section 6)
lower_layer: mpc_thoc
# s, servo + estimation period (1 kHz)
servo_period_s: 0.001
# servo ticks per THOC update (2: 500 Hz)
thoc_divider: 2
# servo ticks per MPC update (10: 100 Hz); servo_period_s * mpc_divider must equal mpc.dt_s
mpc_divider: 10
# m, default desired base height (0.75 m nominal)
height_m: 0.75
# m, ankle axis above the sole (estimator.base.ground_height_m is set separately)
sole_height_m: 0.06
# rad, desired yaw kept within this of the estimate
max_yaw_lead_rad: 1
# m, MPC and THOC height reference = commanded height clamped to the estimate +- this; 0: the commanded height
max_height_error_m: 0.01813
# m, lateral distance kept between the feet in the heading frame (foothold clamp after eq. 17)
min_step_width_m: 0.1017
# m, swing contact accepted only this close to the stance foot's height
touchdown_clearance_m: 0.06
# m, a swing foot this close to the stance foot's height is touched down (kinematic evidence); negative: that far below; -1: off
ground_contact_clearance_m: 0.001405
# scale the filter's stance weight by the force-based contact probability (with the momentum observer)
stance_trust_from_contact_force: false
# joint torque from pressures less the actuators' modelled seal friction; false: pressures only
subtract_seal_friction: false
# fraction of the actuators' modelled seal friction added to a swing leg's force set-point (stance legs: the robot's servo_law.friction_compensation)
swing_friction_compensation: 0.3401
# share of a swing joint's flow-compensation velocity taken from the swing reference (the rest: measured); 0: measured only
swing_flow_reference: 0.2219
# share of a stance joint's flow-compensation velocity taken from the plan (the foot held still under the planned base twist; the rest: measured); 0: measured only
stance_flow_reference: 0
# s, a swing foot's yaw target leads the desired heading by the desired yaw rate times this; 0: the present desired heading
swing_yaw_lead_s: 0.3276
# share of mu g (the MPC's mu), per heading-frame axis, at which the tracked walking command may follow the operator's; 0: the command as given
command_accel_share: 1
# leg odometry: the foot rolls on its sole about its long axis, the ankle moving at w_roll x sole_height_m; false: ankle at rest in stance
rolling_foot_odometry: true
# plan eq. 17 for the stance leg during the other's swing, so its swing starts toward a foothold
plan_next_while_swinging: true
# eq. 17 at the base position predicted for the touchdown (p + v t_left); false: the present one (paper)
foot_placement_predict_touchdown: true
# s, double support after reset before the first step
walk_start_s: 0.05

# Single-rigid-body MPC, paper section 5.1 (eq. 11-16), gains from section 6.
mpc:
  # s, MPC step and period (eq. 12 discretisation), section 6: 0.01
  dt_s: 0.01
  # steps, prediction horizon N_p (eq. 13), section 6: 3
  horizon_prediction: 3
  # moves, control horizon N_c <= N_p (eq. 13), section 6: 1
  horizon_control: 1
  # kg, SRB mass m (eq. 11): the whole robot, the feet carry it
  mass_kg: 45
  # kg m^2, SRB inertia diagonal about the CoM, yaw-aligned body frame (eq. 11), from the URDF
  inertia_diag_B_kgm2: [2.767, 2.534, 0.887]
  # m/s^2, gravity magnitude (13th state, eq. 12)
  gravity_mps2: 9.81
  # state weights Q diagonal (eq. 13a) [rpy, p_WB, w_WB_W, v_WB_W, g], section 6
  q_diag: [3e+06, 3e+06, 1e+07, 0, 0, 1e+09, 1000, 1000, 10000, 0, 0, 1e+06, 0]
  # input weights R diagonal (eq. 13a) [tau_yaw, f_x, f_y, f_z] left then right, section 6: 0.1
  r_diag: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]
  # true: input cost ||u - u_weight||_R about the stance weight share; false: ||u||_R as in eq. 13a
  r_about_weight_share: true
  # friction coefficient (eq. 14b-c), section 6: 0.6
  mu: 0.433
  # |f_x| <= scale mu f_z, lateral rows keep mu (rectangular pyramid; corner inside the ground cone if mu^2 (1 + scale^2) <= mu_g^2); 1: eq. 14b
  fore_aft_mu_scale: 0.9159
  # N, normal force lower bound (eq. 14a)
  fz_min_N: 0
  # N, normal force upper bound (eq. 14a), section 6: 600
  fz_max_N: 1400
  # m, ankle projection to the toe contact (eq. 14c)
  l_toe_m: 0.12
  # m, ankle projection to the heel contact (eq. 14c)
  l_heel_m: 0.08

# Gait scheduler: alternating single support (time-sharing control), section 6.
gait:
  # s, swing duration T_sw (eq. 18 phase m = t / T_sw), section 6: at most 0.25
  swing_duration_s: 0.1715
  # s, stance duration of one leg, >= swing; double support (stance - swing) / 2 after touchdown
  stance_duration_s: 0.1715
  # swing phase from which a contact ends the swing early (before: scuff, ignored)
  early_touchdown_phase: 0.7086
  # swing phase at which touchdown is expected (contact prediction, lift-off timing, eq. 17 timing; not in the paper); 1: the nominal end
  expected_touchdown_phase: 0.9897
  # s, longest wait for contact past the nominal swing end before stance is forced
  late_touchdown_max_s: 0.03381
  # N, estimated f_z above which a swing foot is in contact
  contact_on_N: 186.4
  # N, f_z below which contact is released, < contact_on_N
  contact_off_N: 93.18
  # s, landing after a kinematic touchdown (not in the paper): the foot comes down at a bounded speed (landing.*) instead of being loaded, until force contact or this long; 0: off
  landing_max_s: 0.01539
  # the other leg stays in stance until the landing is confirmed; false: it lifts off at the kinematic touchdown
  landing_holds_liftoff: false
  # leg that swings first: 0 left, 1 right
  first_swing_leg: 0

# Raibert foot placement, eq. 17.
foot_placement:
  # s, Raibert velocity-error gain k (eq. 17) along the heading
  k_raibert_s: 0.2029
  # s, Raibert gain across the heading (not in the paper; = k_raibert_s: eq. 17's single k)
  k_raibert_lateral_s: 0.1
  # m, foothold target below the stance plane (eq. 17 z), paper: 10 mm
  touchdown_depth_m: 0.01
  # m, largest horizontal foothold distance from the hip's ground projection (along the heading)
  max_step_m: 0.2463
  # m, largest foothold offset across the heading (step ellipse, not in the paper); = max_step_m: a circle
  max_lateral_step_m: 0.182
  # m/s^2, g in the sqrt(z / g) term of eq. 17
  gravity_mps2: 9.81
  # 1/s, gain on the integral of the velocity error added to eq. 17 (not in the paper); 0: off
  k_integral: 0.1238
  # m, largest foothold offset of the integral term (anti wind-up)
  max_integral_offset_m: 0.12
  # s, lag of the reference velocity the integral term compares with (not in the paper); 0: the command itself
  integral_reference_tau_s: 0
  # m/s, speed deficit along the command beyond which the Raibert term sees the bound and the integral pauses (not in the paper); 0: unbounded
  max_speed_deficit_mps: 0.5
  # yaw term of eq. 17: true, the inverted pendulum's (z / g) v x w (not in the paper); false, eq. 17's 1/2 sqrt(z / g) v x w
  centripetal_lip: true
  # m, nominal foothold inside the hip's projection across the heading (not in the paper; the step ellipse stays on the hip); 0: eq. 17's hip
  hip_inset_m: 0.05
  # m/s, commanded speed from which the whole hip_inset_m applies, scaled by the speed below it; 0: at every speed
  hip_inset_full_speed_mps: 2.5

# Bezier swing trajectory, eq. 18.
swing:
  # m, control-point height H (eq. 18; apex 0.75 H), section 6: 0.15
  step_height_m: 0.1051
  # swing phase from which foothold replanning is ignored
  replan_freeze_phase: 0.6049
  # m/s, downward foot speed past the nominal swing end (late touchdown)
  late_extension_speed_mps: 0.3
  # m/s, largest downward foot speed at touchdown (lowers p2 of eq. 18); 0: the paper's p2
  touchdown_speed_mps: 0.3017
  # swing phase at which the x-y motion ends (x-y on phase min(m / e, 1), not in the paper); 1: eq. 18 on one clock
  xy_end_phase: 0.9724
  # p1's x-y at p0 (x-y reference starts at rest, peaks mid-swing) instead of the paper's midpoint (starts at its peak)
  start_at_rest: true

# Foot reference after a kinematic touchdown until force contact (gait.landing_max_s > 0; not in the paper).
landing:
  # m/s, largest downward foot speed of a landing
  max_speed_mps: 0.9766
  # 1/s, landing speed per m of height above the target (ground less foot_placement.touchdown_depth_m)
  approach_gain_per_s: 40
  # 1/s, landing velocity error to acceleration feedforward of THOC's swing task
  velocity_gain_per_s: 100

# Estimator trust in a stance foot being at rest, from the gait timing (docs/estimation.md).
stance_trust:
  # s, trust in a stance foot rises 0 -> 1 over this time after touchdown (impact, settling)
  ramp_in_s: 0.008921
  # s, and falls 1 -> 0 over this time before the nominal lift-off (unloading, toe roll)
  ramp_out_s: 0.0008704

# Task-hierarchical whole-body QP (THOC), section 5.3 (eq. 19-32), gains section 6 / docs/thoc.md.
thoc:
  # 1/s^2, base roll/pitch/yaw stiffness (eq. 24), section 6: 20 diag(3, 3, 1)
  kp_posture: [146.2, 146.2, 126]
  # 1/s, base roll/pitch/yaw damping (eq. 24), section 6: 2 diag(3, 3, 1)
  kd_posture: [22.79, 22.79, 21.16]
  # 1/s^2, base height stiffness (eq. 24), section 6: 300
  kp_height: 396.7
  # 1/s, base height damping (eq. 24), section 6: 30
  kd_height: 20.03
  # 1/s^2, swing foot [x, y, z, yaw] stiffness (eq. 26); section 6: 5 diag(1, 1, 1, 7), stiffer here
  kp_swing: [1318, 1318, 2934, 439.2]
  # 1/s, swing foot [x, y, z, yaw] damping (eq. 26); section 6: 0.5 diag(1, 1, 1, 7), stiffer here
  kd_swing: [87.11, 87.11, 130, 50.3]
  # swing foot yaw row in the base yaw level (below the swing foot's x, y, z) instead of the swing foot level
  swing_yaw_with_base_yaw: false
  # friction coefficient of the contact limits (eq. 31d, as eq. 14)
  mu: 0.433
  # |f_x| <= scale mu f_z in eq. 31d, as mpc.fore_aft_mu_scale
  fore_aft_mu_scale: 0.9159
  # N, normal force lower bound on f_mpc + delta_f (eq. 31d)
  fz_min_N: 0
  # N, normal force upper bound on f_mpc + delta_f (eq. 31d)
  fz_max_N: 1400
  # m, ankle to toe contact (eq. 31d yaw-moment limit)
  l_toe_m: 0.12
  # m, ankle to heel contact (eq. 31d yaw-moment limit)
  l_heel_m: 0.08
  # fraction of the URDF effort limit used as the torque bound (eq. 31c)
  torque_limit_fraction: 1
  # Tikhonov weight added to every level's Hessian (keeps it positive definite)
  regularization: 1e-08

# Roll/pitch/yaw integral action into THOC's posture task (eq. 24), mpc_thoc only.
posture_integral:
  # 1/s^3, integral gains on the heading-frame roll, pitch and yaw error, fed forward into eq. 24 (not in the paper); 0: off
  ki_per_s3: [36.97, 36.97, 50.54]
  # rad/s^2, largest integral feedforward per axis (anti wind-up)
  max_wdot_radps2: 3

# LMPC baseline lower layer (lower_layer: lmpc): stance tau = -J' f_mpc + h, swing task-space PD.
lmpc:
  # 1/s^2, swing foot task-space stiffness per unit mass
  kp_swing: [900, 900, 900]
  # 1/s, swing foot task-space damping per unit mass
  kd_swing: [60, 60, 60]
  # kg, mass that turns the task-space PD into a foot force
  swing_effective_mass_kg: 3

# Passive-ankle foot-pitch motor: keeps the strip foot level in swing, limp in stance.
ankle:
  # Nm/rad, foot-pitch motor stiffness in swing
  kp_Nm_per_rad: 15
  # Nm s/rad, foot-pitch motor damping in swing
  kd_Nm_s_per_rad: 0.4
  # Nm, foot-pitch motor torque limit
  max_torque_Nm: 10
  # Nm s/rad, viscous ankle torque in stance (no stiffness: the ankle stays limp)
  stance_damping_Nm_s_per_rad: 0

# State estimator (section 4, docs/estimation.md).
estimator:

  # Complementary orientation filter (IMU -> R_WB, gyro bias).
  orientation:
    # 1/s, pull toward the IMU quaternion (crossover kp / 2 pi Hz); <= 0: passthrough
    kp_per_s: 1
    # 1/s^2, gyro-bias learning gain (kp^2 / 4: critically damped); 0: off
    ki_per_s2: 0.25
    # rad/s, initial gyro bias in the IMU/base frame B (e.g. standstill calibration)
    initial_gyro_bias_B: [0, 0, 0]
    # rad/s, clamp on each gyro-bias component
    max_gyro_bias_radps: 0.1
    # rad/s, gyro reading per axis above this is bad input (2000 deg/s MEMS range)
    max_gyro_radps: 35
    # s, larger or non-positive dt is bad input
    max_dt_s: 0.1

  # Linear Kalman filter for base position / velocity, feet and accel bias (section 4, Fig. 3).
  base:
    # m/s^2/sqrt(Hz), acceleration process noise density
    accel_noise_mps2_rtHz: 0.3
    # m/s^3/sqrt(Hz), accelerometer-bias random walk
    accel_bias_rw_mps3_rtHz: 0.001
    # m/s/sqrt(Hz), stance-foot drift (micro-slip)
    foot_stance_rw_mps_rtHz: 0.002
    # m/s/sqrt(Hz), swing-foot random walk (lets it float)
    foot_swing_rw_mps_rtHz: 2
    # m, leg-kinematics foot position noise per sample
    kin_position_sigma_m: 0.005
    # m/s, stance foot-velocity noise per sample
    kin_velocity_sigma_mps: 0.1849
    # m, soft ground-height anchor of stance feet per sample; <= 0: off
    foot_height_sigma_m: 0.02
    # m, height the stance anchor pulls feet to (ankle over the sole: sole_height_m)
    ground_height_m: 0.06
    # stance probability from which a foot is in stance
    stance_threshold: 0.5
    # chi-square (3 dof) bound on a stance foot's velocity innovation: above, the foot slips this tick; <= 0: off
    velocity_gate_chi2: 16.3
    # ticks a stance foot is gated in a row, with no other foot passing, before it is accepted
    max_gated_ticks: 50
    # estimate the accelerometer bias (false: 0)
    estimate_accel_bias: true
    # m, initial std of p_WB and of the feet
    initial_position_sigma_m: 0.01
    # m/s, initial std of v_WB_W
    initial_velocity_sigma_mps: 0.5
    # m/s^2, initial std of the accelerometer bias (~30 mg)
    initial_accel_bias_sigma_mps2: 0.3
    # m, base height at initialisation when no foot is in stance
    initial_height_m: 0.75
    # s, larger or non-positive dt is bad input
    max_dt_s: 0.1
    # m/s^2, specific force per axis above this (16 g) is bad input
    max_specific_force_mps2: 160
    # m, |p_BF_B| above this (beyond any leg) is bad input
    max_foot_distance_m: 2
    # m/s, |v_BF_B| above this is bad input
    max_foot_speed_mps: 30
    # skipped ticks in a row after which the filter re-initialises
    max_consecutive_bad_inputs: 20
    # m/s^2, gravity vector in W
    gravity_W: [0, 0, -9.81]

# Contact wrench from joint torques (eq. 10 actuated rows) and contact flag with hysteresis.
contact_force:
  # Tikhonov lambda / sigma_max(J_ca') of the damped pseudo-inverse
  damping_ratio: 0.001
  # N, f_z at or above which the contact flag turns on
  contact_on_N: 80
  # N, f_z at or below which the contact flag turns off, < contact_on_N
  contact_off_N: 40
  # s, first-order low-pass on f_c before the flag; 0: off
  filter_time_constant_s: 0
  # 1/s, bandwidth of the leg momentum observer (inertia-compensated estimate); 0: quasi-static
  momentum_observer_gain_per_s: 204
  # s, larger or non-positive dt is bad input
  max_dt_s: 0.1

supply_pressure:
  # NLMS step per servo period of the online supply pressure estimate (servo flow compensation and pressure prediction); 0: the robot config's supply_pressure_Pa
  gain: 0.002
  # lowest estimate, as a share of the robot config's supply pressure
  min_ratio: 0.5
  # highest estimate, as a share of the robot config's supply pressure (>= min_ratio)
  max_ratio: 1.1
  # the estimate replaces the configured pressure once off it by more than this share (until back within half of it); 0: always
  deadband_ratio: 0.03
