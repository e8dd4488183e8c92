strider_add_test(NAME test_scenario SOURCES test_scenario.cc test_metrics.cc test_gait_quality.cc
  LIBS strider_scenario LABELS unit)
strider_add_test(NAME test_closed_loop SOURCES test_closed_loop.cc
  LIBS strider_sil LABELS closed_loop TIMEOUT 600)
strider_add_test(NAME test_cascade_timing SOURCES test_cascade_timing.cc LIBS strider_sil LABELS unit)

# Hardware in the loop: strider-plant and striderd as processes (label hil).
if(TARGET striderd AND TARGET strider-plant)
  add_library(strider_hil_test_util STATIC hil_test_util.cc)
  target_link_libraries(strider_hil_test_util PUBLIC strider_hil GTest::gtest strider_test_support PRIVATE strider_warnings)
  strider_add_test(NAME test_hil SOURCES test_hil.cc
    LIBS strider_hil strider_hil_test_util strider_supervisor LABELS hil closed_loop TIMEOUT 1200)
  add_dependencies(test_hil striderd strider-plant)
  # The real-time run on its own, not beside other tests: its deadlines are wall-clock ones.
  set_property(TEST test_hil APPEND PROPERTY ENVIRONMENT "GTEST_FILTER=-*Realtime*")
  add_test(NAME test_hil_realtime COMMAND test_hil --gtest_color=no --gtest_filter=*Realtime*)
  set_tests_properties(test_hil_realtime PROPERTIES LABELS "hil" TIMEOUT 300 RUN_SERIAL TRUE
    ENVIRONMENT "STRIDER_SOURCE_DIR=${PROJECT_SOURCE_DIR};STRIDER_BINARY_DIR=${PROJECT_BINARY_DIR}")
endif()
if(TARGET striderd AND TARGET strider-plant)
  strider_add_test(NAME test_hil_faults SOURCES test_hil_faults.cc
    LIBS strider_hil strider_hil_test_util strider_supervisor strider_robot_config LABELS hil fault TIMEOUT 900)
  add_dependencies(test_hil_faults striderd strider-plant)
  # Split in two ctests (about 40 s and 30 s wall) so ctest -j2 runs them side by side.
  set_property(TEST test_hil_faults APPEND PROPERTY ENVIRONMENT "GTEST_FILTER=-*Frames*:*Deadline*")
  add_test(NAME test_hil_faults_feedback COMMAND test_hil_faults --gtest_color=no --gtest_filter=*Frames*:*Deadline*)
  set_tests_properties(test_hil_faults_feedback PROPERTIES LABELS "hil;fault" TIMEOUT 900
    ENVIRONMENT "STRIDER_SOURCE_DIR=${PROJECT_SOURCE_DIR};STRIDER_BINARY_DIR=${PROJECT_BINARY_DIR}")
  strider_add_test(NAME test_hil_faults_system SOURCES test_hil_faults_system.cc
    LIBS strider_hil strider_hil_test_util strider_supervisor LABELS hil fault TIMEOUT 900)
  add_dependencies(test_hil_faults_system striderd strider-plant)
endif()
if(TARGET striderd AND TARGET strider-plant)
  # Plant and daemon killed and started again (the processes are the test's: hil_processes).
  strider_add_test(NAME test_hil_restart SOURCES test_hil_restart.cc hil_processes.cc
    LIBS strider_hil strider_hil_test_util strider_supervisor strider_dds strider_daemon_config LABELS hil fault TIMEOUT 900)
  add_dependencies(test_hil_restart striderd strider-plant)
endif()
# Issue 16 on held-out seeds: plant variations and pushes from every side (about 1 min on 2 cores).
strider_add_test(NAME test_locomotion_held_out SOURCES test_locomotion_held_out.cc
  LIBS strider_sil LABELS closed_loop TIMEOUT 900)
