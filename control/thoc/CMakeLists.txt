add_library(strider_thoc STATIC thoc.cc thoc_settings.cc)
target_include_directories(strider_thoc PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_thoc PUBLIC Eigen3::Eigen strider_model strider_qp strider_mpc PRIVATE strider_warnings)
