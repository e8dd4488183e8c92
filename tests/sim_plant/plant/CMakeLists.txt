strider_add_test(NAME test_plant_sim SOURCES test_plant_sim.cc
  LIBS strider_plant strider_hydraulics strider_robot_config LABELS unit plant TIMEOUT 600)
strider_add_test(NAME test_sensor_suite SOURCES test_sensor_suite.cc
  LIBS strider_plant strider_robot_config LABELS unit plant)
strider_add_test(NAME test_sampled_channel SOURCES test_sampled_channel.cc LIBS strider_plant LABELS unit plant)
strider_add_test(NAME test_plant_variation SOURCES test_plant_variation.cc
  LIBS strider_plant strider_hydraulics strider_robot_config LABELS unit plant)
