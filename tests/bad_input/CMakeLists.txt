strider_add_test(NAME test_bad_input SOURCES test_bad_input.cc
  LIBS strider_daemon_config strider_robot_config strider_controller strider_can_protocol strider_scenario
       strider_plant_scenario strider_mujoco strider_model strider_yaml
  LABELS unit fault)
