# strider_hydraulics: hydraulic servo law and orifice equations (pure code, real-time safe).
add_library(strider_hydraulics STATIC servo_law.cc)
target_include_directories(strider_hydraulics PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_hydraulics PRIVATE strider_warnings)
