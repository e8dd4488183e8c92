# strider_plant_can: the robot's CAN nodes emulated on top of PlantSim (needs the CAN layer).
if(TARGET strider_can AND TARGET strider_can_protocol)
  add_library(strider_plant_can STATIC device_emulator.cc node_fault.cc)
  target_include_directories(strider_plant_can PUBLIC ${STRIDER_INCLUDE_ROOT})
  target_link_libraries(strider_plant_can PUBLIC strider_plant strider_can strider_can_protocol PRIVATE strider_warnings)
endif()
