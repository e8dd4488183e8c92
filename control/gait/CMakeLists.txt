add_library(strider_gait
  gait_scheduler.cc
  landing_reference.cc
  foot_placement.cc
  stance_ramp.cc
  swing_trajectory.cc)
target_include_directories(strider_gait PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_gait PUBLIC Eigen3::Eigen PRIVATE strider_warnings)
