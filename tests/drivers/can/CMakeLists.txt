strider_add_test(NAME test_virtual_can_bus SOURCES virtual_bus_test.cc
  LIBS strider_can LABELS unit can TIMEOUT 120)

# SocketCAN backend tests: a plain gtest binary run inside the qemu VM on a real vcan0
# (registered with ctest by the vcan harness: "scripts/vcan-vm BUILD/bin/test_socketcan", label vcan).
add_executable(test_socketcan socketcan_test.cc)
target_link_libraries(test_socketcan PRIVATE strider_can GTest::gtest_main strider_warnings)
target_link_options(test_socketcan PRIVATE -static)

strider_add_test(NAME test_can_tools SOURCES candump_tools_test.cc
  LIBS strider_can LABELS unit can TIMEOUT 60)
add_dependencies(test_can_tools strider-candump strider-canplayer)
