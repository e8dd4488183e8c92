# DDS layer (daemon/telemetry): loopback-only Cyclone config, per-process domain ids.
# dds_test_sender is the child process of the cross-process tests (not a tool).
add_executable(dds_test_sender sender_main.cc test_patterns.cc)
target_link_libraries(dds_test_sender PRIVATE strider_dds strider_warnings)

strider_add_test(NAME test_dds
  SOURCES dds_test_env.cc child_process.cc test_patterns.cc bounded_string_test.cc command_roundtrip_test.cc
          dds_config_test.cc fault_durability_test.cc cross_process_test.cc
  LIBS strider_dds LABELS dds unit TIMEOUT 120)
add_dependencies(test_dds dds_test_sender)

# Who may command the robot: striderd (in the test process) on a secure configuration made by
# scripts/dds-security-setup, strider-plant in lockstep, senders with other identities.
strider_add_test(NAME test_dds_security
  SOURCES dds_security_test.cc child_process.cc
  LIBS strider_daemon LABELS dds daemon fault TIMEOUT 240)
add_dependencies(test_dds_security dds_test_sender strider-plant)
