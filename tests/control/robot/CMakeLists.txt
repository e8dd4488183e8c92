find_package(yaml-cpp REQUIRED)
strider_add_test(NAME test_robot_config SOURCES test_robot_config.cc
  LIBS strider_robot_config yaml-cpp LABELS unit plant)
