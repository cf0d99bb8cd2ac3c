# hil-spy: a launcher for LCM's spy with our types jar (a shell script, configured
# twice: the build tree's copy points at the build's jar, the installed copy at
# the installed one, relative to itself so that `cmake --install --prefix` works).
if(NOT HIL_LCM_JAR)
  message(STATUS "hil-spy: no types jar (liblcm-java or a JDK missing), no hil-spy")
  return()
endif()
find_file(JCHART2D_JAR jchart2d.jar PATHS /usr/share/java /usr/local/share/java)
if(NOT JCHART2D_JAR)
  message(STATUS "hil-spy: jchart2d.jar not found (libjchart2d-java): the spy cannot chart")
  set(JCHART2D_JAR /usr/share/java/jchart2d.jar)
endif()

# The URL hil-sim publishes on by default, from its one definition.
file(STRINGS ${PROJECT_SOURCE_DIR}/lcmtypes/monitor/include/hil/monitor/channels.hpp url_line
     REGEX "kDefaultLcmUrl = \"")
string(REGEX REPLACE ".*kDefaultLcmUrl = \"([^\"]+)\".*" "\\1" HIL_SPY_DEFAULT_URL "${url_line}")
if(NOT HIL_SPY_DEFAULT_URL MATCHES "^udpm://")
  message(FATAL_ERROR "hil-spy: cannot read kDefaultLcmUrl from channels.hpp")
endif()

set(HIL_SPY_LCM_JAR ${LCM_JAR})
set(HIL_SPY_JCHART2D_JAR ${JCHART2D_JAR})
set(permissions FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
    WORLD_READ WORLD_EXECUTE)

set(HIL_SPY_TYPES_JAR ${HIL_LCM_JAR})
configure_file(hil-spy.in ${CMAKE_CURRENT_BINARY_DIR}/hil-spy @ONLY ${permissions})

file(RELATIVE_PATH bin_to_jar ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/java/hil_lcmtypes.jar)
set(HIL_SPY_TYPES_JAR "$(dirname \"$(readlink -f \"$0\")\")/${bin_to_jar}")
configure_file(hil-spy.in ${CMAKE_CURRENT_BINARY_DIR}/install/hil-spy @ONLY ${permissions})
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/install/hil-spy DESTINATION ${CMAKE_INSTALL_BINDIR})
