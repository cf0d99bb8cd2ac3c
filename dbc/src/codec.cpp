#include "hil/dbc/codec.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "bit_layout.hpp"

namespace hil::dbc {

struct MessageCodec::SignalPlan {
  // The fields of the word path first (one cache line): in a message of at most
  // 8 bytes the raw value is (word >> word_shift) & raw_mask, the payload read as
  // one 64-bit word, little-endian for Intel, big-endian for Motorola.
  std::uint64_t raw_mask = 0;
  double factor = 1.0;
  double offset = 0.0;
  std::uint8_t word_shift = 0;
  bool big_endian = false;
  std::uint8_t length = 0;
  ValueType type = ValueType::kUnsigned;
  bool clamp_phys = false;  // [min, max] given (not both 0)
  // For a power-of-two factor, multiplying by its reciprocal is exactly the
  // division (both scale by 2^-k), and a multiplication is much cheaper.
  bool factor_power_of_two = false;
  bool narrow_integer = false;  // (un)signed and at most 63 bits: encode's inline case
  double inverse_factor = 1.0;
  double minimum = 0.0;
  double maximum = 0.0;
  // Raw bit range as doubles: [raw_low, raw_high_exclusive), exact powers of two.
  double raw_low = 0.0;
  double raw_high_exclusive = 0.0;
  // Other messages: the signal lies in the 8 bytes from window_base, which are read
  // as one 64-bit word (little-endian for Intel, big-endian for Motorola), so
  // extraction is one shift and one mask. Else the byte-wise steps are used.
  bool window = false;
  bool window_big_endian = false;
  std::uint8_t window_base = 0;
  std::uint8_t window_shift = 0;
  std::array<detail::BitStep, 9> steps{};
  std::uint8_t step_count = 0;
  std::uint32_t end_byte = 0;
  std::int32_t mux_parent = -1;  // index of the multiplexor selecting this signal
  const MuxRange* ranges = nullptr;
  std::size_t range_count = 0;
  bool has_start_raw = false;
  std::uint64_t start_raw = 0;
};

namespace {

using Plan = MessageCodec::SignalPlan;

std::uint64_t load_word(const std::uint8_t* bytes, bool big_endian) noexcept {
  std::uint64_t w = 0;
  std::memcpy(&w, bytes, sizeof w);
  const bool swap = big_endian == (std::endian::native == std::endian::little);
  return swap ? __builtin_bswap64(w) : w;
}

void store_word(std::uint8_t* bytes, std::uint64_t w, bool big_endian) noexcept {
  const bool swap = big_endian == (std::endian::native == std::endian::little);
  if (swap) w = __builtin_bswap64(w);
  std::memcpy(bytes, &w, sizeof w);
}

bool use_window(const Plan& p, std::size_t size) noexcept {
  return p.window && size >= std::size_t{p.window_base} + 8u;
}

std::uint64_t extract(const Plan& p, const std::uint8_t* data, std::size_t size) noexcept {
  if (use_window(p, size)) {
    return (load_word(data + p.window_base, p.window_big_endian) >> p.window_shift) & p.raw_mask;
  }
  std::uint64_t raw = 0;
  for (std::uint8_t i = 0; i < p.step_count; ++i) {
    const detail::BitStep& s = p.steps[i];
    raw |= static_cast<std::uint64_t>((data[s.byte] >> s.shift) & s.mask) << s.value_shift;
  }
  return raw;
}

void insert(const Plan& p, std::uint64_t raw, std::uint8_t* data, std::size_t size) noexcept {
  if (use_window(p, size)) {
    std::uint8_t* at = data + p.window_base;
    const std::uint64_t mask = p.raw_mask << p.window_shift;
    const std::uint64_t w = load_word(at, p.window_big_endian);
    store_word(at, (w & ~mask) | ((raw << p.window_shift) & mask), p.window_big_endian);
    return;
  }
  for (std::uint8_t i = 0; i < p.step_count; ++i) {
    const detail::BitStep& s = p.steps[i];
    const auto bits = static_cast<std::uint8_t>((raw >> s.value_shift) & s.mask);
    const auto mask = static_cast<std::uint8_t>(s.mask << s.shift);
    data[s.byte] = static_cast<std::uint8_t>((data[s.byte] & ~mask) | (bits << s.shift));
  }
}

double to_phys(const Plan& p, std::uint64_t raw) noexcept {
  double value = 0.0;
  switch (p.type) {
    case ValueType::kUnsigned:
      value = static_cast<double>(raw);
      break;
    case ValueType::kSigned:
      value = static_cast<double>(sign_extend(raw, p.length));
      break;
    case ValueType::kFloat32:
      value = static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(raw)));
      break;
    case ValueType::kFloat64:
      value = std::bit_cast<double>(raw);
      break;
  }
  return value * p.factor + p.offset;
}

