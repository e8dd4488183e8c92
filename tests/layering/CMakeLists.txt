strider_add_test(NAME test_layering SOURCES test_layering.cc LABELS unit)
