# Unit tests of the transport (no CAN needed) and integration tests on real vcan
# (label vcan: run natively where the kernel has vcan, else via tests/vm/run-in-vm).
hil_gtest(NAME test_virtual_bus SOURCES test_virtual_bus.cpp LIBS hil_can)
hil_gtest(NAME test_can_frames SOURCES test_frame_check.cpp test_error_frame.cpp LIBS hil_can)
target_include_directories(test_can_frames PRIVATE ${PROJECT_SOURCE_DIR}/can/src)
hil_gtest(NAME test_socketcan_open SOURCES test_socketcan_open.cpp LIBS hil_can)

add_library(hil_vcan_support STATIC vcan_support.cpp)
target_include_directories(hil_vcan_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
hil_warnings(hil_vcan_support)
hil_gtest(NAME test_vcan SOURCES test_vcan.cpp LIBS hil_can hil_vcan_support LABELS vcan)

# Not hil_benchmark(): it needs vcan, so its ctest carries label vcan (a short run).
# Full length, inside the guest:
#   tests/vm/run-in-vm -- build/tests/can/bench_can
add_executable(bench_can bench_can.cpp)
hil_warnings(bench_can)
target_link_libraries(bench_can PRIVATE hil_can hil_vcan_support benchmark::benchmark Threads::Threads)
add_test(NAME bench_can COMMAND bench_can --benchmark_min_time=0.01)
set_tests_properties(bench_can PROPERTIES LABELS vcan SKIP_RETURN_CODE 77
                     ENVIRONMENT HIL_BENCH_CAN_FRAMES=20000
                     FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")  # SkipWithError exits 0
hil_gtest(NAME test_vcan_no_alloc SOURCES test_vcan_no_alloc.cpp LIBS hil_can hil_vcan_support
          hil_test_counting LABELS vcan)
