# hil-offline: runs a vehicle model from a scenario file faster than real time, writes CSV.
add_executable(hil-offline main.cpp csv_log.cpp)
hil_warnings(hil-offline)
target_link_libraries(hil-offline PRIVATE hil_model CLI11::CLI11)
install(TARGETS hil-offline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
