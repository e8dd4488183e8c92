# strider_yaml: the one strict YAML reader every configuration loader uses (robot, controller,
# CAN map, scenarios, striderd). yaml-cpp stays behind it (PRIVATE): no loader sees YAML::Node.
find_package(yaml-cpp REQUIRED)
add_library(strider_yaml STATIC strict_yaml.cc)
target_include_directories(strider_yaml PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_yaml PUBLIC Eigen3::Eigen PRIVATE yaml-cpp strider_warnings)
