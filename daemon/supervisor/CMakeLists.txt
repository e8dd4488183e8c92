# strider_supervisor: the safety state machine and fault events (pure logic, real-time safe).
add_library(strider_supervisor STATIC supervisor.cc fault.cc sensor_plausibility.cc)
target_include_directories(strider_supervisor PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_supervisor PUBLIC strider_controller strider_rt PRIVATE strider_warnings)