bool in_ranges(const Plan& p, std::uint64_t raw) noexcept {
  for (std::size_t i = 0; i < p.range_count; ++i) {
    if (raw >= p.ranges[i].low && raw <= p.ranges[i].high) return true;
  }
  return false;
}

// Rounds half to even: after adding 1.5 * 2^52 no fraction bits are left, so the
// FPU rounds in its mode, round-to-nearest-even (FE_TONEAREST, the C and C++
// default, which nothing in hil-sim changes). This is std::nearbyint without the
// libm call baseline x86-64 needs; it relies on IEEE semantics (no -ffast-math,
// which would fold the two additions away).
double round_half_even(double x) noexcept {
  constexpr double kShift = 0x1.8p52;
  if (!(std::fabs(x) < 0x1p51)) return x;  // integral already
  return (x + kShift) - kShift;
}

// Integer raw value of a scaled value, saturated to the signal's bit range.
std::uint64_t to_integer_raw(const Plan& p, double scaled, bool& saturated) noexcept {
  const double r = round_half_even(scaled);
  if (p.type == ValueType::kSigned) {
    std::int64_t v = 0;
    if (r < p.raw_low) {
      saturated = true;
      v = p.length >= 64 ? std::numeric_limits<std::int64_t>::min()
                         : -(std::int64_t{1} << (p.length - 1));
    } else if (r >= p.raw_high_exclusive) {
      saturated = true;
      v = p.length >= 64 ? std::numeric_limits<std::int64_t>::max()
                         : (std::int64_t{1} << (p.length - 1)) - 1;
    } else {
      v = static_cast<std::int64_t>(r);
    }
    return static_cast<std::uint64_t>(v) & p.raw_mask;
  }
  if (r < 0.0) {
    saturated = true;
    return 0;
  }
  if (r >= p.raw_high_exclusive) {
    saturated = true;
    return p.raw_mask;
  }
  // Below 2^63 the signed conversion is exact and one instruction; the unsigned
  // one is a branchy sequence on x86-64.
  if (p.length < 64) return static_cast<std::uint64_t>(static_cast<std::int64_t>(r));
  return static_cast<std::uint64_t>(r);
}

std::uint64_t to_raw(const Plan& p, double phys, bool& saturated) noexcept {
  double v = phys;
  if (p.clamp_phys) {
    if (v < p.minimum) {
      v = p.minimum;
      saturated = true;
    } else if (v > p.maximum) {
      v = p.maximum;
      saturated = true;
    }
  }
  const double scaled =
      p.factor_power_of_two ? (v - p.offset) * p.inverse_factor : (v - p.offset) / p.factor;
  switch (p.type) {
    case ValueType::kFloat32: {
      constexpr double kMax = std::numeric_limits<float>::max();
      double f = scaled;
      if (!(std::fabs(f) <= kMax)) {
        f = std::copysign(kMax, f);
        saturated = true;
      }
      return std::bit_cast<std::uint32_t>(static_cast<float>(f));
    }
    case ValueType::kFloat64: {
      double f = scaled;
      if (!std::isfinite(f)) {
        f = std::copysign(std::numeric_limits<double>::max(), f);
        saturated = true;
      }
      return std::bit_cast<std::uint64_t>(f);
    }
    case ValueType::kUnsigned:
    case ValueType::kSigned:
      break;
  }
  if (!std::isfinite(scaled)) {  // huge phys with a tiny factor
    saturated = true;
    return to_integer_raw(p, std::copysign(0x1p64, scaled), saturated);
  }
  return to_integer_raw(p, scaled, saturated);
}

