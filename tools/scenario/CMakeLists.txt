# strider_scenario: scenario files, command profiles, ground-truth metrics, report JSON.
find_package(yaml-cpp REQUIRED)
add_library(strider_scenario STATIC scenario.cc command_profile.cc metrics.cc json_writer.cc)
target_include_directories(strider_scenario PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_scenario PUBLIC Eigen3::Eigen PRIVATE yaml-cpp strider_warnings)

# strider_sil: plant + cascade controller in one process.
add_library(strider_sil STATIC sil_run.cc)
target_include_directories(strider_sil PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_sil PUBLIC strider_scenario strider_controller strider_plant PRIVATE strider_warnings)

add_executable(strider-scenario main.cc)
target_compile_definitions(strider-scenario PRIVATE STRIDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(strider-scenario PRIVATE strider_sil strider_warnings)
