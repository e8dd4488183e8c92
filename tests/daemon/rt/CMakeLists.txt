strider_add_test(NAME test_rt_buffers SOURCES test_rt_buffers.cc LIBS strider_rt LABELS unit daemon)
