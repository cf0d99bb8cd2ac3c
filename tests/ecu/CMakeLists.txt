# Unit tests of hil-ecu's and hil-latency's logic (label unit), and the
# integration tests with hil-sim on real vcan (label vcan; see vcan/).
if(NOT TARGET hil_ecu_core)
  message(STATUS "tests/ecu: hil_ecu_core not built, no tests")
  return()
endif()
hil_gtest(NAME test_ecu_controllers SOURCES test_controllers.cpp test_traction_with_model.cpp
          LIBS hil_ecu_core)
hil_gtest(NAME test_ecu_faults_and_stats SOURCES test_faults_and_stats.cpp
          LIBS hil_ecu_core hil_latency_core)
hil_gtest(NAME test_ecu_link SOURCES test_ecu_link.cpp LIBS hil_ecu_core)
hil_gtest(NAME test_ecu_e2e_settings SOURCES test_e2e_settings.cpp LIBS hil_ecu_core)

# Integration tests with hil-sim on real vcan (inside tests/vm/run-in-vm where the
# kernel has none); each creates its own vcan interface.
if(TARGET hil-sim AND TARGET hil-ecu AND TARGET hil-latency)
  foreach(test speed_hold faults latency traction fault_matrix)
    add_test(NAME ecu_vcan_${test}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vcan/${test}.sh $<TARGET_FILE:hil-sim>
                     $<TARGET_FILE:hil-ecu> $<TARGET_FILE:hil-latency>
                     ${CMAKE_CURRENT_BINARY_DIR}/vcan_${test}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(ecu_vcan_${test} PROPERTIES LABELS vcan SKIP_RETURN_CODE 77 TIMEOUT 180)
  endforeach()
  # The soak: 2 minutes in CI; -DHIL_SOAK_SECONDS=3600 for the hour-long run.
  set(HIL_SOAK_SECONDS 120 CACHE STRING "Length of ecu_vcan_soak in seconds")
  add_test(NAME ecu_vcan_soak
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vcan/soak.sh $<TARGET_FILE:hil-sim>
                   $<TARGET_FILE:hil-ecu> $<TARGET_FILE:hil-latency>
                   ${CMAKE_CURRENT_BINARY_DIR}/vcan_soak
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  math(EXPR soak_timeout "${HIL_SOAK_SECONDS} * 2 + 120")
  set_tests_properties(ecu_vcan_soak PROPERTIES LABELS vcan SKIP_RETURN_CODE 77
                       TIMEOUT ${soak_timeout} ENVIRONMENT "HIL_SOAK_S=${HIL_SOAK_SECONDS}")
endif()
