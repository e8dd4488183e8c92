strider_add_test(NAME test_servo_law SOURCES test_servo_law.cc
  LIBS strider_hydraulics strider_plant_hydraulics strider_robot_config LABELS unit plant)
