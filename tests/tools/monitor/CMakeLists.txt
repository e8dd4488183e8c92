# strider-monitor and striderd's DDS telemetry (label dds).
strider_add_test(NAME test_monitor_units SOURCES test_monitor_units.cc
  LIBS strider_monitor strider_daemon LABELS unit dds tools)

if(TARGET striderd AND TARGET strider-plant AND TARGET strider-monitor)
  add_library(strider_telemetry_rig STATIC telemetry_rig.cc)
  target_link_libraries(strider_telemetry_rig PUBLIC strider_monitor strider_child_process strider_test_support
    PRIVATE strider_warnings)
  # Daemon + plant in lockstep HIL, the suite's tests in order on one daemon.
  strider_add_test(NAME test_telemetry_hil SOURCES test_telemetry_hil.cc
    LIBS strider_telemetry_rig strider_controller LABELS dds hil tools TIMEOUT 600)
  add_dependencies(test_telemetry_hil striderd strider-plant strider-monitor)
  # Its operator remotes send on the wall clock while the daemon runs lockstep: a test beside it
  # on 2 cores starves them past the 0.5 s deadman (seen in a ctest -j2: stand instead of walk).
  set_tests_properties(test_telemetry_hil PROPERTIES RUN_SERIAL TRUE)
  # A stalled subscriber and the servo's latency histogram (real-time clock: run alone).
  strider_add_test(NAME test_telemetry_stall SOURCES test_telemetry_stall.cc
    LIBS strider_telemetry_rig LABELS dds hil TIMEOUT 300)
  add_dependencies(test_telemetry_stall striderd strider-plant strider-monitor)
  set_tests_properties(test_telemetry_stall PROPERTIES RUN_SERIAL TRUE)
endif()
