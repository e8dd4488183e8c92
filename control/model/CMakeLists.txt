# strider_model: URDF -> rigid-body tree, kinematics and dynamics (no IO beyond loading).
find_package(urdfdom REQUIRED)
add_library(strider_model STATIC
  load_model.cc data.cc configuration.cc kinematics.cc composite.cc dynamics.cc center_of_mass.cc)
target_include_directories(strider_model PUBLIC ${STRIDER_INCLUDE_ROOT})
target_include_directories(strider_model SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(strider_model PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model ${urdfdom_LIBRARIES} strider_warnings)
