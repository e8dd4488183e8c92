# strider_robot_bus: the CANopen master for the robot's nodes (valves, foot motors, IMU).
add_library(strider_robot_bus STATIC robot_bus.cc)
target_include_directories(strider_robot_bus PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_robot_bus PUBLIC strider_can_protocol strider_controller PRIVATE strider_warnings)
