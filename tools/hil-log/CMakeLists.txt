# hil-log: summaries, CSV and plots of LCM logs of hil-sim runs.
add_library(hil_log_reader STATIC
  src/log_file.cpp
  src/message_columns.cpp
  src/run_summary.cpp
  src/csv_export.cpp
  src/plot.cpp)
target_include_directories(hil_log_reader PUBLIC src)
target_link_libraries(hil_log_reader PUBLIC hil_lcmtypes)
hil_warnings(hil_log_reader)

add_executable(hil-log src/main.cpp)
target_link_libraries(hil-log PRIVATE hil_log_reader CLI11::CLI11)
hil_warnings(hil-log)

# The plot script lives beside the binary in the build tree, in share/ when installed.
configure_file(hil-log-plot.py ${CMAKE_CURRENT_BINARY_DIR}/hil-log-plot.py COPYONLY)
install(TARGETS hil-log RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS hil-log-plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hil-sim)
