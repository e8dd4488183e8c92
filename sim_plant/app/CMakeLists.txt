# strider-plant: the simulated robot as a process on a CAN bus (docs/plant.md).
if(TARGET strider_can AND TARGET strider_can_protocol)  # same condition as sim_plant/can
  find_package(yaml-cpp REQUIRED)
  add_executable(strider-plant strider_plant_main.cc)
  target_link_libraries(strider-plant PRIVATE strider_plant_can yaml-cpp strider_warnings)
endif()
