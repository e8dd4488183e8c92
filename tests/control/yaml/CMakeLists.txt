strider_add_test(NAME test_strict_yaml SOURCES test_strict_yaml.cc LIBS strider_yaml LABELS unit)
