# hil-command: sends one (signed) HIL_COMMAND to a running hil-sim.
add_executable(hil-command main.cpp)
target_link_libraries(hil-command PRIVATE hil_monitor CLI11::CLI11)
hil_warnings(hil-command)
install(TARGETS hil-command RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
