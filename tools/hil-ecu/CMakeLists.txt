# hil-ecu: an ECU emulator speaking config/hil.dbc from the ECU's side.
# Its logic (frames, E2E, controllers, fault injection) is the library
# hil_ecu_core, used by the tool, by hil-latency and by tests/ecu.
if(NOT (TARGET hil_dbc AND TARGET hil_can AND TARGET hil_model))
  message(STATUS "hil-ecu: needs hil_dbc, hil_can and hil_model, not built")
  return()
endif()

add_library(hil_ecu_core STATIC
  behaviour.cpp
  e2e_settings.cpp
  ecu_link.cpp
  fault.cpp
  fault_injector.cpp
  periodic_ticker.cpp
  protected_message.cpp
  silence_tracker.cpp
  speed_controller.cpp
  speed_hold_monitor.cpp
  traction_controller.cpp
  wheels.cpp)
target_include_directories(hil_ecu_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hil_ecu_core PUBLIC hil_dbc hil_can hil_model yaml-cpp)
hil_warnings(hil_ecu_core)

add_executable(hil-ecu main.cpp)
target_link_libraries(hil-ecu PRIVATE hil_ecu_core CLI11::CLI11 Threads::Threads)
hil_warnings(hil-ecu)
install(TARGETS hil-ecu RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
