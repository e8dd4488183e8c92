add_library(strider_mpc
  srb_model.cc
  strip_foot_cone.cc
  srb_mpc.cc)
target_include_directories(strider_mpc PUBLIC ${STRIDER_INCLUDE_ROOT})
# strider_qp is defined in control/qp (added after this directory; CMake resolves it at generate time).
target_link_libraries(strider_mpc PUBLIC Eigen3::Eigen strider_qp PRIVATE strider_warnings)
