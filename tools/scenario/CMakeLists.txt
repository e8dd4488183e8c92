# strider_scenario: scenario files, command profiles, ground-truth metrics, report JSON.
find_package(yaml-cpp REQUIRED)
add_library(strider_scenario STATIC scenario.cc command_profile.cc metrics.cc json_writer.cc)
target_include_directories(strider_scenario PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_scenario PUBLIC Eigen3::Eigen PRIVATE yaml-cpp strider_warnings)
