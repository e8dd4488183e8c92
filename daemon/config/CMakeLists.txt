# strider_daemon_config: striderd's configuration (config/striderd.yaml) and its loader.
add_library(strider_daemon_config STATIC daemon_config.cc)
target_include_directories(strider_daemon_config PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_daemon_config PRIVATE strider_yaml strider_warnings)
