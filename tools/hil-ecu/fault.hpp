#pragma once
// One fault the emulated ECU can inject into its own transmissions, and the
// one-line text form used on the command line and on stdin:
//   KIND [message=NAME] [at=MS] [frames=N] [steps=N] [ms=N] [dlc=N] [count=N] [id=ID]
// KIND: wrong-crc, stuck-counter, skip-counter, silence, wrong-dlc, unknown-ids.
#include <cstdint>
#include <string>
#include <string_view>

namespace hil::ecu {

enum class FaultKind : std::uint8_t {
  kWrongCrc,        // next `frames` frames carry a corrupted checksum
  kStuckCounter,    // next `frames` frames repeat the previous counter
  kSkipCounter,     // next frame's counter jumps by `steps` + 1
  kSilence,         // the message is not sent for `ms` milliseconds
  kWrongDlc,        // next `frames` frames are sent with length `dlc`
  kUnknownIdBurst,  // `count` frames with ids from `id` upwards, not in the DBC
};
inline constexpr std::size_t kFaultKinds = 6;

const char* to_string(FaultKind kind);

struct Fault {
  FaultKind kind = FaultKind::kWrongCrc;
  std::string message = "ECU_TorqueCmd";  // target message ("all": every command message)
  std::int64_t at_ms = 0;                 // start, relative to the start of the run (schedules)
  std::uint32_t frames = 1;
  std::uint32_t steps = 5;  // hil-sim accepts jumps up to max_counter_jump (3 in config/hil.yaml)
  std::int64_t duration_ms = 100;
  std::uint8_t dlc = 4;
  std::uint32_t count = 50;
  std::uint32_t first_id = 0x7A0;
};

// Throws std::invalid_argument with a message naming the bad word.
Fault parse_fault(std::string_view line);

}  // namespace hil::ecu
