# Install layout and Debian package (docs/deployment.md "Install layout"):
#   PREFIX/bin/          striderd, strider-plant, strider-scenario, the CAN tools
#   /etc/strider/        striderd.yaml (the robot's: SocketCAN buses) and the files it names,
#                        relative to it: robot/ (URDF + YAML), controller/, can/ (map, DBC), dds/
#   /lib/systemd/system  striderd.service, strider-plant.service, strider-can@.service,
#                        strider-vcan@.service
#   PREFIX/share/strider scenarios (strider-scenario run /usr/share/strider/scenarios/stand.yaml ...)
# The DEB (cpack -G DEB) is built from these same rules with PREFIX = /usr.
# Prefix /usr by default: the package, the units' ExecStart paths and /etc/strider belong to
# the system (a source install elsewhere: -DCMAKE_INSTALL_PREFIX=...).
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX "/usr" CACHE PATH "Install prefix" FORCE)
endif()
include(GNUInstallDirs)

set(STRIDER_INSTALL_CONFDIR "/etc/strider" CACHE PATH "Where the configuration goes (absolute)")
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_get_variable(_strider_unitdir systemd systemdsystemunitdir)
endif()
if(NOT _strider_unitdir)
  set(_strider_unitdir "/lib/systemd/system")
endif()
set(STRIDER_INSTALL_UNITDIR "${_strider_unitdir}" CACHE PATH "systemd system unit directory (absolute)")

# ---- binaries -------------------------------------------------------------------
set(_strider_programs striderd strider-plant strider-scenario strider-candump strider-canplayer
    strider-can-dbc strider-controller-config strider-vcan-setup)
foreach(_p IN LISTS _strider_programs)
  if(TARGET ${_p})
    install(TARGETS ${_p} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT strider)
  endif()
endforeach()

# ---- configuration ----------------------------------------------------------------
# The robot's striderd.yaml is config/striderd.yaml with the buses on SocketCAN and DDS on
# Cyclone's default interface selection (the development file keeps the virtual bus and the
# loopback-only DDS XML). Each replaced line must exist verbatim: a change to the source file
# that breaks the substitution stops the configure step instead of installing a wrong file.
file(READ ${STRIDER_CONFIG_DIR}/striderd.yaml _strider_yaml)
function(strider_replace_text from to)
  string(FIND "${_strider_yaml}" "${from}" _at)
  if(_at EQUAL -1)
    message(FATAL_ERROR "cmake/StriderInstall.cmake: config/striderd.yaml has no text '${from}'")
  endif()
  string(REPLACE "${from}" "${to}" _out "${_strider_yaml}")
  set(_strider_yaml "${_out}" PARENT_SCOPE)
endfunction()
strider_replace_text("bus: virtual:strider               #" "bus: socketcan                     #")
strider_replace_text("  config: dds/loopback.xml       # Cyclone DDS XML (loopback only)"
                     "  config: \"\"                       # Cyclone DDS XML (dds/loopback.xml: this computer only)")
string(PREPEND _strider_yaml
  "# Installed by strider (cmake/StriderInstall.cmake from config/striderd.yaml): the robot's\n"
  "# configuration, CAN buses on SocketCAN (systemd/strider-can@.service brings them up).\n"
  "# The stand-in plant: STRIDERD_ARGS=\"--bus virtual:strider\" in /etc/default/striderd.\n")
file(WRITE ${CMAKE_BINARY_DIR}/deploy/striderd.yaml "${_strider_yaml}")

install(FILES ${CMAKE_BINARY_DIR}/deploy/striderd.yaml DESTINATION ${STRIDER_INSTALL_CONFDIR} COMPONENT strider)
install(DIRECTORY ${STRIDER_CONFIG_DIR}/robot ${STRIDER_CONFIG_DIR}/controller ${STRIDER_CONFIG_DIR}/can
                  ${STRIDER_CONFIG_DIR}/dds
        DESTINATION ${STRIDER_INSTALL_CONFDIR} COMPONENT strider)
install(FILES ${PROJECT_SOURCE_DIR}/systemd/striderd.default DESTINATION /etc/default RENAME striderd
        COMPONENT strider)
install(DIRECTORY ${STRIDER_CONFIG_DIR}/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/strider COMPONENT strider)

# ---- systemd units -------------------------------------------------------------------
# systemd/*.service name /usr/bin/...; another prefix gets its bin directory substituted.
foreach(_u striderd.service strider-plant.service strider-can@.service strider-vcan@.service)
  file(READ ${PROJECT_SOURCE_DIR}/systemd/${_u} _text)
  string(REPLACE "=/usr/bin/" "=${CMAKE_INSTALL_FULL_BINDIR}/" _text "${_text}")
  file(WRITE ${CMAKE_BINARY_DIR}/deploy/systemd/${_u} "${_text}")
  install(FILES ${CMAKE_BINARY_DIR}/deploy/systemd/${_u} DESTINATION ${STRIDER_INSTALL_UNITDIR} COMPONENT strider)
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${STRIDER_CONFIG_DIR}/striderd.yaml ${PROJECT_SOURCE_DIR}/systemd/striderd.service
  ${PROJECT_SOURCE_DIR}/systemd/strider-plant.service ${PROJECT_SOURCE_DIR}/systemd/strider-can@.service
  ${PROJECT_SOURCE_DIR}/systemd/strider-vcan@.service)

install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/deployment.md ${PROJECT_SOURCE_DIR}/docs/tuning.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT strider OPTIONAL)

# ---- Debian package ---------------------------------------------------------------
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "strider")
set(CPACK_PACKAGE_VENDOR "strider")
set(CPACK_PACKAGE_CONTACT "strider maintainers <strider@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Real-time cascade MPC + THOC controller daemon for the strider hydraulic biped")
set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "misc")
# Runtime libraries of the Debian packages the binaries link (scripts/install-deps has the
# -dev packages); iproute2 for strider-can@ / strider-vcan@, kmod for modprobe vcan.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "iproute2, kmod, systemd")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "linux-image-rt-amd64, can-utils, rt-tests")
# Every file under /etc is a conffile: an upgrade keeps the robot's edited gains and CAN map.
set(_strider_conffiles "${STRIDER_INSTALL_CONFDIR}/striderd.yaml\n/etc/default/striderd\n")
foreach(_d robot controller can dds)
  file(GLOB_RECURSE _files RELATIVE ${STRIDER_CONFIG_DIR} ${STRIDER_CONFIG_DIR}/${_d}/*)
  list(SORT _files)
  foreach(_f IN LISTS _files)
    string(APPEND _strider_conffiles "${STRIDER_INSTALL_CONFDIR}/${_f}\n")
  endforeach()
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/deploy/debian/conffiles "${_strider_conffiles}")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${CMAKE_BINARY_DIR}/deploy/debian/conffiles")
include(CPack)
