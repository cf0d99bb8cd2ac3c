# hil-sim as a program: its exit statuses (the unit's RestartPreventExitStatus and
# Restart= depend on them) and its final statistics, in the format the vcan
# verdict (tests/ecu/vcan/verdict.py) parses.
hil_gtest(NAME test_hil_sim_cli SOURCES test_hil_sim_cli.cpp LIBS hil_test_tool)
target_compile_definitions(test_hil_sim_cli PRIVATE HIL_SIM_BINARY="$<TARGET_FILE:hil-sim>"
                                                    HIL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_hil_sim_cli hil-sim)
hil_gtest(NAME test_final_report SOURCES test_final_report.cpp LIBS hil_sim_report)
target_compile_definitions(test_final_report PRIVATE HIL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
