#include "hil/can/bus.hpp"

namespace hil::can {

const char* to_string(BusState state) {
  switch (state) {
    case BusState::kUp:
      return "up";
    case BusState::kDown:
      return "down";
    case BusState::kGone:
      return "gone";
    case BusState::kErrorPassive:
      return "error-passive";
    case BusState::kBusOff:
      return "bus-off";
  }
  return "unknown";
}

}  // namespace hil::can
