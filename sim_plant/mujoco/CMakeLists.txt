# strider_mujoco: MuJoCo loading shared by the plant and by the dynamics tests.
# Debian's mujocoConfig.cmake names a qhull include directory the -dev package
# does not ship, so the library and header are located directly.
find_library(MUJOCO_LIBRARY NAMES mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR NAMES mujoco/mujoco.h REQUIRED)
add_library(strider_mujoco STATIC floating_model.cc)
target_include_directories(strider_mujoco PUBLIC ${STRIDER_INCLUDE_ROOT})
target_include_directories(strider_mujoco SYSTEM PUBLIC ${MUJOCO_INCLUDE_DIR})
target_link_libraries(strider_mujoco PUBLIC ${MUJOCO_LIBRARY} PRIVATE strider_warnings)
