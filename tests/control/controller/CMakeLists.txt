find_package(yaml-cpp REQUIRED)
strider_add_test(NAME test_controller_settings SOURCES test_controller_settings.cc
  LIBS strider_controller yaml-cpp LABELS unit)
