# strider_plant: MuJoCo plant simulation (PlantSim), sensor models, ground-truth log.
add_library(strider_plant STATIC plant_sim.cc plant_variation.cc sensor_suite.cc truth_log.cc)
target_include_directories(strider_plant PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_plant PUBLIC strider_mujoco strider_plant_hydraulics strider_robot_config Eigen3::Eigen
  PRIVATE strider_warnings)
