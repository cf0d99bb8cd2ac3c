hil_gtest(NAME test_rt_loop SOURCES test_periodic_loop.cpp test_handoff.cpp test_latency_summary.cpp
          LIBS hil_rt)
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
