strider_add_test(NAME test_gait_scheduler SOURCES test_gait_scheduler.cc LIBS strider_gait LABELS unit gait)
strider_add_test(NAME test_swing_trajectory SOURCES test_swing_trajectory.cc LIBS strider_gait LABELS unit gait)
strider_add_test(NAME test_foot_placement SOURCES test_foot_placement.cc LIBS strider_gait LABELS unit gait)
strider_add_test(NAME test_stance_ramp SOURCES test_stance_ramp.cc LIBS strider_gait LABELS unit gait)
