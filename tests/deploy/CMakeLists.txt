# Deployment: the install layout and the Debian package run from a staging root
# (cmake --install with DESTDIR; cpack -G DEB + dpkg-deb -x), and systemd-analyze verify on
# every unit against the staged install. Shell tests: they drive the installed binaries as
# an engineer would (docs/deployment.md).
add_test(NAME test_deploy_install
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(test_deploy_install PROPERTIES LABELS "deploy" TIMEOUT 900)
add_test(NAME test_systemd_units
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_systemd_units.sh ${PROJECT_BINARY_DIR})
set_tests_properties(test_systemd_units PROPERTIES LABELS "deploy" TIMEOUT 300)
