# hil-spy under a virtual X display (label gui): records a run with lcm-logger,
# replays it with lcm-logplayer and checks what the spy's windows show (channel
# table, field viewer, a chart), read from Swing by a Java agent; screenshots
# are kept in build/tests/spy/artifacts/. Needs root (a private network
# namespace for the multicast), Xvfb, xdotool, xwd, ImageMagick, python3-pil.
add_executable(publish_states publish_states.cpp)
hil_warnings(publish_states)
target_link_libraries(publish_states PRIVATE hil_monitor hil_lcm_test_support)

if(JAVAC AND JAR_TOOL)
  set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probe)
  set(probe_jar ${CMAKE_CURRENT_BINARY_DIR}/spy_probe.jar)
  file(WRITE ${probe_dir}/manifest.txt "Premain-Class: SpyProbe\n")
  add_custom_command(
    OUTPUT ${probe_jar}
    COMMAND ${JAVAC} -nowarn -d ${probe_dir}/classes ${CMAKE_CURRENT_SOURCE_DIR}/SpyProbe.java
    COMMAND ${JAR_TOOL} cfm ${probe_jar} ${probe_dir}/manifest.txt -C ${probe_dir}/classes .
    DEPENDS SpyProbe.java
    COMMENT "javac: spy_probe.jar (the spy test's Swing probe)"
    VERBATIM)
  add_custom_target(spy_probe_jar ALL DEPENDS ${probe_jar})
endif()

find_program(IMAGEMAGICK_CONVERT convert)
add_test(NAME hil_spy_xvfb
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/spy_under_xvfb.sh
          ${PROJECT_BINARY_DIR}/tools/hil-spy/hil-spy $<TARGET_FILE:publish_states>
          ${CMAKE_CURRENT_BINARY_DIR}/spy_probe.jar ${CMAKE_CURRENT_BINARY_DIR}/artifacts
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(hil_spy_xvfb PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 120
  ENVIRONMENT "HIL_CONVERT=${IMAGEMAGICK_CONVERT}")

# The launcher's command line and the installed copy's jar lookup, no display needed.
add_test(NAME hil_spy_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_spy_cli.sh ${PROJECT_BINARY_DIR}/tools/hil-spy/hil-spy
          ${PROJECT_BINARY_DIR}/tools/hil-spy/install/hil-spy ${HIL_LCM_JAR})
set_tests_properties(hil_spy_cli PROPERTIES LABELS unit)
