# hil-sim's systemd contract: the notifier against our own NOTIFY_SOCKET (unit),
# hil-sim itself under a fake manager (vcan), and the installed units under real
# systemd in the QEMU guest (vcan; tests/vm/run-in-vm --systemd).
if(NOT TARGET hil_sim_notifier OR NOT TARGET PkgConfig::SYSTEMD)
  message(STATUS "tests/systemd: hil-sim not built with libsystemd, no tests")
  return()
endif()
add_library(hil_notify_socket STATIC notify_socket.cpp)
target_include_directories(hil_notify_socket PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
hil_warnings(hil_notify_socket)

hil_gtest(NAME test_service_notifier SOURCES test_service_notifier.cpp
          LIBS hil_sim_notifier hil_notify_socket)
hil_gtest(NAME test_hil_sim_notify SOURCES test_hil_sim_notify.cpp
          LIBS hil_notify_socket hil_vcan_support LABELS vcan)
target_compile_definitions(test_hil_sim_notify PRIVATE HIL_SIM_BINARY="$<TARGET_FILE:hil-sim>")
add_dependencies(test_hil_sim_notify hil-sim)
target_compile_definitions(test_hil_sim_notify PRIVATE HIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Installs the build and starts the units: only under systemd as PID 1 inside
# tests/vm/run-in-vm --systemd (skips, exit 77, elsewhere).
add_test(NAME systemd_units_live COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/units-live
                                         ${PROJECT_BINARY_DIR})
set_tests_properties(systemd_units_live PROPERTIES LABELS vcan SKIP_RETURN_CODE 77 TIMEOUT 300)
