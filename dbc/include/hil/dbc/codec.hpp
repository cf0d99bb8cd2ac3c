#pragma once
// A message compiled once into a plan of byte-wise extract/insert steps.
// decode() and encode() allocate nothing, take no locks and are safe on the
// real-time thread. Values are indexed by the signal's index in Message::signals.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "hil/dbc/database.hpp"

namespace hil::dbc {

struct DecodeResult {
  std::size_t decoded = 0;  // signals written to phys (valid[i] = 1)
  std::size_t missing = 0;  // signals not wholly inside a short frame (valid[i] = 0)
  // Signals whose multiplexor selects another variant are neither: valid[i] = 0.
};

struct EncodeResult {
  std::size_t saturated = 0;  // values clamped to [min, max] or to the raw range
  std::size_t non_finite =
      0;                      // NaN/inf inputs: encoded as the signal's start value (or 0), counted
  bool short_buffer = false;  // data or phys too short: nothing was written
};

// Two's complement value of the low `bits` bits of raw (bits 1..64).
constexpr std::int64_t sign_extend(std::uint64_t raw, std::uint32_t bits) {
  if (bits >= 64) return static_cast<std::int64_t>(raw);
  const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
  const std::uint64_t value = raw & ((sign << 1) - 1);
  return static_cast<std::int64_t>((value ^ sign) - sign);
}

class MessageCodec {
 public:
  explicit MessageCodec(const Message& message);  // keeps a pointer: message must outlive the codec
  ~MessageCodec();
  MessageCodec(MessageCodec&&) noexcept;
  MessageCodec& operator=(MessageCodec&&) noexcept;

  const Message& message() const { return *message_; }
  std::size_t signal_count() const;
  std::optional<std::size_t> signal_index(std::string_view name) const;

  // data: the received payload (its size is the received length). phys and valid
  // must have signal_count() elements (if shorter, nothing is decoded).
  DecodeResult decode(std::span<const std::uint8_t> data, std::span<double> phys,
                      std::span<std::uint8_t> valid) const noexcept;
  // Raw (integer) value of one signal, for counters, checksums and value tables:
  // the signal's bits, not sign-extended (see sign_extend). 0 if the signal is
  // not wholly inside data.
  std::uint64_t decode_raw(std::span<const std::uint8_t> data, std::size_t signal) const noexcept;
  // The physical value of a raw value of one signal (phys = raw * factor + offset).
  double raw_to_phys(std::uint64_t raw, std::size_t signal) const noexcept;

  // Writes message().length bytes into data (which must be at least that long).
  // phys must have signal_count() elements; signals inactive under the chosen
  // multiplexor value are not written. Rounds half to even; saturates, never wraps.
  // saturated_signals, when it has signal_count() elements, gets 1 for each
  // signal that was clamped and 0 for every other.
  EncodeResult encode(std::span<const double> phys, std::span<std::uint8_t> data,
                      std::span<std::uint8_t> saturated_signals = {}) const noexcept;
  // Writes the low bits of raw into the signal's bits (nothing if data is too short).
  void encode_raw(std::uint64_t raw, std::size_t signal,
                  std::span<std::uint8_t> data) const noexcept;

  struct SignalPlan;  // defined by the implementation

 private:
  void plan_word_path(const std::vector<std::uint64_t>& word_bits);
  DecodeResult decode_word(const std::uint8_t* data, std::span<double> phys,
                           std::span<std::uint8_t> valid) const noexcept;
  // saturated_signals: null, or signal_count() flags already zeroed.
  EncodeResult encode_word(const double* phys, std::uint8_t* data,
                           std::uint8_t* saturated_signals) const noexcept;

  const Message* message_;
  std::vector<SignalPlan> plans_;
  std::vector<std::uint32_t> encode_order_;  // multiplexors before the signals they select
  bool gather_first_word_ = false;  // encode may OR the signals of bytes 0..7 in a register
  // The word path (messages of at most 8 bytes, at most one unconditional switch).
  bool word_decode_ = false;
  bool word_encode_ = false;                  // and no two signals share a bit
  std::vector<std::uint32_t> unconditional_;  // signals inside the frame without a switch
  std::vector<std::uint32_t> multiplexed_;    // signals inside the frame selected by switch_
  std::int32_t switch_ = -1;
  // Signals selected by switch value v: variant_members_[variant_begin_[v] .. variant_begin_[v+1]).
  std::vector<std::uint32_t> variant_begin_;
  std::vector<std::uint32_t> variant_members_;
  bool switch_beyond_table_ = false;  // some values above the table select signals too
  std::uint32_t out_of_frame_ = 0;    // signals past the frame: always missing
};

}  // namespace hil::dbc
