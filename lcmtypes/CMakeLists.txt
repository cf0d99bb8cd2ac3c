# LCM message types (package hil). The C++ headers are generated at build time
# into the build tree, never committed; with liblcm-java installed a jar is
# built too, so that lcm-spy can decode our channels.
set(HIL_LCM_TYPES hil_state_t hil_stats_t hil_can_frame_t hil_command_t)
set(HIL_LCM_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)

set(lcm_sources "")
set(cpp_headers "")
foreach(type ${HIL_LCM_TYPES})
  list(APPEND lcm_sources ${CMAKE_CURRENT_SOURCE_DIR}/${type}.lcm)
  list(APPEND cpp_headers ${HIL_LCM_GEN_DIR}/hil/${type}.hpp)
endforeach()

add_custom_command(
  OUTPUT ${cpp_headers}
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${HIL_LCM_GEN_DIR} ${lcm_sources}
  DEPENDS ${lcm_sources}
  COMMENT "lcm-gen --cpp: hil LCM types"
  VERBATIM)
add_custom_target(hil_lcmtypes_cpp DEPENDS ${cpp_headers})

add_library(hil_lcmtypes INTERFACE)
# SYSTEM: the generated code is not ours to make -Wconversion clean.
target_include_directories(hil_lcmtypes SYSTEM INTERFACE ${HIL_LCM_GEN_DIR})
target_link_libraries(hil_lcmtypes INTERFACE PkgConfig::LCM)
add_dependencies(hil_lcmtypes hil_lcmtypes_cpp)

# Java types for lcm-spy, when liblcm-java (lcm.jar) and a JDK are present.
find_file(LCM_JAR lcm.jar PATHS /usr/share/java /usr/local/share/java)
find_program(JAVAC javac)
find_program(JAR_TOOL jar)
if(LCM_JAR AND JAVAC AND JAR_TOOL)
  set(java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
  set(java_sources "")
  foreach(type ${HIL_LCM_TYPES})
    list(APPEND java_sources ${java_dir}/src/hil/${type}.java)
  endforeach()
  set(HIL_LCM_JAR ${CMAKE_CURRENT_BINARY_DIR}/hil_lcmtypes.jar)
  add_custom_command(
    OUTPUT ${HIL_LCM_JAR}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${java_dir}/src ${java_dir}/classes
    COMMAND ${LCM_GEN} --java --jpath ${java_dir}/src ${lcm_sources}
    COMMAND ${JAVAC} -nowarn -cp ${LCM_JAR} -d ${java_dir}/classes ${java_sources}
    COMMAND ${JAR_TOOL} cf ${HIL_LCM_JAR} -C ${java_dir}/classes .
    DEPENDS ${lcm_sources}
    COMMENT "lcm-gen --java + javac: hil_lcmtypes.jar for lcm-spy"
    VERBATIM)
  add_custom_target(hil_lcmtypes_jar ALL DEPENDS ${HIL_LCM_JAR})
  install(FILES ${HIL_LCM_JAR} DESTINATION ${CMAKE_INSTALL_DATADIR}/java)
  set(HIL_LCM_JAR ${HIL_LCM_JAR} PARENT_SCOPE)  # for tools/hil-spy
else()
  message(STATUS "lcmtypes: liblcm-java or a JDK missing, no jar for lcm-spy")
endif()

add_subdirectory(monitor)