// The raw value encode writes for phys, counted in result when saturated or not
// finite; a saturated value also sets *saturated_flag (if given) to 1.
std::uint64_t encoded_raw(const Plan& p, double phys, EncodeResult& result,
                          std::uint8_t* saturated_flag) noexcept {
  // Inline, the common case: an integer signal whose value lies inside [min, max]
  // and whose rounded raw value fits its bits (NaN fails these comparisons). The
  // same arithmetic as to_raw, which handles the rest.
  if (p.narrow_integer && (!p.clamp_phys || (phys >= p.minimum && phys <= p.maximum))) {
    const double scaled =
        p.factor_power_of_two ? (phys - p.offset) * p.inverse_factor : (phys - p.offset) / p.factor;
    const double r = round_half_even(scaled);
    if (r >= p.raw_low && r < p.raw_high_exclusive) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(r)) & p.raw_mask;
    }
  }
  bool saturated = false;
  if (!std::isfinite(phys)) {
    ++result.non_finite;
    return p.has_start_raw ? p.start_raw : to_raw(p, 0.0, saturated);
  }
  const std::uint64_t raw = to_raw(p, phys, saturated);
  if (saturated) {
    ++result.saturated;
    if (saturated_flag != nullptr) *saturated_flag = 1;
  }
  return raw;
}

// The payload's first 8 bytes (zeros beyond length) as words of both byte orders.
struct Words {
  std::uint64_t little = 0;
  std::uint64_t big = 0;
};
Words load_words(const std::uint8_t* data, std::size_t length) noexcept {
  std::array<std::uint8_t, 8> bytes{};
  // A zero-length payload may come with a null pointer, which memcpy must not be given.
  if (length > 0) std::memcpy(bytes.data(), data, std::min<std::size_t>(length, 8));
  return {load_word(bytes.data(), false), load_word(bytes.data(), true)};
}

std::uint64_t word_raw(const Plan& p, const Words& w) noexcept {
  return ((p.big_endian ? w.big : w.little) >> p.word_shift) & p.raw_mask;
}

constexpr std::size_t kMaxSwitchTable = 256;         // switch values with a list of their signals
constexpr std::size_t kMaxVariantMembers = 1u << 16;  // entries of all those lists

}  // namespace

