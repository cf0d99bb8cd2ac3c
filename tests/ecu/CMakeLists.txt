# Unit tests of hil-ecu's and hil-latency's logic (label unit), and the
# integration tests with hil-sim on real vcan (label vcan; see vcan/).
if(NOT TARGET hil_ecu_core)
  message(STATUS "tests/ecu: hil_ecu_core not built, no tests")
  return()
endif()
hil_gtest(NAME test_ecu_controllers SOURCES test_controllers.cpp LIBS hil_ecu_core)
hil_gtest(NAME test_ecu_faults_and_stats SOURCES test_faults_and_stats.cpp
          LIBS hil_ecu_core hil_latency_core)
hil_gtest(NAME test_ecu_link SOURCES test_ecu_link.cpp LIBS hil_ecu_core)
