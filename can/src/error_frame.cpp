#include "error_frame.hpp"

#include <linux/can.h>
#include <linux/can/error.h>

namespace hil::can {

std::optional<BusState> count_error_frame(std::uint32_t can_id,
                                          std::span<const std::uint8_t, 8> data,
                                          BusCounters& counters) {
  ++counters.rx_error_frames;
  std::optional<BusState> reported;
  const std::uint32_t err = can_id & CAN_ERR_MASK;
  if (err & CAN_ERR_LOSTARB) ++counters.err_lost_arbitration;
  if (err & CAN_ERR_CRTL) {
    ++counters.err_controller;
    const std::uint8_t ctrl = data[1];
    if (ctrl & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) ++counters.err_warning;
    if (ctrl & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) {
      ++counters.err_passive;
      reported = BusState::kErrorPassive;
    } else if (ctrl & CAN_ERR_CRTL_ACTIVE) {
      reported = BusState::kUp;
    }
  }
  if (err & CAN_ERR_PROT) ++counters.err_protocol;
  if (err & CAN_ERR_BUSOFF) {
    ++counters.err_bus_off;
    reported = BusState::kBusOff;
  }
  if (err & CAN_ERR_RESTARTED) {
    ++counters.err_restarted;
    if (!(err & CAN_ERR_BUSOFF)) reported = BusState::kUp;
  }
  // Transmit timeout, transceiver, missing ACK and generic bus errors: no class of their own.
  if (err & (CAN_ERR_TX_TIMEOUT | CAN_ERR_TRX | CAN_ERR_ACK | CAN_ERR_BUSERROR)) {
    ++counters.err_other;
  }
  return reported;
}

}  // namespace hil::can