MessageCodec::MessageCodec(const Message& message) : message_(&message) {
  const auto& signals = message.signals;
  plans_.resize(signals.size());
  bool multiplexed = false;
  bool overlapping = false;
  std::bitset<detail::kMaxPayloadBits> used_bits;
  std::vector<std::uint64_t> word_bits(signals.size(), 0);  // bits 0..63 of each signal
  for (std::size_t i = 0; i < signals.size(); ++i) {
    const Signal& s = signals[i];
    Plan& p = plans_[i];
    // A signal reaching past the frame (the parser warned about it) never
    // decodes and is never written.
    auto layout = detail::bit_layout(s.start_bit, s.length, s.byte_order);
    if (layout && layout->end_byte > message.length) layout.reset();
    p.big_endian = s.byte_order == ByteOrder::kMotorola;
    if (layout) {
      overlapping = overlapping || (used_bits & layout->bits).any();
      used_bits |= layout->bits;
      word_bits[i] = (layout->bits & std::bitset<detail::kMaxPayloadBits>(~std::uint64_t{0})).to_ullong();
      // The raw LSB (the first step) sits at this bit of the word of bytes 0..7.
      const detail::BitStep& lsb = layout->steps[0];
      if (layout->end_byte <= 8) {
        p.word_shift = static_cast<std::uint8_t>(p.big_endian ? 56 - 8 * lsb.byte + lsb.shift
                                                              : 8 * lsb.byte + lsb.shift);
      }
      p.steps = layout->steps;
      p.step_count = layout->step_count;
      p.end_byte = layout->end_byte;
    } else {
      p.end_byte = std::numeric_limits<std::uint32_t>::max();
    }
    p.length = static_cast<std::uint8_t>(std::clamp<std::uint32_t>(s.length, 1, 64));
    p.type = s.value_type;
    p.factor = s.factor;
    p.offset = s.offset;
    int exponent = 0;
    const double mantissa = std::frexp(s.factor, &exponent);
    p.factor_power_of_two = std::fabs(mantissa) == 0.5 && exponent > -1000 && exponent < 1000;
    p.inverse_factor = p.factor_power_of_two ? 1.0 / s.factor : 0.0;
    p.minimum = s.minimum;
    p.maximum = s.maximum;
    p.clamp_phys = !(s.minimum == 0.0 && s.maximum == 0.0) && s.minimum <= s.maximum;
    p.raw_mask = p.length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << p.length) - 1;
    const bool is_signed = s.value_type == ValueType::kSigned;
    p.raw_low = is_signed ? -std::ldexp(1.0, p.length - 1) : 0.0;
    p.raw_high_exclusive = std::ldexp(1.0, is_signed ? p.length - 1 : p.length);
    p.narrow_integer =
        (is_signed || s.value_type == ValueType::kUnsigned) && p.length < 64;
    if (layout && message.length >= 8) {
      std::uint32_t first_byte = layout->steps[0].byte;
      for (std::uint8_t k = 0; k < layout->step_count; ++k) {
        first_byte = std::min<std::uint32_t>(first_byte, layout->steps[k].byte);
      }
      const std::uint32_t base = std::min(first_byte, message.length - 8);
      if (layout->end_byte <= base + 8) {
        p.window = true;
        p.window_base = static_cast<std::uint8_t>(base);
        p.window_big_endian = s.byte_order == ByteOrder::kMotorola;
        // The raw LSB (the first step) sits at this bit of the word.
        const detail::BitStep& lsb = layout->steps[0];
        p.window_shift =
            static_cast<std::uint8_t>(p.window_big_endian ? 56 - 8 * (lsb.byte - base) + lsb.shift
                                                          : 8 * (lsb.byte - base) + lsb.shift);
      }
    }
    if (s.mux.is_multiplexed) {
      multiplexed = true;
      for (std::size_t j = 0; j < signals.size(); ++j) {
        if (j != i && signals[j].name == s.mux.multiplexor)
          p.mux_parent = static_cast<std::int32_t>(j);
      }
      p.ranges = s.mux.ranges.data();
      p.range_count = s.mux.ranges.size();
    }
    if (s.start_value_raw && std::isfinite(*s.start_value_raw)) {
      bool ignored = false;
      Plan integer = p;
      integer.type = s.value_type == ValueType::kSigned ? ValueType::kSigned : ValueType::kUnsigned;
      p.has_start_raw = true;
      p.start_raw = to_integer_raw(integer, *s.start_value_raw, ignored);
    }
  }
  // Multiplexors first: a signal's presence depends on the already encoded switch.
  std::vector<std::size_t> depth(plans_.size(), 0);
  for (std::size_t i = 0; i < plans_.size(); ++i) {
    for (std::int32_t cur = plans_[i].mux_parent; cur >= 0 && depth[i] <= plans_.size();
         cur = plans_[static_cast<std::size_t>(cur)].mux_parent) {
      ++depth[i];
    }
  }
  // Without multiplexing no signal's presence depends on bytes already written,
  // and without shared bits OR merges what insert() would write.
  gather_first_word_ = !multiplexed && !overlapping && message.length >= 8;
  encode_order_.resize(plans_.size());
  for (std::size_t i = 0; i < plans_.size(); ++i) encode_order_[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(encode_order_.begin(), encode_order_.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return depth[a] < depth[b]; });
  plan_word_path(word_bits);
}

