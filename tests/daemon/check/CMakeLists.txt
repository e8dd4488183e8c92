strider_add_test(NAME test_readiness_check SOURCES test_readiness_check.cc
  LIBS strider_check LABELS unit daemon deploy)
# The CAN probe on a real kernel vcan0 (CAN FD MTU) in the qemu VM of scripts/vcan-vm
# (docs/vcan-vm.md; this host's kernel has no CAN): 60-200 s, so one run (the classic-MTU
# verdict is covered on fake data above). Fails, never skips, when the VM cannot run it.
add_test(NAME vcan_readiness_check
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/vcan-vm --build-dir ${PROJECT_BINARY_DIR} --name vcan_readiness_check
          --env STRIDER_CHECK_VCAN_IFACE=vcan0 --env STRIDER_CHECK_VCAN_MTU=72
          -- $<TARGET_FILE:test_readiness_check> --gtest_color=no --gtest_filter=CanBus.KernelVcanReadsAsVcan)
set_tests_properties(vcan_readiness_check PROPERTIES LABELS "vcan;deploy" TIMEOUT 400 FAIL_REGULAR_EXPRESSION "SKIPPED")
