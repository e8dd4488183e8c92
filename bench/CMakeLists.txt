# One Google Benchmark binary, BUILD/bin/strider_bench. Every bench_*.cc here is
# compiled in; it links every strider library target that exists.
file(GLOB STRIDER_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
if(STRIDER_BENCH_SOURCES)
  add_executable(strider_bench ${STRIDER_BENCH_SOURCES})
  target_include_directories(strider_bench PRIVATE ${STRIDER_INCLUDE_ROOT})
  target_link_libraries(strider_bench PRIVATE benchmark::benchmark_main strider_warnings)
  target_compile_definitions(strider_bench PRIVATE STRIDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  foreach(lib strider_model strider_qp strider_mpc strider_gait strider_thoc strider_estimation
              strider_hydraulics strider_robot_config strider_controller strider_can strider_can_protocol
              strider_plant strider_mujoco strider_sil)
    if(TARGET ${lib})
      target_link_libraries(strider_bench PRIVATE ${lib})
    endif()
  endforeach()
endif()
