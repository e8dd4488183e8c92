# strider_can_protocol: the frame table, codecs, bus-load model, CAN map and DBC writer.
add_library(strider_can_protocol STATIC
  frame_table.cc field_codec.cc codecs.cc bus_load.cc can_map.cc dbc_writer.cc)
target_include_directories(strider_can_protocol PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_can_protocol PUBLIC strider_can PRIVATE strider_warnings strider_yaml)
