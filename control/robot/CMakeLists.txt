# strider_robot_config: robot parameter structs and the strider.yaml loader.
find_package(urdfdom REQUIRED)
add_library(strider_robot_config STATIC load_robot_config.cc)
target_include_directories(strider_robot_config PUBLIC ${STRIDER_INCLUDE_ROOT})
target_include_directories(strider_robot_config SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(strider_robot_config PRIVATE strider_yaml ${urdfdom_LIBRARIES} strider_warnings)
