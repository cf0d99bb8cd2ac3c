# DBC parser, codec and E2E tests (label unit), the canmatrix oracle, the
# benchmark, and libFuzzer targets (label fuzz, HIL_FUZZ=ON only).
set(HIL_DBC_TEST_DEFS
  HIL_DBC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HIL_DEFAULT_DBC="${PROJECT_SOURCE_DIR}/config/hil.dbc")

hil_gtest(NAME test_dbc
  SOURCES test_parser.cpp test_parser_errors.cpp test_codec.cpp test_codec_roundtrip.cpp
          test_e2e.cpp test_large_input.cpp
  LIBS hil_dbc)
target_compile_definitions(test_dbc PRIVATE ${HIL_DBC_TEST_DEFS})