// The word path serves messages of at most 8 bytes whose multiplexed signals
// (if any) all depend on one unconditional switch: the switch is read once and
// its value indexes the list of the signals it selects, so a frame costs its
// present signals only.
void MessageCodec::plan_word_path(const std::vector<std::uint64_t>& word_bits) {
  if (message_->length > 8) return;
  constexpr auto kOutside = std::numeric_limits<std::uint32_t>::max();
  std::int32_t selector = -1;
  for (std::size_t i = 0; i < plans_.size(); ++i) {
    const Plan& p = plans_[i];
    const auto index = static_cast<std::uint32_t>(i);
    if (p.end_byte == kOutside) {
      ++out_of_frame_;  // never decoded, always missing
    } else if (p.mux_parent < 0) {
      unconditional_.push_back(index);
    } else if (selector < 0 || p.mux_parent == selector) {
      selector = p.mux_parent;
      multiplexed_.push_back(index);
    } else {
      return;  // several switches: the general path
    }
  }
  if (selector >= 0) {
    const Plan& sw = plans_[static_cast<std::size_t>(selector)];
    if (sw.mux_parent >= 0 || sw.end_byte == kOutside) return;  // a cascade, or never present
    std::uint64_t top = 0;
    for (const std::uint32_t i : multiplexed_) {
      const Plan& p = plans_[i];
      for (std::size_t k = 0; k < p.range_count; ++k) {
        top = std::max<std::uint64_t>(top, std::min<std::uint64_t>(p.ranges[k].high,
                                                                   kMaxSwitchTable - 1));
        switch_beyond_table_ = switch_beyond_table_ || p.ranges[k].high >= kMaxSwitchTable;
      }
    }
    for (std::uint64_t value = 0; value <= top; ++value) {
      variant_begin_.push_back(static_cast<std::uint32_t>(variant_members_.size()));
      for (const std::uint32_t i : multiplexed_) {
        if (in_ranges(plans_[i], value)) variant_members_.push_back(i);
      }
      if (variant_members_.size() > kMaxVariantMembers) {
        variant_begin_.clear();
        variant_members_.clear();
        return;
      }
    }
    variant_begin_.push_back(static_cast<std::uint32_t>(variant_members_.size()));
    switch_ = selector;
  }
  // Encode ORs what it writes: no two signals present together may share a bit.
  std::uint64_t fixed = 0;
  bool shared = false;
  for (const std::uint32_t i : unconditional_) {
    shared = shared || (fixed & word_bits[i]) != 0;
    fixed |= word_bits[i];
  }
  for (std::size_t v = 0; v + 1 < variant_begin_.size(); ++v) {
    std::uint64_t used = fixed;
    for (std::uint32_t k = variant_begin_[v]; k < variant_begin_[v + 1]; ++k) {
      shared = shared || (used & word_bits[variant_members_[k]]) != 0;
      used |= word_bits[variant_members_[k]];
    }
  }
  if (switch_beyond_table_) {  // any combination may be selected there: all must be disjoint
    std::uint64_t used = fixed;
    for (const std::uint32_t i : multiplexed_) {
      shared = shared || (used & word_bits[i]) != 0;
      used |= word_bits[i];
    }
  }
  word_decode_ = true;
  word_encode_ = !shared;
}

MessageCodec::~MessageCodec() = default;
MessageCodec::MessageCodec(MessageCodec&&) noexcept = default;
MessageCodec& MessageCodec::operator=(MessageCodec&&) noexcept = default;

