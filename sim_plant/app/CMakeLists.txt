# strider_plant_scenario: the plant's keys of a scenario file (plant:, disturbances:), read by
# strider-plant --scenario and by the scenario runner (tools/scenario) alike.
add_library(strider_plant_scenario STATIC plant_scenario.cc)
target_include_directories(strider_plant_scenario PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_plant_scenario PUBLIC strider_yaml Eigen3::Eigen PRIVATE strider_warnings)

# strider-plant: the simulated robot as a process on a CAN bus (docs/plant.md).
if(TARGET strider_can AND TARGET strider_can_protocol)  # same condition as sim_plant/can
  add_executable(strider-plant strider_plant_main.cc)
  target_link_libraries(strider-plant PRIVATE strider_plant_can strider_plant_scenario strider_warnings)
endif()
