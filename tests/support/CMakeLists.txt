# Shared test helpers: allocation counter (STYLE.md 2), paths to the source tree, file text.
add_library(strider_test_support STATIC alloc_counter.cc test_paths.cc plant_process.cc load_error.cc file_text.cc)
target_include_directories(strider_test_support PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_test_support PUBLIC GTest::gtest_main PRIVATE strider_warnings)
target_compile_definitions(strider_test_support PRIVATE
  STRIDER_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}"
  STRIDER_BINARY_DIR_FALLBACK="${PROJECT_BINARY_DIR}")
# The malloc interposers (alloc_counter.cc) must be in every executable linking this library,
# also one that never calls the counter: an archive member is linked only when a symbol of it
# is referenced, so every consumer's link references its anchor.
target_link_options(strider_test_support INTERFACE "LINKER:--undefined=strider_alloc_counter_anchor")

strider_add_test(NAME test_alloc_counter
  SOURCES test_alloc_counter.cc
  LIBS Eigen3::Eigen Threads::Threads
  LABELS unit)
