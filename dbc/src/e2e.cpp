#include "hil/dbc/e2e.hpp"

#include <cmath>
#include <stdexcept>

#include "bit_layout.hpp"
#include "hil/dbc/checksum.hpp"

namespace hil::dbc {
namespace {

std::size_t require_signal(const MessageCodec& codec, const std::string& name, const char* role) {
  const auto index = codec.signal_index(name);
  if (!index) {
    throw std::invalid_argument(std::string("E2E ") + role + " signal '" + name +
                                "' not found in message '" + codec.message().name + "'");
  }
  const Signal& s = codec.message().signals[*index];
  if (s.value_type == ValueType::kFloat32 || s.value_type == ValueType::kFloat64 ||
      s.mux.is_multiplexed) {
    throw std::invalid_argument(std::string("E2E ") + role + " signal '" + name +
                                "' must be a plain integer signal (not float, not multiplexed)");
  }
  return *index;
}

// The largest raw counter value: the signal's raw maximum, or its bit range.
std::uint64_t counter_wrap(const Signal& s) {
  const std::uint64_t bit_max =
      s.length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << s.length) - 1;
  if (s.minimum == 0.0 && s.maximum == 0.0) return bit_max;
  const double raw_max = std::floor((s.maximum - s.offset) / s.factor + 1e-9);
  if (!(raw_max >= 1.0) || raw_max >= static_cast<double>(bit_max)) return bit_max;
  return static_cast<std::uint64_t>(raw_max);
}

}  // namespace

