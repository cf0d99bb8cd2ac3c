#pragma once
// End-to-end protection of one message: a rolling counter signal and a checksum
// signal. Receive check order: length -> checksum -> counter; the timeout is the
// caller's (it owns the clock). Transmit: signals packed by the caller, then
// protect() advances the counter and computes the checksum last.
// No allocation after construction; safe on the real-time thread.
//
// The receiver's counter check is a small state machine, as AUTOSAR E2E's:
// a repeated counter is never accepted, not even after a timeout (the last
// counter seen is kept for the receiver's lifetime), and after every
// synchronisation point (the first frame, a timeout, a counter jump) data is
// accepted only once sync_frames frames in a row have moved the counter on by
// 1..max_counter_jump. A sender stuck on one frame therefore never drives the
// receiver, however long it keeps sending.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hil/dbc/codec.hpp"

namespace hil::dbc {

enum class ChecksumAlgorithm : std::uint8_t {
  kNone,
  kCrc8SaeJ1850,     // poly 0x1D, init 0xFF, xorout 0xFF
  kAutosarProfile1,  // E2E P01: CRC-8 SAE J1850 over data ID then data, counter wraps at 14
  kAutosarProfile2,  // E2E P02: CRC-8H2F (poly 0x2F) with data ID list indexed by counter (0..15)
  kByteSum,          // sum of the other payload bytes, mod 256
  kNibbleSum,        // sum of the other payload nibbles (the counter's included), mod 16
  kXor,              // XOR of the other payload bytes
};

// How profile 1 puts its 16-bit data ID into the CRC (AUTOSAR E2E_P01DataIDMode).
enum class E2eDataIdMode : std::uint8_t {
  kBoth,         // low byte, then high byte
  kAlternating,  // low byte for even counters, high byte for odd ones
  kLow,          // low byte only
  kNibble,       // low byte, then 0x00; the high byte's low nibble is sent in data_id_nibble_signal
};

struct E2eConfig {
  std::string counter_signal;   // empty: no counter
  std::string checksum_signal;  // empty: no checksum
  ChecksumAlgorithm algorithm = ChecksumAlgorithm::kNone;
  std::uint16_t data_id = 0;               // profile 1
  std::vector<std::uint8_t> data_id_list;  // profile 2: 16 entries
  // A jump larger than this is an error (1: every frame expected).
  std::uint32_t max_counter_jump = 1;
  // Frames in a row with a moving counter needed after a synchronisation point
  // (first frame, timeout, counter jump) before data is accepted again; the
  // frame that completes the run is the first one accepted. 0 accepts the
  // synchronising frame itself (never a repeated counter).
  std::uint32_t sync_frames = 1;
  E2eDataIdMode data_id_mode = E2eDataIdMode::kBoth;  // profile 1
  std::string data_id_nibble_signal;                  // profile 1, kNibble: a 4-bit signal
};

enum class E2eStatus : std::uint8_t {
  kOk,
  kFirstFrame,  // synchronised on this frame and accepted (sync_frames 0 only)
  kWrongLength,
  kChecksumError,
  kCounterRepeated,  // same counter again (stuck), also across a timeout
  kCounterJump,      // jump larger than max_counter_jump (lost frames), or a counter above its wrap
  kSyncing,          // counter moving, but not yet sync_frames in a row: held back
};

const char* to_string(E2eStatus status);
bool accepted(E2eStatus status);  // kOk or kFirstFrame

namespace detail {
// What receiver and transmitter share: resolved signals and the checksum.
struct E2eLayout {
  E2eLayout(const MessageCodec& codec, const E2eConfig& config);  // throws std::invalid_argument
  std::uint64_t checksum(std::span<const std::uint8_t> data, std::uint64_t counter) const noexcept;

  const MessageCodec* codec;
  E2eConfig config;
  std::optional<std::size_t> counter_index, checksum_index, nibble_index;
  std::uint64_t counter_max = 0;    // the counter wraps from counter_max to 0
  std::size_t checksum_byte = 0;    // payload byte holding the checksum
  std::uint8_t checksum_shift = 0;  // nibble sum: 0 or 4 within that byte
  std::uint64_t checksum_mask = 0;  // all bits of the checksum value
};
}  // namespace detail

class E2eReceiver {
 public:
  E2eReceiver(const MessageCodec& codec, const E2eConfig& config);  // throws std::invalid_argument
  E2eStatus check(std::span<const std::uint8_t> data) noexcept;
  // After a timeout: the next frame whose counter differs from the last one
  // seen starts a new run of sync_frames (lost frames make any jump plausible
  // there); the last counter itself is kept, so a stuck sender stays rejected.
  void resynchronise() noexcept;

 private:
  E2eStatus start_sync(std::uint64_t counter) noexcept;

  detail::E2eLayout layout_;
  std::optional<std::uint64_t> last_counter_;  // of the last frame with a valid checksum
  std::uint32_t sync_remaining_ = 0;  // moving-counter frames still needed before accepting
  bool awaiting_new_counter_ = false;  // after resynchronise(): any moved counter starts a run
};

class E2eTransmitter {
 public:
  E2eTransmitter(const MessageCodec& codec,
                 const E2eConfig& config);  // throws std::invalid_argument
  // Advances the counter (the first frame carries 0), writes it, then computes
  // and writes the checksum. data: at least message().length bytes, else untouched.
  void protect(std::span<std::uint8_t> data) noexcept;
  std::uint64_t counter() const noexcept { return counter_; }
  // Fault injection: hold the counter, skip ahead, or corrupt the checksum once.
  void hold_counter(bool hold) noexcept { hold_counter_ = hold; }
  void skip_counter(std::uint32_t steps) noexcept {
    pending_skip_ = steps;
  }  // next advance: 1 + steps
  void corrupt_next_checksum() noexcept { corrupt_next_ = true; }

 private:
  detail::E2eLayout layout_;
  std::uint64_t counter_ = 0;
  bool first_ = true;
  bool hold_counter_ = false;
  std::uint32_t pending_skip_ = 0;
  bool corrupt_next_ = false;
};

}  // namespace hil::dbc
