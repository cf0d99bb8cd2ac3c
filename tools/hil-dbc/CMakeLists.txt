# hil-dbc: dump a DBC file, decode candump logs, encode frames for cansend.
add_executable(hil-dbc main.cpp dump.cpp decode.cpp encode.cpp candump_line.cpp)
# Only the header-only can::Frame is used from can/.
target_include_directories(hil-dbc PRIVATE ${PROJECT_SOURCE_DIR}/can/include)
target_link_libraries(hil-dbc PRIVATE hil_dbc CLI11::CLI11)
hil_warnings(hil-dbc)
install(TARGETS hil-dbc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
