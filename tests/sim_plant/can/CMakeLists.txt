if(TARGET strider-plant)
  strider_add_test(NAME test_plant_on_bus SOURCES test_plant_on_bus.cc
    LIBS strider_can strider_can_protocol LABELS plant can fault TIMEOUT 300)
  add_dependencies(test_plant_on_bus strider-plant)
endif()
