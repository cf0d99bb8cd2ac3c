# hil-sim: the simulator service (real-time loop on a CAN interface, monitor thread).
add_executable(hil-sim src/main.cpp src/final_report.cpp src/service_notifier.cpp src/monitor.cpp)
target_include_directories(hil-sim PRIVATE src)
target_link_libraries(hil-sim PRIVATE hil_rt hil_monitor hil_dbc hil_can hil_model CLI11::CLI11
                      Threads::Threads)
if(TARGET PkgConfig::SYSTEMD)
  target_link_libraries(hil-sim PRIVATE PkgConfig::SYSTEMD)
  target_compile_definitions(hil-sim PRIVATE HIL_HAVE_SYSTEMD=1)
endif()
hil_warnings(hil-sim)
install(TARGETS hil-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
