# SocketCAN tests on a real kernel vcan0 inside a qemu VM (scripts/vcan-vm,
# docs/vcan-vm.md): the build machines' kernel has CONFIG_CAN off. Label vcan.
# They fail, never skip, when the VM cannot start. ctest does not build: the
# binaries below and strider-vcan-setup come from the normal build.
set(STRIDER_VCAN_VM ${PROJECT_SOURCE_DIR}/scripts/vcan-vm)

# Independent smoke test: raw sockets and can-utils only, no strider code.
add_executable(strider_vcan_smoke vcan_smoke.c)
set_target_properties(strider_vcan_smoke PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(strider_vcan_smoke PRIVATE strider_warnings)
add_dependencies(strider_vcan_smoke strider-vcan-setup)
add_test(NAME vcan_smoke
  COMMAND ${STRIDER_VCAN_VM} --build-dir ${PROJECT_BINARY_DIR} --name vcan_smoke
          -- $<TARGET_FILE:strider_vcan_smoke>)
# The same on a slow bus: one-frame queue drained at 1000 frames/s, where a
# write flood must get ENOBUFS (the set-up vcan_socketcan_small_txq relies on).
add_test(NAME vcan_smoke_small_txq
  COMMAND ${STRIDER_VCAN_VM} --build-dir ${PROJECT_BINARY_DIR} --name vcan_smoke_small_txq
          --txqueuelen 1 --tx-rate 1000 --env STRIDER_VCAN_EXPECT_ENOBUFS=1
          -- $<TARGET_FILE:strider_vcan_smoke>)
set_tests_properties(vcan_smoke vcan_smoke_small_txq PROPERTIES LABELS vcan TIMEOUT 400)

# The harness itself: exit status passed through, timeout and missing binary
# reported as failures (125), never as a pass or a skip.
add_test(NAME vcan_harness_exit_codes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/harness_exit_codes.sh ${STRIDER_VCAN_VM} ${PROJECT_BINARY_DIR})
set_tests_properties(vcan_harness_exit_codes PROPERTIES LABELS vcan TIMEOUT 400)

# The SocketCAN backend's gtest binary (built by the CAN layer). The small-txq
# run needs --tx-rate: vcan itself sends instantly, so its queue never fills.
# On that one-frame, 1000 frames/s queue any burst overflows by design, so it
# runs only the ENOBUFS case; the full run above covers everything else.
if(TARGET test_socketcan)
  add_test(NAME vcan_socketcan
    COMMAND ${STRIDER_VCAN_VM} --build-dir ${PROJECT_BINARY_DIR} --name vcan_socketcan
            --env STRIDER_CAN_IFACE=vcan0
            -- $<TARGET_FILE:test_socketcan> --gtest_color=no)
  add_test(NAME vcan_socketcan_small_txq
    COMMAND ${STRIDER_VCAN_VM} --build-dir ${PROJECT_BINARY_DIR} --name vcan_socketcan_small_txq
            --txqueuelen 1 --tx-rate 1000 --env STRIDER_CAN_IFACE=vcan0 --env STRIDER_CAN_SMALL_TXQ=1
            -- $<TARGET_FILE:test_socketcan> --gtest_color=no
               --gtest_filter=SocketCan.NoBufferIsCountedAndNotFatal)
  set_tests_properties(vcan_socketcan vcan_socketcan_small_txq PROPERTIES LABELS vcan TIMEOUT 400)
endif()

# The whole system over real vcan0..vcan2 (issue 15, docs/vcan.md): strider-plant and striderd
# in lockstep and in real time inside the VM, can-utils recording and injecting; the checks of
# the exported records run on the host (test_vcan_traffic, not a ctest entry of its own: it
# needs the VM run's files).
add_executable(test_vcan_traffic vcan_traffic_test.cc)
target_link_libraries(test_vcan_traffic PRIVATE strider_can_protocol strider_can strider_test_support GTest::gtest
                      strider_warnings)
add_dependencies(test_vcan_traffic strider-vcan-setup strider-scenario strider-plant striderd strider-candump)
add_test(NAME vcan_hil
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_vcan.sh ${STRIDER_VCAN_VM} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:test_vcan_traffic>)
# Measured 6.6 min at load average 13-16 (docs/vcan.md); the guest's own limit is 840 s.
set_tests_properties(vcan_hil PROPERTIES LABELS vcan TIMEOUT 1200)
