# strider_dds: the DDS layer of striderd and the tools (ARCHITECTURE.md, DDS).
# strider.idl -> C by Cyclone's idlc at build time (into the build tree), compiled without
# strider_warnings (generated code is not ours to fix), plus the C++ wrappers in
# namespace strider::dds. The generated C structs stay private: public headers hold plain
# C++ messages and no Cyclone includes.
find_package(CycloneDDS REQUIRED)               # Debian: cyclonedds-dev
find_program(STRIDER_IDLC idlc REQUIRED)        # Debian: cyclonedds-tools

set(_strider_idl ${CMAKE_CURRENT_SOURCE_DIR}/strider.idl)
set(_strider_idl_out ${CMAKE_CURRENT_BINARY_DIR}/generated/idl)
add_custom_command(
  OUTPUT ${_strider_idl_out}/strider.c ${_strider_idl_out}/strider.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_strider_idl_out}
  COMMAND ${STRIDER_IDLC} -l c -o ${_strider_idl_out} ${_strider_idl}
  DEPENDS ${_strider_idl}
  COMMENT "idlc: strider.idl -> generated/idl/strider.{c,h}"
  VERBATIM)

# The generated types, compiled as C without strider_warnings; linked into strider_dds only.
add_library(strider_dds_types OBJECT ${_strider_idl_out}/strider.c ${_strider_idl_out}/strider.h)
target_include_directories(strider_dds_types PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(strider_dds_types PUBLIC CycloneDDS::ddsc)

add_library(strider_dds STATIC
  dds_domain.cc dds_security.cc topic_writer.cc topic_reader.cc robot_state_msg.cc
  detail/endpoint.cc detail/msg_convert.cc)
target_include_directories(strider_dds PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_dds PRIVATE strider_dds_types strider_warnings)
