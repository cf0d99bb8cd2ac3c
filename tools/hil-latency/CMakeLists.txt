# hil-latency: hil-sim's round trip over CAN against a minimal echo (baseline).
if(NOT TARGET hil_ecu_core)
  message(STATUS "hil-latency: needs hil_ecu_core (tools/hil-ecu), not built")
  return()
endif()
add_library(hil_latency_core STATIC latency_samples.cpp raw_can_socket.cpp)
target_include_directories(hil_latency_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hil_latency_core PUBLIC hil_can)
hil_warnings(hil_latency_core)

add_executable(hil-latency main.cpp)
target_link_libraries(hil-latency PRIVATE hil_latency_core hil_ecu_core CLI11::CLI11
                                          Threads::Threads)
hil_warnings(hil-latency)
install(TARGETS hil-latency RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
