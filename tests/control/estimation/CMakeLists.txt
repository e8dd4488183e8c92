strider_add_test(NAME test_estimation
  SOURCES
    synthetic_walk.cc
    estimator_run.cc
    test_synthetic_walk.cc
    test_orientation_filter.cc
    test_base_kalman_filter.cc
    test_contact_force_estimator.cc
    test_state_estimator.cc
    test_leg_kinematics_adapter.cc
    test_momentum_observer.cc
  LIBS strider_estimation
  LABELS unit estimation)
