# hil_monitor: the non-real-time side of LCM monitoring. Turns the loop's
# snapshots into HIL_STATE / HIL_STATS / HIL_CAN messages and HIL_COMMAND
# messages into commands for the loop.
add_library(hil_monitor
  src/latency_percentile.cpp
  src/state_message.cpp
  src/stats_message.cpp
  src/can_frame_message.cpp
  src/command_message.cpp
  src/lcm_publisher.cpp)
# rt::Snapshot is header-only data (rt/include/hil/rt/snapshot.hpp); it pulls in
# the can/ and model/ contract headers.
target_include_directories(hil_monitor
  PUBLIC include ${PROJECT_SOURCE_DIR}/rt/include ${PROJECT_SOURCE_DIR}/can/include
         ${PROJECT_SOURCE_DIR}/model/include
  PRIVATE src)
target_link_libraries(hil_monitor PUBLIC hil_lcmtypes Eigen3::Eigen)
hil_warnings(hil_monitor)
