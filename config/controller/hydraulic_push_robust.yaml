# strider controller settings: a push-robust tuning of the hydraulic robot (an alternative to the
# defaults, from the same search, docs/controller.md "Tuning"). With the Kalman filter on the
# plant's sensor models it survives all three pushes of paper case B (30 N s +x, 57.5 N s +y,
# 75 N s -z) without a fall on sensor seeds 1-3, and steps in place and walks without falling,
# but it walks at 0.3-0.5 m/s whatever the command (1 m/s commanded: 0.29 m/s over the last 2 s),
# so it does not regain case B's commanded speed. Keys absent here keep the compiled defaults.
#   strider-scenario run config/scenarios/paper_case_b.yaml --out out/b --controller config/controller/hydraulic_push_robust.yaml
min_step_width_m: 0.15045898297138854
touchdown_clearance_m: 0.03127009304258035
mpc: {mu: 0.4173896714783323}
gait: {swing_duration_s: 0.22605164743120965, stance_duration_s: 0.22605164743120965, contact_on_N: 40, contact_off_N: 20.0}
foot_placement: {k_raibert_s: 0.04117555739845252, k_integral: 0.0, max_step_m: 0.4}
swing: {step_height_m: 0.10995688834009287, replan_freeze_phase: 0.7465565108213366, touchdown_speed_mps: 0.5178105551120398}
stance_trust: {ramp_in_s: 0.06469512741287352, ramp_out_s: 0.06870854441998632}
thoc:
  mu: 0.4173896714783323
  kp_posture: [49.015725296936054, 49.015725296936054, 119.46405801916758]
  kd_posture: [11.326541463960554, 11.326541463960554, 17.68268595844111]
  kp_height: 150.9695406237585
  kd_height: 12.28696629049492
  kp_swing: [1309.4687023968495, 1309.4687023968495, 1309.4687023968495, 436.4895674656165]
  kd_swing: [51.12540174606158, 51.12540174606158, 51.12540174606158, 29.517264460516415]
estimator:
  base: {kin_velocity_sigma_mps: 0.04105333990981904}
foot_placement_predict_touchdown: true
