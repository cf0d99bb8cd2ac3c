# DBC parser, codec and E2E tests (label unit), the canmatrix oracle, the
# benchmark, and libFuzzer targets (label fuzz, HIL_FUZZ=ON only).
set(HIL_DBC_TEST_DEFS
  HIL_DBC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HIL_DEFAULT_DBC="${PROJECT_SOURCE_DIR}/config/hil.dbc")

hil_gtest(NAME test_dbc
  SOURCES test_parser.cpp test_parser_errors.cpp test_codec.cpp test_codec_roundtrip.cpp
          test_e2e.cpp test_large_input.cpp test_real_world.cpp
          test_corpus.cpp
  LIBS hil_dbc)
target_compile_definitions(test_dbc PRIVATE ${HIL_DBC_TEST_DEFS})

# Its own executable: hil_test_counting replaces the global operator new.
hil_gtest(NAME test_dbc_no_allocation SOURCES test_no_allocation.cpp LIBS hil_dbc hil_test_counting)
target_compile_definitions(test_dbc_no_allocation PRIVATE ${HIL_DBC_TEST_DEFS})

# The hil-dbc tool on known input; expected output checked by hand against the
# frames of test_codec.cpp.
if(TARGET hil-dbc)
  set(HIL_DBC_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME hil_dbc_decode_sample
    COMMAND sh -c "\"$1\" decode \"$2/codec_cases.dbc\" \"$2/sample.log\" | diff -u \"$2/sample.decoded\" -"
            sh $<TARGET_FILE:hil-dbc> ${HIL_DBC_DATA})
  add_test(NAME hil_dbc_decode_bad_lines_exit_3
    COMMAND sh -c "printf '100#C0\\nnot a frame\\n' | \"$1\" decode \"$2/codec_cases.dbc\"; test $? -eq 3"
            sh $<TARGET_FILE:hil-dbc> ${HIL_DBC_DATA})
  # Found by fuzz_candump_line: a two-digit (FD) length with "remote" read as an FD remote frame.
  add_test(NAME hil_dbc_decode_fd_remote_exit_3
    COMMAND sh -c "printf 'vcan0  100   [08]  remote\\n' | \"$1\" decode \"$2/codec_cases.dbc\" 2>&1; echo \"exit $?\""
            sh $<TARGET_FILE:hil-dbc> ${HIL_DBC_DATA})
  set_tests_properties(hil_dbc_decode_fd_remote_exit_3 PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "CAN FD has no remote frames.*exit 3\n$")
  add_test(NAME hil_dbc_encode_torque
    COMMAND $<TARGET_FILE:hil-dbc> encode ${PROJECT_SOURCE_DIR}/config/hil.dbc ECU_TorqueCmd
            TorqueCmd_FL=100 TorqueCmd_FR=-0.25)
  # 100 Nm / 0.5 = raw 200 = 0xC8; -0.25 / 0.5 = -0.5 rounds half to even: 0.
  set_tests_properties(hil_dbc_encode_torque PROPERTIES PASS_REGULAR_EXPRESSION "^100#C800000000000000\n$")
  add_test(NAME hil_dbc_encode_extended_value_name
    COMMAND $<TARGET_FILE:hil-dbc> encode ${HIL_DBC_DATA}/codec_cases.dbc J1939Speed Selector=High Speed=64)
  set_tests_properties(hil_dbc_encode_extended_value_name PROPERTIES
    PASS_REGULAR_EXPRESSION "^18FEF1FE#0200400000000000\n$")
  add_test(NAME hil_dbc_parse_error_exit_1
    COMMAND sh -c "\"$1\" dump \"$2/bad_byte_order.dbc\" 2>&1; test $? -eq 1"
            sh $<TARGET_FILE:hil-dbc> ${HIL_DBC_DATA})
  set_tests_properties(hil_dbc_parse_error_exit_1 PROPERTIES PASS_REGULAR_EXPRESSION
    "bad_byte_order.dbc:2:14: expected byte order 0 \\(Motorola\\) or 1 \\(Intel\\), found '3'")
  add_test(NAME hil_dbc_help COMMAND $<TARGET_FILE:hil-dbc> --help)
  set_tests_properties(hil_dbc_help PROPERTIES PASS_REGULAR_EXPRESSION "EXIT STATUS")
  # Real-world layouts; expected outputs written by hand from the files.
  set(HIL_DBC_REAL ${HIL_DBC_DATA}/real_world)
  add_test(NAME hil_dbc_dump_warnings
    COMMAND sh -c "cd \"$2\" && \"$1\" dump --warnings sloppy_statements.dbc | diff -u sloppy_statements.warnings -"
            sh $<TARGET_FILE:hil-dbc> ${HIL_DBC_REAL})
  add_test(NAME hil_dbc_strict_overlap_exit_1
    COMMAND sh -c "\"$1\" dump --strict \"$2/overlapping_signals.dbc\" 2>&1; test $? -eq 1"
            sh $<TARGET_FILE:hil-dbc> ${HIL_DBC_REAL})
  set_tests_properties(hil_dbc_strict_overlap_exit_1 PROPERTIES PASS_REGULAR_EXPRESSION
    "overlapping_signals.dbc:7:14: expected signal 'Speed' not to overlap signal 'SpeedRaw'")
  add_test(NAME hil_dbc_decode_wide_integers
    COMMAND sh -c "\"$1\" decode \"$2/wide_integers.dbc\" \"$2/wide_integers.log\" | diff -u \"$2/wide_integers.decoded\" -"
            sh $<TARGET_FILE:hil-dbc> ${HIL_DBC_REAL})
  # 2^64 - 1, 2^53 + 1 (the first integer a double cannot hold), -(2^55 - 1) in 56 bits
  # (two's complement 0x80000000000001), 0xFEDCBA9876543210 big endian.
  foreach(case "U64=18446744073709551615|Wide64|300#FFFFFFFFFFFFFFFF"
               "U64=9007199254740993|Wide64|300#0100000000002000"
               "S56=-36028797018963967|Wide56|301#0100000000008000"
               "M64=18364758544493064720|Motorola64|302#FEDCBA9876543210")
    string(REPLACE "|" ";" fields "${case}")
    list(GET fields 0 assignment)
    list(GET fields 1 message)
    list(GET fields 2 frame)
    add_test(NAME hil_dbc_encode_exact_${assignment}
      COMMAND $<TARGET_FILE:hil-dbc> encode ${HIL_DBC_REAL}/wide_integers.dbc ${message} ${assignment})
    set_tests_properties(hil_dbc_encode_exact_${assignment} PROPERTIES
      PASS_REGULAR_EXPRESSION "^${frame}\n$" LABELS unit)
  endforeach()
  set_tests_properties(hil_dbc_decode_sample hil_dbc_decode_bad_lines_exit_3 hil_dbc_encode_torque
    hil_dbc_encode_extended_value_name hil_dbc_parse_error_exit_1 hil_dbc_help
    hil_dbc_dump_warnings hil_dbc_strict_overlap_exit_1 hil_dbc_decode_wide_integers
    PROPERTIES LABELS unit)
