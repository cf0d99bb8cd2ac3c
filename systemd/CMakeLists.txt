# systemd units for hil-sim. The unit files are generated with the installed
# paths of the binary and the configuration (CMAKE_INSTALL_PREFIX at configure
# time; `cmake --install --prefix` or DESTDIR only relocate where they are copied).
set(HIL_SYSTEMD_UNIT_DIR "lib/systemd/system" CACHE STRING
    "Where to install systemd service units, relative to the prefix")
set(HIL_SYSTEMD_NETWORK_DIR "lib/systemd/network" CACHE STRING
    "Where to install systemd-networkd files, relative to the prefix")

set(HIL_SIM_BINARY "${CMAKE_INSTALL_FULL_BINDIR}/hil-sim")
set(HIL_CONFIG_FILE "${CMAKE_INSTALL_FULL_SYSCONFDIR}/hil-sim/hil.yaml")
set(HIL_DOC_DIR "${CMAKE_INSTALL_FULL_DOCDIR}")
# Both units share one [Service] body so that their hardening cannot drift apart.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/service-body.in HIL_SERVICE_BODY)
string(STRIP "${HIL_SERVICE_BODY}" HIL_SERVICE_BODY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS service-body.in)

set(HIL_UNITS hil-sim.service hil-sim@.service)
foreach(unit ${HIL_UNITS})
  configure_file(${unit}.in ${CMAKE_CURRENT_BINARY_DIR}/${unit} @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${unit} DESTINATION ${HIL_SYSTEMD_UNIT_DIR})
endforeach()
install(FILES 80-vcan0.netdev 80-vcan0.network DESTINATION ${HIL_SYSTEMD_NETWORK_DIR})
# Commands stay off in the units; this drop-in (an example, not active where it is
# installed) turns them on with the key through LoadCredential=.
set(HIL_COMMAND_KEY_FILE "${CMAKE_INSTALL_FULL_SYSCONFDIR}/hil-sim/command.key")
configure_file(hil-sim-commands.conf.in ${CMAKE_CURRENT_BINARY_DIR}/hil-sim-commands.conf @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hil-sim-commands.conf DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/docs/usage.md ${PROJECT_SOURCE_DIR}/docs/systemd.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} OPTIONAL)

# `systemd-analyze verify` on the units as installed (staged with DESTDIR); needs
# the hil-sim binary because verify checks that ExecStart is executable.
if(HIL_BUILD_TESTS AND TARGET hil-sim)
  enable_testing()  # this directory is added before the top level enables testing
  add_test(NAME systemd_units_verify
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verify-units ${PROJECT_BINARY_DIR}
                   ${HIL_SYSTEMD_UNIT_DIR} ${HIL_SIM_BINARY})
  set_tests_properties(systemd_units_verify PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
elseif(HIL_BUILD_TESTS)
  message(STATUS "systemd: no hil-sim target yet, systemd_units_verify not added")
endif()
