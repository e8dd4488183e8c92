# strider_mujoco: MuJoCo loading shared by the plant and by the dynamics tests.
find_package(mujoco REQUIRED)
add_library(strider_mujoco STATIC floating_model.cc)
target_include_directories(strider_mujoco PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_mujoco PUBLIC mujoco::mujoco PRIVATE strider_warnings)
