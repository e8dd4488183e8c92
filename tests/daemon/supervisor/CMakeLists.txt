strider_add_test(NAME test_supervisor SOURCES test_supervisor.cc LIBS strider_supervisor LABELS unit daemon fault)
