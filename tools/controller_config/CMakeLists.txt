# strider-controller-config: prints the compiled controller defaults as YAML (regenerates
# config/controller/default.yaml), checks a settings file and shows what it overrides.
add_executable(strider-controller-config main.cc)
target_link_libraries(strider-controller-config PRIVATE strider_controller strider_warnings)