std::size_t MessageCodec::signal_count() const { return plans_.size(); }

std::optional<std::size_t> MessageCodec::signal_index(std::string_view name) const {
  const auto& signals = message_->signals;
  for (std::size_t i = 0; i < signals.size(); ++i) {
    if (signals[i].name == name) return i;
  }
  return std::nullopt;
}

namespace {

enum class Presence : std::uint8_t { kPresent, kInactive, kMissing };

// Walks the chain of multiplexors above signal i.
Presence presence(const std::vector<Plan>& plans, std::size_t i, const std::uint8_t* data,
                  std::size_t size) noexcept {
  std::size_t cur = i;
  for (std::size_t depth = 0; plans[cur].mux_parent >= 0 && depth <= plans.size(); ++depth) {
    const auto parent = static_cast<std::size_t>(plans[cur].mux_parent);
    if (plans[parent].end_byte > size) return Presence::kMissing;
    if (!in_ranges(plans[cur], extract(plans[parent], data, size))) return Presence::kInactive;
    cur = parent;
  }
  return Presence::kPresent;
}

}  // namespace

DecodeResult MessageCodec::decode(std::span<const std::uint8_t> data, std::span<double> phys,
                                  std::span<std::uint8_t> valid) const noexcept {
  DecodeResult result;
  const std::size_t n = plans_.size();
  if (phys.size() < n || valid.size() < n) return result;
  const std::size_t size = data.size();
  if (word_decode_ && size >= message_->length) return decode_word(data.data(), phys, valid);
  for (std::size_t i = 0; i < n; ++i) {
    const Plan& p = plans_[i];
    valid[i] = 0;
    if (p.end_byte > size) {
      ++result.missing;
      continue;
    }
    if (p.mux_parent >= 0) {
      const Presence state = presence(plans_, i, data.data(), size);
      if (state == Presence::kMissing) ++result.missing;
      if (state != Presence::kPresent) continue;
    }
    phys[i] = to_phys(p, extract(p, data.data(), size));
    valid[i] = 1;
    ++result.decoded;
  }
  return result;
}

DecodeResult MessageCodec::decode_word(const std::uint8_t* data, std::span<double> phys,
                                       std::span<std::uint8_t> valid) const noexcept {
  const Words words = load_words(data, message_->length);
  std::fill_n(valid.data(), plans_.size(), std::uint8_t{0});
  const auto one = [&](std::uint32_t i) {
    const Plan& p = plans_[i];
    phys[i] = to_phys(p, word_raw(p, words));
    valid[i] = 1;
  };
  DecodeResult result;
  result.missing = out_of_frame_;
  for (const std::uint32_t i : unconditional_) one(i);
  result.decoded = unconditional_.size();
  if (switch_ < 0) return result;
  const std::uint64_t value = word_raw(plans_[static_cast<std::size_t>(switch_)], words);
  if (value + 1 < variant_begin_.size()) {
    for (std::uint32_t k = variant_begin_[value]; k < variant_begin_[value + 1]; ++k) {
      one(variant_members_[k]);
    }
    result.decoded += variant_begin_[value + 1] - variant_begin_[value];
  } else if (switch_beyond_table_) {
    for (const std::uint32_t i : multiplexed_) {
      if (!in_ranges(plans_[i], value)) continue;
      one(i);
      ++result.decoded;
    }
  }
  return result;
}

std::uint64_t MessageCodec::decode_raw(std::span<const std::uint8_t> data,
                                       std::size_t signal) const noexcept {
  if (signal >= plans_.size() || plans_[signal].end_byte > data.size()) return 0;
  return extract(plans_[signal], data.data(), data.size());
}

double MessageCodec::raw_to_phys(std::uint64_t raw, std::size_t signal) const noexcept {
  if (signal >= plans_.size()) return std::numeric_limits<double>::quiet_NaN();
  return to_phys(plans_[signal], raw & plans_[signal].raw_mask);
}

