# strider_daemon: striderd's rate groups, command intake and assembly; striderd: its main.
add_library(strider_daemon STATIC
  servo_loop.cc rate_loops.cc command_intake.cc telemetry_loop.cc telemetry_messages.cc daemon.cc realtime_liveness.cc)
target_include_directories(strider_daemon PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_daemon
  PUBLIC strider_controller strider_robot_bus strider_supervisor strider_rt strider_daemon_config strider_dds
  PRIVATE strider_can strider_warnings)

# sd_notify (READY / WATCHDOG under systemd/striderd.service): Debian's libsystemd-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

add_executable(striderd main.cc service_notifier.cc)
target_link_libraries(striderd PRIVATE strider_daemon strider_check PkgConfig::LIBSYSTEMD strider_warnings)
