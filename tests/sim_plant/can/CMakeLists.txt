if(TARGET strider-plant)
  strider_add_test(NAME test_plant_on_bus SOURCES test_plant_on_bus.cc
    LIBS strider_can strider_can_protocol LABELS plant can fault TIMEOUT 300)
  add_dependencies(test_plant_on_bus strider-plant)
endif()
if(TARGET strider_plant_can)
  strider_add_test(NAME test_device_emulator SOURCES test_device_emulator.cc
    LIBS strider_plant_can LABELS plant can TIMEOUT 120)
endif()
