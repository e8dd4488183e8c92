if(TARGET strider-plant)
  strider_add_test(NAME test_robot_bus SOURCES test_robot_bus.cc
    LIBS strider_robot_bus strider_can LABELS can fault unit TIMEOUT 300)
  add_dependencies(test_robot_bus strider-plant)
endif()
strider_add_test(NAME test_robot_bus_commands SOURCES test_robot_bus_commands.cc
  LIBS strider_robot_bus strider_can LABELS can fault unit)
