# hil_monitor: the non-real-time side of LCM monitoring. Turns the loop's
# snapshots into HIL_STATE / HIL_STATS / HIL_CAN messages and HIL_COMMAND
# messages into commands for the loop.
add_library(hil_monitor
  src/latency_percentile.cpp
  src/state_message.cpp
  src/stats_message.cpp
  src/can_frame_message.cpp
  src/command_message.cpp
  src/command_auth.cpp
  src/command_gate.cpp
  src/lcm_publisher.cpp)
target_include_directories(hil_monitor PUBLIC include PRIVATE src)
# hil_rt: Snapshot, Command and FrameRecord, the hand-off's data.
target_link_libraries(hil_monitor PUBLIC hil_lcmtypes hil_rt PRIVATE PkgConfig::SODIUM)
hil_warnings(hil_monitor)
