# LCM monitoring and run logs (issue 7).
# Unit tests need nothing but the build; the round-trip tests run the real LCM
# tools over multicast, each test process in its own network namespace with
# multicast routed over loopback only (needs root; skipped with the reason otherwise).
find_program(LCM_LOGGER lcm-logger REQUIRED)
find_program(LCM_LOGPLAYER lcm-logplayer REQUIRED)

add_library(hil_lcm_test_support STATIC
  support/loopback_multicast.cpp
  support/subprocess.cpp
  support/test_snapshots.cpp
  support/csv_table.cpp)
target_include_directories(hil_lcm_test_support PUBLIC support)
target_link_libraries(hil_lcm_test_support PUBLIC hil_monitor)
target_compile_definitions(hil_lcm_test_support PUBLIC
  HIL_LOG_EXE="$<TARGET_FILE:hil-log>"
  LCM_LOGGER_EXE="${LCM_LOGGER}"
  LCM_LOGPLAYER_EXE="${LCM_LOGPLAYER}")
add_dependencies(hil_lcm_test_support hil-log)
hil_warnings(hil_lcm_test_support)

hil_gtest(NAME test_lcm_monitor
  SOURCES test_latency_percentile.cpp test_messages.cpp test_command_message.cpp
          test_publisher_config.cpp test_command_auth.cpp test_command_gate.cpp
  LIBS hil_monitor hil_log_reader hil_lcm_test_support)

hil_gtest(NAME test_lcm_log_file
  SOURCES test_log_file.cpp test_hil_log_cli.cpp
  LIBS hil_log_reader hil_monitor hil_lcm_test_support)

# Real LCM on loopback multicast; HIL_LCM_ROUNDTRIP_S sets the round trip's
# length (default 5 s; the issue's acceptance run is 60 s).
# RUN_SERIAL: a test running beside it at a higher real-time priority (the rt
# loop tests) starves lcm-logger and loses states that the transport did not;
# hence hil_gtest's steps spelled out here with that one property added.
add_executable(test_lcm_roundtrip test_lcm_roundtrip.cpp)
hil_warnings(test_lcm_roundtrip)
target_link_libraries(test_lcm_roundtrip PRIVATE hil_monitor hil_log_reader hil_lcm_test_support
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(test_lcm_roundtrip PRIVATE HIL_COMMAND_EXE="$<TARGET_FILE:hil-command>")
add_dependencies(test_lcm_roundtrip hil-command)
gtest_discover_tests(test_lcm_roundtrip
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  PROPERTIES LABELS unit RUN_SERIAL TRUE ENVIRONMENT "HIL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  DISCOVERY_TIMEOUT 60)

# The loop's p99 wake-up latency with the publisher at 1 kHz vs without (10 s).
hil_gtest(NAME test_lcm_publisher_timing
  SOURCES test_publisher_timing.cpp
  LIBS hil_monitor hil_lcm_test_support
  LABELS timing)

# hil-sim's start-up check of the command key file (exit 3), through --check.
add_test(NAME hil_sim_command_key_check
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil-sim-key-check $<TARGET_FILE:hil-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(hil_sim_command_key_check PROPERTIES LABELS unit)

# libFuzzer target (clang, HIL_FUZZ=ON): HIL_COMMAND datagrams through the command
# gate, tag check included; the gate's sources compiled once more with coverage.
if(HIL_FUZZ)
  set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  set(monitor_src ${PROJECT_SOURCE_DIR}/lcmtypes/monitor/src)
  add_executable(fuzz_lcm_command fuzz/fuzz_command.cpp ${monitor_src}/command_gate.cpp
                 ${monitor_src}/command_auth.cpp ${monitor_src}/command_message.cpp)
  hil_warnings(fuzz_lcm_command)
  target_include_directories(fuzz_lcm_command PRIVATE ${PROJECT_SOURCE_DIR}/lcmtypes/monitor/include)
  target_compile_options(fuzz_lcm_command PRIVATE ${fuzz_flags})
  target_link_options(fuzz_lcm_command PRIVATE ${fuzz_flags})
  target_link_libraries(fuzz_lcm_command PRIVATE hil_lcmtypes hil_rt hil_can PkgConfig::SODIUM)
  add_dependencies(fuzz fuzz_lcm_command)
  if(NOT HIL_FUZZ_SECONDS)
    set(HIL_FUZZ_SECONDS 30)
  endif()
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_command_corpus)
  add_test(NAME fuzz_lcm_command
    COMMAND sh -c "mkdir -p \"$2\" && exec \"$1\" -max_total_time=$4 -max_len=4096 -timeout=10 -rss_limit_mb=2048 \"$2\" \"$3\""
            sh $<TARGET_FILE:fuzz_lcm_command> ${corpus}
            ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/command_seeds ${HIL_FUZZ_SECONDS})
  set_tests_properties(fuzz_lcm_command PROPERTIES LABELS fuzz)
endif()
