# strider_can: CanBus interface, URI factory, SocketCAN and virtual-bus backends, frame timing.
add_library(strider_can STATIC
  can_bus.cc can_uri.cc candump_log.cc frame_timing.cc open_can_bus.cc
  socketcan/socketcan_bus.cc
  virtual/wire.cc virtual/hub.cc virtual/virtual_can_bus.cc)
target_include_directories(strider_can PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_can PRIVATE strider_warnings)
