# hil-sim: the simulator service (real-time loop on a CAN interface, monitor thread).
# The sd_notify side is a library of its own so that tests/systemd can drive it.
add_library(hil_sim_notifier STATIC src/service_notifier.cpp)
target_include_directories(hil_sim_notifier PUBLIC src)
if(TARGET PkgConfig::SYSTEMD)
  target_link_libraries(hil_sim_notifier PRIVATE PkgConfig::SYSTEMD)
  target_compile_definitions(hil_sim_notifier PRIVATE HIL_HAVE_SYSTEMD=1)
endif()
hil_warnings(hil_sim_notifier)

# The final statistics are a contract with the scripts that parse them (tests/ecu/vcan):
# a library of their own so that tests/sim checks the format against that parser.
add_library(hil_sim_report STATIC src/final_report.cpp)
target_include_directories(hil_sim_report PUBLIC src)
target_link_libraries(hil_sim_report PUBLIC hil_rt)
hil_warnings(hil_sim_report)

add_executable(hil-sim src/main.cpp src/monitor.cpp)
target_include_directories(hil-sim PRIVATE src)
target_link_libraries(hil-sim PRIVATE hil_sim_notifier hil_sim_report hil_rt hil_monitor hil_dbc
                      hil_can hil_model CLI11::CLI11 Threads::Threads)
hil_warnings(hil-sim)
install(TARGETS hil-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
