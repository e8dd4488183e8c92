# strider_add_test(NAME name SOURCES a.cc ... [LIBS ...] LABELS unit qp ... [TIMEOUT s])
# Builds BUILD/bin/<name>, registers it with ctest (one ctest entry per binary,
# so the gtest summary stays readable) and tags it with the given labels.
# Every test labelled `unit` is also a dependency of the target strider_unit_tests, so that
# one `cmake --build --target strider_unit_tests -jN` builds the unit suite in parallel
# (scripts/sanitize; a list of targets would be built one after another).
if(NOT TARGET strider_unit_tests)
  add_custom_target(strider_unit_tests)
endif()
function(strider_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_NAME OR NOT T_SOURCES OR NOT T_LABELS)
    message(FATAL_ERROR "strider_add_test needs NAME, SOURCES and LABELS")
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} strider_test_support GTest::gtest strider_warnings)
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} --gtest_color=no)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  if("unit" IN_LIST T_LABELS)
    add_dependencies(strider_unit_tests ${T_NAME})
  endif()
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "STRIDER_SOURCE_DIR=${PROJECT_SOURCE_DIR};STRIDER_BINARY_DIR=${PROJECT_BINARY_DIR}")
endfunction()
