# strider_controller: the cascade controller's stages (estimation, MPC planner,
# THOC / LMPC whole-body layer, hydraulic servo) and their sequential composition.
add_library(strider_controller STATIC
  command_slew.cc estimation_stage.cc planner_stage.cc posture_integral.cc wbc_stage.cc chamber_pressure_prediction.cc supply_pressure_estimator.cc servo_stage.cc cascade_controller.cc load_controller_settings.cc)
target_include_directories(strider_controller PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_controller PUBLIC strider_model strider_mpc strider_gait strider_thoc
  strider_estimation strider_hydraulics strider_robot_config PRIVATE strider_yaml strider_warnings)
