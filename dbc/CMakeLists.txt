# DBC parser, signal codec and end-to-end protection (counters, checksums).
add_library(hil_dbc
  src/bit_layout.cpp
  src/checksum.cpp
  src/codec.cpp
  src/database.cpp
  src/e2e.cpp
  src/parser.cpp
  src/resolve.cpp
  src/scanner.cpp)
target_include_directories(hil_dbc PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hil_dbc PUBLIC cxx_std_20)
hil_warnings(hil_dbc)
