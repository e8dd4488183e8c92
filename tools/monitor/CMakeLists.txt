# strider-monitor: the operator's DDS tool (docs/telemetry.md): live view, --once --json,
# record, plot, cmd, latency. strider_monitor holds the parts the tests use directly.
add_library(strider_monitor STATIC monitor_args.cc telemetry_subscription.cc message_json.cc live_view.cc)
target_include_directories(strider_monitor PUBLIC ${STRIDER_INCLUDE_ROOT})
target_compile_definitions(strider_monitor PRIVATE STRIDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(strider_monitor PUBLIC strider_dds PRIVATE strider_warnings)

add_executable(strider-monitor main.cc live.cc record.cc plot.cc cmd.cc latency.cc)
target_compile_definitions(strider-monitor PRIVATE STRIDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(strider-monitor PRIVATE strider_monitor strider_dds strider_warnings)
