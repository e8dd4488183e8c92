# strider_plant_hydraulics: hydraulic actuator and torque-source models (pure C++, no MuJoCo).
add_library(strider_plant_hydraulics STATIC hydraulic_actuator.cc)
target_include_directories(strider_plant_hydraulics PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_plant_hydraulics PRIVATE strider_warnings)
