# CAN transport: SocketCanBus (CAN_RAW on a real or virtual interface) and
# VirtualBus (in-process medium for deterministic tests above can/).
add_library(hil_can
  src/bus_state.cpp
  src/error_frame.cpp
  src/frame_check.cpp
  src/socketcan_bus.cpp
  src/virtual_bus.cpp)
target_include_directories(hil_can PUBLIC include PRIVATE src)
hil_warnings(hil_can)