namespace detail {

E2eLayout::E2eLayout(const MessageCodec& codec_in, const E2eConfig& config_in)
    : codec(&codec_in), config(config_in) {
  const auto algorithm = config.algorithm;
  const bool autosar = algorithm == ChecksumAlgorithm::kAutosarProfile1 ||
                       algorithm == ChecksumAlgorithm::kAutosarProfile2;
  if (!config.counter_signal.empty()) {
    counter_index = require_signal(codec_in, config.counter_signal, "counter");
    const Signal& s = codec_in.message().signals[*counter_index];
    counter_max = counter_wrap(s);
    if (autosar) {
      if (s.length != 4) {
        throw std::invalid_argument("E2E counter signal '" + s.name +
                                    "' must be 4 bits long for AUTOSAR profiles 1 and 2");
      }
      counter_max = algorithm == ChecksumAlgorithm::kAutosarProfile1 ? 14 : 15;
    }
  } else if (autosar) {
    throw std::invalid_argument("AUTOSAR E2E profiles 1 and 2 need a counter signal");
  }
  if (config.checksum_signal.empty() != (algorithm == ChecksumAlgorithm::kNone)) {
    throw std::invalid_argument("E2E: a checksum signal needs an algorithm and vice versa");
  }
  if (algorithm != ChecksumAlgorithm::kNone) {
    checksum_index = require_signal(codec_in, config.checksum_signal, "checksum");
    const Signal& s = codec_in.message().signals[*checksum_index];
    const auto layout = bit_layout(s.start_bit, s.length, s.byte_order);
    const bool nibble = algorithm == ChecksumAlgorithm::kNibbleSum;
    const std::uint8_t width_mask = nibble ? 0x0F : 0xFF;
    if (!layout || layout->step_count != 1 || layout->steps[0].mask != width_mask ||
        (nibble && layout->steps[0].shift % 4 != 0)) {
      throw std::invalid_argument("E2E checksum signal '" + s.name + "' must be " +
                                  (nibble ? "a 4-bit signal in one nibble" : "one whole byte"));
    }
    checksum_byte = layout->steps[0].byte;
    checksum_shift = layout->steps[0].shift;
    checksum_mask = width_mask;
  }
  if (algorithm == ChecksumAlgorithm::kAutosarProfile2 && config.data_id_list.size() != 16) {
    throw std::invalid_argument("AUTOSAR E2E profile 2 needs a data ID list of 16 entries");
  }
  if (algorithm == ChecksumAlgorithm::kAutosarProfile1 &&
      config.data_id_mode == E2eDataIdMode::kNibble) {
    nibble_index = require_signal(codec_in, config.data_id_nibble_signal, "data ID nibble");
    if (codec_in.message().signals[*nibble_index].length != 4) {
      throw std::invalid_argument("E2E data ID nibble signal must be 4 bits long");
    }
  }
}

std::uint64_t E2eLayout::checksum(std::span<const std::uint8_t> data,
                                  std::uint64_t counter) const noexcept {
  const std::size_t skip = checksum_byte;
  const auto id_low = static_cast<std::uint8_t>(config.data_id & 0xFF);
  const auto id_high = static_cast<std::uint8_t>(config.data_id >> 8);
  std::uint8_t crc = 0;
  switch (config.algorithm) {
    case ChecksumAlgorithm::kNone:
      return 0;
    case ChecksumAlgorithm::kCrc8SaeJ1850:
      crc = 0xFF;
      for (std::size_t i = 0; i < data.size(); ++i) {
        if (i != skip) crc = crc8_sae_j1850_update(crc, data[i]);
      }
      return static_cast<std::uint8_t>(crc ^ 0xFF);
    case ChecksumAlgorithm::kAutosarProfile1:
      // AUTOSAR P01 chains Crc_CalculateCRC8 so that, net, the register starts
      // at 0x00 and the result is not inverted; the data ID goes in first.
      crc = 0x00;
      switch (config.data_id_mode) {
        case E2eDataIdMode::kBoth:
          crc = crc8_sae_j1850_update(crc8_sae_j1850_update(crc, id_low), id_high);
          break;
        case E2eDataIdMode::kAlternating:
          crc = crc8_sae_j1850_update(crc, counter % 2 == 0 ? id_low : id_high);
          break;
        case E2eDataIdMode::kLow:
          crc = crc8_sae_j1850_update(crc, id_low);
          break;
        case E2eDataIdMode::kNibble:
          crc = crc8_sae_j1850_update(crc8_sae_j1850_update(crc, id_low), 0x00);
          break;
      }
      for (std::size_t i = 0; i < data.size(); ++i) {
        if (i != skip) crc = crc8_sae_j1850_update(crc, data[i]);
      }
      return crc;
    case ChecksumAlgorithm::kAutosarProfile2:
      // P02: CRC-8H2F over the data, then the data ID selected by the counter.
      crc = 0xFF;
      for (std::size_t i = 0; i < data.size(); ++i) {
        if (i != skip) crc = crc8_h2f_update(crc, data[i]);
      }
      crc = crc8_h2f_update(crc, config.data_id_list[counter & 0x0F]);
      return static_cast<std::uint8_t>(crc ^ 0xFF);
    case ChecksumAlgorithm::kByteSum: {
      unsigned sum = 0;
      for (std::size_t i = 0; i < data.size(); ++i) {
        if (i != skip) sum += data[i];
      }
      return sum & 0xFFu;
    }
    case ChecksumAlgorithm::kXor: {
      unsigned x = 0;
      for (std::size_t i = 0; i < data.size(); ++i) {
        if (i != skip) x ^= data[i];
      }
      return x;
    }
    case ChecksumAlgorithm::kNibbleSum: {
      unsigned sum = 0;
      for (std::size_t i = 0; i < data.size(); ++i) {
        const unsigned low = data[i] & 0x0Fu;
        const unsigned high = static_cast<unsigned>(data[i] >> 4);
        if (i != skip) {
          sum += low + high;
        } else {
          sum += checksum_shift == 0 ? high : low;  // the checksum's own nibble is left out
        }
      }
      return sum & 0x0Fu;
    }
  }
  return 0;
}

}  // namespace detail

const char* to_string(E2eStatus status) {
  switch (status) {
    case E2eStatus::kOk:
      return "ok";
    case E2eStatus::kFirstFrame:
      return "first frame";
    case E2eStatus::kWrongLength:
      return "wrong length";
    case E2eStatus::kChecksumError:
      return "checksum error";
    case E2eStatus::kCounterRepeated:
      return "counter repeated";
    case E2eStatus::kCounterJump:
      return "counter jump";
    case E2eStatus::kSyncing:
      return "synchronising";
  }
  return "unknown";
}

