# Fuzz targets (issue 13), one source each, built two ways:
#  - STRIDER_FUZZ=ON (clang, scripts/fuzz): libFuzzer executables under ASan + UBSan, run for a
#    bounded time on a copy of corpus/NAME;
#  - otherwise (the g++ test build): each linked with replay_main.cc and registered as a ctest
#    (label fuzz) that runs the committed corpus/NAME once.
function(strider_add_fuzz_target NAME)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${NAME} ${NAME}.cc ${F_SOURCES})
  target_include_directories(${NAME} PRIVATE ${STRIDER_INCLUDE_ROOT})
  target_link_libraries(${NAME} PRIVATE ${F_LIBS} strider_warnings)
  target_compile_definitions(${NAME} PRIVATE STRIDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(STRIDER_FUZZ)
    target_link_options(${NAME} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${NAME} PRIVATE replay_main.cc)
    add_test(NAME ${NAME}_corpus COMMAND ${NAME} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${NAME})
    set_tests_properties(${NAME}_corpus PROPERTIES LABELS "unit;fuzz" TIMEOUT 120)
    add_dependencies(strider_unit_tests ${NAME})
  endif()
endfunction()

strider_add_fuzz_target(fuzz_can_codecs SOURCES decode_all.cc LIBS strider_can_protocol)
strider_add_fuzz_target(fuzz_candump LIBS strider_can)
strider_add_fuzz_target(fuzz_config SOURCES fuzz_input_file.cc
  LIBS strider_daemon_config strider_controller strider_can_protocol strider_robot_config)
strider_add_fuzz_target(fuzz_scenario SOURCES fuzz_input_file.cc LIBS strider_scenario strider_plant_scenario)
find_package(CycloneDDS REQUIRED)
# The command handler: the reader's C-sample conversion (strider_dds internals, hence the
# generated header's directory) and validate_command, compiled from the daemon's source.
strider_add_fuzz_target(fuzz_command SOURCES ${PROJECT_SOURCE_DIR}/daemon/striderd/command_intake.cc
  LIBS strider_dds strider_supervisor CycloneDDS::ddsc)
target_include_directories(fuzz_command PRIVATE ${PROJECT_BINARY_DIR}/daemon/telemetry/generated)
add_dependencies(fuzz_command strider_dds)
