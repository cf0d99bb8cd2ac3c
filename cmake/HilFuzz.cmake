# libFuzzer support (HIL_FUZZ=ON, clang). Fuzz targets need the code they reach
# compiled with coverage instrumentation, so libraries are compiled once more.

set(HIL_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
set(HIL_FUZZ_SECONDS 30 CACHE STRING "Run time of each fuzz test in ctest")

# hil_fuzzing_copy(NAME copy LIBS lib... LINK_DEPS ...): hil_library_copy, instrumented
# for libFuzzer.
function(hil_fuzzing_copy)
  cmake_parse_arguments(F "" "NAME" "LIBS;LINK_DEPS" ${ARGN})
  hil_library_copy(NAME ${F_NAME} LIBS ${F_LIBS} LINK_DEPS ${F_LINK_DEPS})
  target_compile_options(${F_NAME} PUBLIC -fsanitize=fuzzer-no-link,address,undefined
                                          -fno-sanitize-recover=all)
endfunction()

# hil_fuzz_target(NAME fuzz_x SOURCES a.cpp LIBS ... SEEDS dir [MAX_LEN n] [SECONDS s]):
# the target, part of `fuzz`, and a ctest (label fuzz) that runs it for SECONDS
# (default HIL_FUZZ_SECONDS) from the committed seeds, writing what it finds into
# NAME_corpus in the build tree, not the sources. libFuzzer flags in the environment
# variable HIL_FUZZ_ARGS come last and so win: scripts/fuzz runs the same tests longer.
function(hil_fuzz_target)
  cmake_parse_arguments(F "" "NAME;SEEDS;MAX_LEN;SECONDS" "SOURCES;LIBS" ${ARGN})
  if(NOT F_MAX_LEN)
    set(F_MAX_LEN 4096)
  endif()
  if(NOT F_SECONDS)
    set(F_SECONDS ${HIL_FUZZ_SECONDS})
  endif()
  add_executable(${F_NAME} ${F_SOURCES})
  hil_warnings(${F_NAME})
  target_compile_options(${F_NAME} PRIVATE ${HIL_FUZZ_FLAGS})
  target_link_options(${F_NAME} PRIVATE ${HIL_FUZZ_FLAGS})
  target_link_libraries(${F_NAME} PRIVATE ${F_LIBS})
  add_dependencies(fuzz ${F_NAME})
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/${F_NAME}_corpus)
  add_test(NAME ${F_NAME}
    COMMAND sh -c "mkdir -p \"$2\" && exec \"$1\" -max_total_time=$4 -max_len=$5 -timeout=10 -rss_limit_mb=2048 $HIL_FUZZ_ARGS \"$2\" \"$3\""
            sh $<TARGET_FILE:${F_NAME}> ${corpus} ${F_SEEDS} ${F_SECONDS} ${F_MAX_LEN})
  set_tests_properties(${F_NAME} PROPERTIES LABELS fuzz)
endfunction()