EncodeResult MessageCodec::encode(std::span<const double> phys, std::span<std::uint8_t> data,
                                  std::span<std::uint8_t> saturated_signals) const noexcept {
  EncodeResult result;
  const std::size_t length = message_->length;
  if (data.size() < length || phys.size() < plans_.size()) {
    result.short_buffer = true;
    return result;
  }
  const bool flag = saturated_signals.size() >= plans_.size();
  if (flag) std::fill_n(saturated_signals.data(), plans_.size(), std::uint8_t{0});
  std::uint8_t* const flags = flag ? saturated_signals.data() : nullptr;
  if (word_encode_) return encode_word(phys.data(), data.data(), flags);
  std::fill_n(data.data(), length, std::uint8_t{0});
  // The signals of the first 8 bytes are gathered in registers and stored once.
  const bool gather = gather_first_word_;
  std::uint64_t gathered_le = 0;
  std::uint64_t gathered_be = 0;
  for (const std::uint32_t i : encode_order_) {
    const Plan& p = plans_[i];
    if (p.end_byte > length) continue;
    if (p.mux_parent >= 0 && presence(plans_, i, data.data(), length) != Presence::kPresent) {
      continue;
    }
    std::uint8_t* const signal_flag = flags == nullptr ? nullptr : flags + i;
    const std::uint64_t raw = encoded_raw(p, phys[i], result, signal_flag);
    if (gather && p.window && p.window_base == 0) {
      (p.window_big_endian ? gathered_be : gathered_le) |= (raw & p.raw_mask) << p.window_shift;
    } else {
      insert(p, raw, data.data(), length);
    }
  }
  if (gather) {
    // The bytes start at 0 and no two signals share a bit: OR merges.
    const std::uint64_t w = load_word(data.data(), false);
    store_word(data.data(), w | gathered_le | __builtin_bswap64(gathered_be), false);
  }
  return result;
}

EncodeResult MessageCodec::encode_word(const double* phys, std::uint8_t* data,
                                       std::uint8_t* saturated_signals) const noexcept {
  EncodeResult result;
  Words words;
  // The (masked) raw value written; no two signals share a bit, so OR merges.
  const auto one = [&](std::uint32_t i) {
    const Plan& p = plans_[i];
    std::uint8_t* const flag = saturated_signals == nullptr ? nullptr : saturated_signals + i;
    const std::uint64_t raw = encoded_raw(p, phys[i], result, flag) & p.raw_mask;
    const std::uint64_t bits = raw << p.word_shift;
    words.little |= p.big_endian ? 0 : bits;
    words.big |= p.big_endian ? bits : 0;
    return raw;
  };
  std::uint64_t value = 0;
  const auto selector = static_cast<std::uint32_t>(switch_);
  for (const std::uint32_t i : unconditional_) {
    const std::uint64_t raw = one(i);
    if (i == selector) value = raw;
  }
  if (switch_ >= 0) {
    if (value + 1 < variant_begin_.size()) {
      for (std::uint32_t k = variant_begin_[value]; k < variant_begin_[value + 1]; ++k) {
        one(variant_members_[k]);
      }
    } else if (switch_beyond_table_) {
      for (const std::uint32_t i : multiplexed_) {
        if (in_ranges(plans_[i], value)) one(i);
      }
    }
  }
  std::array<std::uint8_t, 8> bytes{};
  store_word(bytes.data(), words.little | __builtin_bswap64(words.big), false);
  if (message_->length > 0) std::memcpy(data, bytes.data(), message_->length);
  return result;
}

void MessageCodec::encode_raw(std::uint64_t raw, std::size_t signal,
                              std::span<std::uint8_t> data) const noexcept {
  if (signal >= plans_.size() || plans_[signal].end_byte > data.size()) return;
  insert(plans_[signal], raw, data.data(), data.size());
}

}  // namespace hil::dbc
