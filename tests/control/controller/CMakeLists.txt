find_package(yaml-cpp REQUIRED)
strider_add_test(NAME test_controller_settings SOURCES test_controller_settings.cc
  LIBS strider_controller yaml-cpp LABELS unit)
strider_add_test(NAME test_servo_stage SOURCES test_servo_stage.cc LIBS strider_controller LABELS unit)
strider_add_test(NAME test_estimation_stage SOURCES test_estimation_stage.cc LIBS strider_controller LABELS unit estimation)
strider_add_test(NAME test_posture_integral SOURCES test_posture_integral.cc LIBS strider_controller LABELS unit)
strider_add_test(NAME test_command_slew SOURCES test_command_slew.cc LIBS strider_controller LABELS unit)
strider_add_test(NAME test_planner_stage SOURCES test_planner_stage.cc LIBS strider_controller LABELS unit)
strider_add_test(NAME test_chamber_pressure_prediction SOURCES test_chamber_pressure_prediction.cc
  LIBS strider_controller strider_plant_hydraulics LABELS unit plant)
strider_add_test(NAME test_wbc_landing SOURCES test_wbc_landing.cc LIBS strider_controller LABELS unit gait)
strider_add_test(NAME test_wbc_swing_velocity SOURCES test_wbc_swing_velocity.cc LIBS strider_controller LABELS unit gait)
strider_add_test(NAME test_supply_pressure_estimator SOURCES test_supply_pressure_estimator.cc
  LIBS strider_controller strider_plant_hydraulics LABELS unit plant)