bool accepted(E2eStatus status) {
  return status == E2eStatus::kOk || status == E2eStatus::kFirstFrame;
}

E2eReceiver::E2eReceiver(const MessageCodec& codec, const E2eConfig& config)
    : layout_(codec, config) {}

void E2eReceiver::resynchronise() noexcept {
  if (last_counter_) awaiting_new_counter_ = true;
}

E2eStatus E2eReceiver::start_sync(std::uint64_t counter) noexcept {
  last_counter_ = counter;
  awaiting_new_counter_ = false;
  sync_remaining_ = layout_.config.sync_frames;
  return sync_remaining_ == 0 ? E2eStatus::kFirstFrame : E2eStatus::kSyncing;
}

E2eStatus E2eReceiver::check(std::span<const std::uint8_t> data) noexcept {
  const MessageCodec& codec = *layout_.codec;
  if (data.size() != codec.message().length) return E2eStatus::kWrongLength;
  const std::uint64_t counter =
      layout_.counter_index ? codec.decode_raw(data, *layout_.counter_index) : 0;
  if (layout_.checksum_index) {
    if (layout_.nibble_index &&
        codec.decode_raw(data, *layout_.nibble_index) != ((layout_.config.data_id >> 8) & 0x0Fu)) {
      return E2eStatus::kChecksumError;
    }
    if (codec.decode_raw(data, *layout_.checksum_index) != layout_.checksum(data, counter)) {
      return E2eStatus::kChecksumError;
    }
  }
  if (!layout_.counter_index) return E2eStatus::kOk;
  if (counter > layout_.counter_max) return E2eStatus::kCounterJump;
  if (!last_counter_) return start_sync(counter);
  const std::uint64_t modulus = layout_.counter_max + 1;  // counter_max < 2^64 - 1 unless 64-bit
  const std::uint64_t delta =
      modulus == 0 ? counter - *last_counter_ : (counter + modulus - *last_counter_) % modulus;
  if (delta == 0) {
    // A repeat breaks a run in progress: "in a row" means without a stale frame between.
    if (sync_remaining_ > 0) sync_remaining_ = layout_.config.sync_frames;
    return E2eStatus::kCounterRepeated;
  }
  if (awaiting_new_counter_) return start_sync(counter);
  if (delta > layout_.config.max_counter_jump) {
    start_sync(counter);
    return E2eStatus::kCounterJump;
  }
  last_counter_ = counter;
  if (sync_remaining_ > 0 && --sync_remaining_ > 0) return E2eStatus::kSyncing;
  return E2eStatus::kOk;
}

E2eTransmitter::E2eTransmitter(const MessageCodec& codec, const E2eConfig& config)
    : layout_(codec, config) {}

void E2eTransmitter::protect(std::span<std::uint8_t> data) noexcept {
  const MessageCodec& codec = *layout_.codec;
  const std::size_t length = codec.message().length;
  if (data.size() < length) return;
  const auto payload = data.first(length);
  if (layout_.counter_index) {
    if (first_) {
      first_ = false;
    } else if (!hold_counter_) {
      const std::uint64_t modulus = layout_.counter_max + 1;
      const std::uint64_t step = 1 + std::uint64_t{pending_skip_};
      counter_ = modulus == 0 ? counter_ + step : (counter_ + step % modulus) % modulus;
      pending_skip_ = 0;
    }
    codec.encode_raw(counter_, *layout_.counter_index, payload);
  }
  if (layout_.nibble_index) {
    codec.encode_raw((layout_.config.data_id >> 8) & 0x0Fu, *layout_.nibble_index, payload);
  }
  if (layout_.checksum_index) {
    std::uint64_t checksum = layout_.checksum(payload, counter_);
    if (corrupt_next_) {
      checksum ^= layout_.checksum_mask;
      corrupt_next_ = false;
    }
    codec.encode_raw(checksum, *layout_.checksum_index, payload);
  }
}

}  // namespace hil::dbc
