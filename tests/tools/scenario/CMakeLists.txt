strider_add_test(NAME test_scenario SOURCES test_scenario.cc test_metrics.cc
  LIBS strider_scenario LABELS unit)
