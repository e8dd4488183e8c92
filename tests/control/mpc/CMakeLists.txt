strider_add_test(NAME test_srb_model SOURCES test_srb_model.cc LIBS strider_mpc LABELS unit mpc)
strider_add_test(NAME test_srb_mpc SOURCES test_srb_mpc.cc LIBS strider_mpc LABELS unit mpc qp)
strider_add_test(NAME test_srb_mpc_closed_loop SOURCES test_srb_mpc_closed_loop.cc LIBS strider_mpc LABELS unit mpc)
