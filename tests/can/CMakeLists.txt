# Unit tests of the transport (no CAN needed) and integration tests on real vcan
# (label vcan: run natively where the kernel has vcan, else via tests/vm/run-in-vm).
hil_gtest(NAME test_virtual_bus SOURCES test_virtual_bus.cpp LIBS hil_can)
hil_gtest(NAME test_can_frames SOURCES test_frame_check.cpp test_error_frame.cpp LIBS hil_can)
target_include_directories(test_can_frames PRIVATE ${PROJECT_SOURCE_DIR}/can/src)
hil_gtest(NAME test_socketcan_open SOURCES test_socketcan_open.cpp LIBS hil_can)
