strider_add_test(NAME test_supervisor SOURCES test_supervisor.cc LIBS strider_supervisor LABELS unit daemon fault)
strider_add_test(NAME test_sensor_plausibility SOURCES test_sensor_plausibility.cc
  LIBS strider_supervisor strider_robot_config LABELS unit daemon fault)
