strider_add_test(NAME test_readiness_check SOURCES test_readiness_check.cc
  LIBS strider_check LABELS unit daemon deploy)