endif()

# Independent oracle: canmatrix reads the same raw values (Debian's python3-canmatrix
# lives in the system interpreter, so prefer /usr/bin/python3 over any other on PATH).
find_program(HIL_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(HIL_SYSTEM_PYTHON3 NAMES python3)
if(TARGET hil-dbc AND HIL_SYSTEM_PYTHON3)
  add_test(NAME dbc_canmatrix_oracle
    COMMAND ${HIL_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/canmatrix_oracle.py
            --hil-dbc $<TARGET_FILE:hil-dbc> --frames 200 --random-messages 40
            ${PROJECT_SOURCE_DIR}/config/hil.dbc ${HIL_DBC_DATA}/codec_cases.dbc
            ${HIL_DBC_DATA}/sloppy.dbc ${HIL_DBC_DATA}/real_world/multiline_nodes.dbc
            ${HIL_DBC_DATA}/real_world/independent_signals.dbc
            ${HIL_DBC_DATA}/real_world/overlapping_signals.dbc
            ${HIL_DBC_DATA}/real_world/sloppy_statements.dbc
            ${HIL_DBC_DATA}/real_world/wide_integers.dbc
            ${HIL_DBC_DATA}/corpus/attributes_everywhere.dbc
            ${HIL_DBC_DATA}/corpus/bom_crlf_whitespace.dbc
            ${HIL_DBC_DATA}/corpus/latin1_comments.dbc
            ${HIL_DBC_DATA}/corpus/multiline_sections.dbc
            ${HIL_DBC_DATA}/corpus/multiplexing.dbc
            ${HIL_DBC_DATA}/corpus/names_and_numbers.dbc
            ${HIL_DBC_DATA}/corpus/sloppy_vendor.dbc)
  set_tests_properties(dbc_canmatrix_oracle PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
endif()

# libFuzzer targets (clang, HIL_FUZZ=ON; cmake/HilFuzz.cmake): the DBC library is
# compiled once more with coverage instrumentation.
if(HIL_FUZZ)
  hil_fuzzing_copy(NAME hil_dbc_fuzzing LIBS hil_dbc)
  foreach(name parser decode)
    hil_fuzz_target(NAME fuzz_dbc_${name} SOURCES fuzz/fuzz_${name}.cpp LIBS hil_dbc_fuzzing
                    SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}_seeds MAX_LEN 16384)
    target_compile_definitions(fuzz_dbc_${name} PRIVATE ${HIL_DBC_TEST_DEFS})
  endforeach()
  # hil-dbc's candump line parser: the lines of any log a user hands it.
  hil_fuzz_target(NAME fuzz_candump_line
                  SOURCES fuzz/fuzz_candump_line.cpp ${PROJECT_SOURCE_DIR}/tools/hil-dbc/candump_line.cpp
                  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/candump_seeds MAX_LEN 512)
  target_include_directories(fuzz_candump_line PRIVATE ${PROJECT_SOURCE_DIR}/tools/hil-dbc
                                                       ${PROJECT_SOURCE_DIR}/can/include)
endif()

hil_benchmark(NAME bench_dbc SOURCES bench_dbc.cpp LIBS hil_dbc)
