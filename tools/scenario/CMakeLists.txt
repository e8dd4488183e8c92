# strider_scenario: scenario files, command profiles, ground-truth metrics, report JSON.
add_library(strider_scenario STATIC scenario.cc command_profile.cc metrics.cc gait_quality.cc json_writer.cc)
target_include_directories(strider_scenario PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_scenario PUBLIC Eigen3::Eigen PRIVATE strider_yaml strider_plant_scenario strider_warnings)

# strider_sil: plant + cascade controller in one process.
# can_round_trip: the sensor and command values through the CAN codecs (docs/can-protocol.md).
add_library(strider_sil STATIC sil_run.cc can_round_trip.cc)
target_include_directories(strider_sil PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_sil PUBLIC strider_scenario strider_controller strider_plant
  PRIVATE strider_can_protocol strider_warnings)

# strider_child_process: a child process with its output in a log file (also used by the
# strider-monitor tests).
add_library(strider_child_process STATIC child_process.cc)
target_include_directories(strider_child_process PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_child_process PRIVATE strider_warnings)

# strider_hil: strider-plant and striderd as child processes, commands over DDS.
add_library(strider_hil STATIC hil_run.cc)
target_include_directories(strider_hil PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_hil PUBLIC strider_sil strider_child_process PRIVATE strider_dds strider_daemon_config strider_warnings)

add_executable(strider-scenario main.cc)
add_dependencies(strider-scenario striderd strider-plant)
target_compile_definitions(strider-scenario PRIVATE STRIDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(strider-scenario PRIVATE strider_hil strider_sil strider_warnings)
