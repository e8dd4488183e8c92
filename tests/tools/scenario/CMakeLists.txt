strider_add_test(NAME test_scenario SOURCES test_scenario.cc test_metrics.cc
  LIBS strider_scenario LABELS unit)
strider_add_test(NAME test_closed_loop SOURCES test_closed_loop.cc
  LIBS strider_sil LABELS closed_loop TIMEOUT 600)
