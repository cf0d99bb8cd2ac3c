# Warning set for every target of ours. No -ffast-math anywhere: the tire models
# guard their 0/0 cases explicitly and need IEEE semantics kept.
function(hil_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
  if(HIL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# A GoogleTest executable registered with ctest, one test per TEST().
#   hil_gtest(NAME test_foo SOURCES a.cpp LIBS hil_model LABELS unit)
function(hil_gtest)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  hil_warnings(${T_NAME})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  # Timing tests measure the machine: nothing else of ours may run beside them.
  set(serial)
  if("timing" IN_LIST T_LABELS)
    set(serial RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${T_NAME}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "HIL_SOURCE_DIR=${PROJECT_SOURCE_DIR}" ${serial}
    DISCOVERY_TIMEOUT 60)
endfunction()

# A Google Benchmark executable, also run by ctest briefly (label bench) so that
# it cannot rot; scripts/bench runs them at full length.
function(hil_benchmark)
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  hil_warnings(${B_NAME})
  target_link_libraries(${B_NAME} PRIVATE ${B_LIBS} benchmark::benchmark)
  add_test(NAME ${B_NAME} COMMAND ${B_NAME} --benchmark_min_time=0.01
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # state.SkipWithError() exits 0: the message is what fails the test.
  set_tests_properties(${B_NAME} PROPERTIES LABELS bench FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")
endfunction()

# hil_library_copy(NAME copy LIBS lib... LINK_DEPS ...): one static library of the
# libraries' sources and include directories, linking LINK_DEPS instead of their
# dependencies (for builds that need the code compiled differently, or less of it).
function(hil_library_copy)
  cmake_parse_arguments(F "" "NAME" "LIBS;LINK_DEPS" ${ARGN})
  set(sources)
  set(includes)
  foreach(lib ${F_LIBS})
    get_target_property(lib_sources ${lib} SOURCES)
    get_target_property(lib_dir ${lib} SOURCE_DIR)
    foreach(source ${lib_sources})
      cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${lib_dir})
      list(APPEND sources ${source})
    endforeach()
    get_target_property(lib_includes ${lib} INCLUDE_DIRECTORIES)
    list(APPEND includes ${lib_includes})
  endforeach()
  add_library(${F_NAME} STATIC ${sources})
  target_include_directories(${F_NAME} PUBLIC ${includes})
  target_link_libraries(${F_NAME} PUBLIC ${F_LINK_DEPS})
  hil_warnings(${F_NAME})
endfunction()
