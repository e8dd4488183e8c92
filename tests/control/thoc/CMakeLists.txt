strider_add_test(NAME test_thoc SOURCES test_thoc.cc LIBS strider_thoc strider_model LABELS unit qp)
