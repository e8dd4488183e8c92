# strider_estimation: IMU orientation filter, base Kalman filter (IMU + leg
# kinematics), contact-force estimator. Pure code: Eigen only (docs/estimation.md).
add_library(strider_estimation STATIC
  base_kalman_filter.cc
  contact_force_estimator.cc
  estimator_status.cc
  euler_zyx.cc
  orientation_filter.cc
  state_estimator.cc)
target_include_directories(strider_estimation PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_estimation PUBLIC Eigen3::Eigen PRIVATE strider_warnings)
