# Under ThreadSanitizer (build-tsan) the tests of what crosses threads link only the rt,
# can and dbc code: they need none of the model's, which is most of that build.
set(HIL_RT_FOR_THREAD_TESTS hil_rt)
if(HIL_SANITIZE MATCHES "thread")
  hil_library_copy(NAME hil_rt_without_model LIBS hil_rt hil_can hil_dbc
                   LINK_DEPS Eigen3::Eigen yaml-cpp Threads::Threads)
  target_include_directories(hil_rt_without_model PUBLIC ${PROJECT_SOURCE_DIR}/model/include)
  set(HIL_RT_FOR_THREAD_TESTS hil_rt_without_model)
endif()
hil_gtest(NAME test_rt_loop SOURCES test_periodic_loop.cpp test_handoff.cpp test_latency_summary.cpp
          LIBS ${HIL_RT_FOR_THREAD_TESTS})
hil_gtest(NAME test_rt_engine SOURCES test_engine.cpp test_engine_e2e.cpp test_engine_commands.cpp
          test_engine_frame_kinds.cpp test_signal_map.cpp
          LIBS hil_rt)
hil_gtest(NAME test_rt_no_alloc SOURCES test_no_alloc.cpp LIBS hil_rt hil_test_counting)
hil_gtest(NAME test_rt_vcan SOURCES test_vcan_hil_sim.cpp LIBS hil_rt LABELS vcan)
target_compile_definitions(test_rt_vcan PRIVATE HIL_SIM_BINARY="$<TARGET_FILE:hil-sim>")
add_dependencies(test_rt_vcan hil-sim)
hil_gtest(NAME test_rt_timing SOURCES test_loop_timing.cpp LIBS hil_rt LABELS timing)
hil_benchmark(NAME bench_loop SOURCES bench_loop.cpp LIBS hil_rt)
set_tests_properties(bench_loop PROPERTIES ENVIRONMENT "HIL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# libFuzzer targets (clang, HIL_FUZZ=ON; cmake/HilFuzz.cmake) for what reaches the
# engine from outside: hil.yaml, and the ECU's frames with hil.yaml's E2E profiles.
if(HIL_FUZZ)
  hil_fuzzing_copy(NAME hil_rt_fuzzing LIBS hil_rt hil_can
                   LINK_DEPS hil_dbc_fuzzing Eigen3::Eigen yaml-cpp Threads::Threads)
  target_include_directories(hil_rt_fuzzing PUBLIC ${PROJECT_SOURCE_DIR}/model/include)
  foreach(name sim_config engine_rx)
    hil_fuzz_target(NAME fuzz_${name} SOURCES fuzz/fuzz_${name}.cpp LIBS hil_rt_fuzzing
                    SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}_seeds MAX_LEN 16384)
    target_compile_definitions(fuzz_${name} PRIVATE
      HIL_DEFAULT_YAML="${PROJECT_SOURCE_DIR}/config/hil.yaml"
      HIL_DEFAULT_DBC="${PROJECT_SOURCE_DIR}/config/hil.dbc")
  endforeach()
endif()
# The loop and a monitor on two threads; with the hand-off tests also built under
# ThreadSanitizer (HIL_SANITIZE=thread, scripts/test).
hil_gtest(NAME test_rt_threads SOURCES test_loop_threads.cpp LIBS ${HIL_RT_FOR_THREAD_TESTS})
