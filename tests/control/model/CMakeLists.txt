strider_add_test(NAME test_model_mujoco SOURCES test_model_mujoco.cc
  LIBS strider_model strider_mujoco LABELS dynamics unit)
strider_add_test(NAME test_model_properties SOURCES test_model_properties.cc
  LIBS strider_model LABELS dynamics unit)
strider_add_test(NAME test_model_load SOURCES test_model_load.cc
  LIBS strider_model LABELS unit)
