strider_add_test(NAME test_dense_qp
  SOURCES test_dense_qp.cc
  LIBS strider_qp
  LABELS unit qp)
strider_add_test(NAME test_hierarchical_qp
  SOURCES test_hierarchical_qp.cc
  LIBS strider_qp
  LABELS unit qp)
