# strider_estimation: IMU orientation filter, base Kalman filter (IMU + leg
# kinematics), contact-force estimator (docs/estimation.md). Pure code; the filters
# need only Eigen, the model adapter and the Euler angles of BaseState use strider_model.
add_library(strider_estimation STATIC
  base_kalman_filter.cc
  contact_force_estimator.cc
  estimator_status.cc
  leg_kinematics_adapter.cc
  momentum_observer.cc
  orientation_filter.cc
  state_estimator.cc)
target_include_directories(strider_estimation PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_estimation PUBLIC Eigen3::Eigen strider_model PRIVATE strider_warnings)
