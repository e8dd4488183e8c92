# CAN tools: DBC generator, candump / canplayer for the strider bus URIs.
add_executable(strider-can-dbc dbc_main.cc)
target_link_libraries(strider-can-dbc PRIVATE strider_can_protocol strider_warnings)
add_executable(strider-candump candump_main.cc)
target_link_libraries(strider-candump PRIVATE strider_can strider_warnings)
add_executable(strider-canplayer canplayer_main.cc)
target_link_libraries(strider-canplayer PRIVATE strider_can strider_warnings)
