# strider_check: `striderd --check`, the real-time readiness check (docs/deployment.md).
add_library(strider_check STATIC
  check_report.cc host_probes.cc can_interface_probe.cc wakeup_latency.cc readiness_check.cc)
target_include_directories(strider_check PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_check
  PUBLIC strider_daemon_config strider_rt
  PRIVATE strider_can_protocol strider_robot_config strider_controller strider_warnings)
