# strider controller settings: a push-robust tuning of the hydraulic robot (an alternative to the
# defaults, from a search scored on the 1 m/s walk and case B, docs/controller.md "Tuning"). With
# the Kalman filter on the plant's sensor models it survives all three pushes of paper case B
# (30 N s +x, 57.5 N s +y, 75 N s -z) without a fall on sensor seeds 1-3, but it walks at
# 0.4-0.5 m/s whatever the command (no Raibert velocity feedback: k_raibert_s 0), so it does not
# regain case B's commanded 1 m/s. Keys absent here keep the compiled defaults.
#   strider-scenario run config/scenarios/paper_case_b.yaml --out out/b --controller config/controller/hydraulic_push_robust.yaml
min_step_width_m: 0.16515744820392148
touchdown_clearance_m: 0.027057044869496314
ground_contact_clearance_m: -0.005
stance_trust_from_contact_force: false
mpc: {mu: 0.4173896714783323, fz_max_N: 600.0}
gait: {swing_duration_s: 0.21059309467199888, stance_duration_s: 0.21059309467199888, contact_on_N: 40.883725532904116, contact_off_N: 20.441862766452058, early_touchdown_phase: 0.5, late_touchdown_max_s: 0.08241343544587298}
foot_placement: {k_raibert_s: 0.0, k_raibert_lateral_s: 0.0, k_integral: 0.0, max_step_m: 0.3914577854330248}
swing: {step_height_m: 0.09605581027864729, replan_freeze_phase: 0.8516942397624725, touchdown_speed_mps: 0.5112914949384636}
stance_trust: {ramp_in_s: 0.06834014680674898, ramp_out_s: 0.06853665779448519}
thoc:
  mu: 0.4173896714783323
  fz_max_N: 600.0
  kp_posture: [27.763611487678965, 27.763611487678965, 133.25021386520922]
  kd_posture: [8.169544521929986, 8.169544521929986, 17.897559795301916]
  kp_height: 123.03148549364482
  kd_height: 12.402248414408783
  kp_swing: [1439.0035250105634, 1439.0035250105634, 1897.9713534880968, 479.6678416701878]
  kd_swing: [41.12583130862562, 41.12583130862562, 47.231157335194936, 23.744009776682145]
estimator: {base: {kin_velocity_sigma_mps: 0.04105333990981904}}
contact_force: {momentum_observer_gain_per_s: 0.0}
