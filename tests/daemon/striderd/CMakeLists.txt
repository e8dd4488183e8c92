if(TARGET strider-plant)
  strider_add_test(NAME test_daemon_alloc SOURCES test_daemon_alloc.cc
    LIBS strider_daemon LABELS hil daemon TIMEOUT 600)
  add_dependencies(test_daemon_alloc strider-plant)
endif()
strider_add_test(NAME test_command_intake SOURCES test_command_intake.cc LIBS strider_daemon LABELS unit daemon dds)
strider_add_test(NAME test_realtime_liveness SOURCES test_realtime_liveness.cc LIBS strider_daemon LABELS unit daemon deploy)
if(TARGET strider-plant)
  # sd_notify READY / WATCHDOG of the striderd process on a notify socket the test owns.
  strider_add_test(NAME test_service_notify SOURCES test_service_notify.cc
    LIBS strider_daemon LABELS hil daemon deploy TIMEOUT 300)
  add_dependencies(test_service_notify strider-plant striderd)
endif()
if(TARGET strider-plant)
  # A 10 kHz command flood beside the real-time servo (its latency compared within the run).
  strider_add_test(NAME test_command_flood SOURCES test_command_flood.cc
    LIBS strider_daemon strider_child_process LABELS hil daemon dds fault TIMEOUT 300)
  add_dependencies(test_command_flood strider-plant dds_test_sender)
  set_tests_properties(test_command_flood PROPERTIES RUN_SERIAL TRUE)
endif()
