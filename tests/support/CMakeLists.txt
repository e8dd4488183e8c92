# Shared test helpers: allocation counter (STYLE.md 2), paths to the source tree.
add_library(strider_test_support STATIC alloc_counter.cc test_paths.cc)
target_include_directories(strider_test_support PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_test_support PUBLIC GTest::gtest_main PRIVATE strider_warnings)
target_compile_definitions(strider_test_support PRIVATE
  STRIDER_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}"
  STRIDER_BINARY_DIR_FALLBACK="${PROJECT_BINARY_DIR}")
