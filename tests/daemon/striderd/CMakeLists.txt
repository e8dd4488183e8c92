if(TARGET strider-plant)
  strider_add_test(NAME test_daemon_alloc SOURCES test_daemon_alloc.cc
    LIBS strider_daemon LABELS hil daemon TIMEOUT 600)
  add_dependencies(test_daemon_alloc strider-plant)
endif()
strider_add_test(NAME test_command_intake SOURCES test_command_intake.cc LIBS strider_daemon LABELS unit daemon dds)
