// libFuzzer target: whatever an ECU may put on the bus, through the Engine on the
// in-process bus with config/hil.yaml and hil.dbc, so with every E2E profile hil.yaml
// uses (CRC-8 SAE J1850, AUTOSAR profiles 1 and 2). The input is a list of frames,
// each followed by one tick (standing for 40 periods: a timeout, if bit 7 is set):
//   byte op:  bits 0-1 the input message (3: an identifier from the input), bit 2
//             protected (payload from the input, then counter and checksum by the
//             ECU's own E2eTransmitter), bit 3 one bit flipped after protection,
//             bits 4-6 extended / FD / remote (unprotected frames), bit 7 40 periods
//   byte arg: the flipped bit, or the length of an unprotected frame (mod 65)
//   then the payload (and 4 identifier bytes first for op & 3 == 3).
// Checked on every frame: a protected frame with one bit flipped outside its counter
// is rejected and changes no received value; an intact one is never a checksum or
// length error; received and commanded values stay finite and within the DBC's
// ranges.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "engine_fuzzing.hpp"

namespace {

using namespace hil;

struct Input {
  const dbc::Message* message;
  dbc::E2eConfig e2e;
  std::vector<bool> counter_bit;  // payload bits the counter signal occupies
};

struct Setup {
  rt::SimConfig config = rt::load_sim_config(HIL_DEFAULT_YAML);
  dbc::Database database = dbc::parse_file(config.dbc_file);
  std::vector<Input> inputs;
  double max_drive_Nm = 0.0;
  double max_brake_Nm = 0.0;
  Setup() {
    for (const rt::InputMessageConfig& in : config.inputs) {
      Input input{database.find(in.message), in.e2e, {}};
      dbc::MessageCodec codec(*input.message);
      const auto counter = codec.signal_index(in.e2e.counter_signal);
      for (std::size_t bit = 0; bit < 8 * input.message->length; ++bit) {
        std::vector<std::uint8_t> payload(input.message->length, 0);
        payload[bit / 8] = static_cast<std::uint8_t>(1U << (bit % 8));
        input.counter_bit.push_back(counter && codec.decode_raw(payload, *counter) != 0);
      }
      inputs.push_back(std::move(input));
    }
    for (const dbc::Signal& s : database.find("ECU_TorqueCmd")->signals) {
      max_drive_Nm = std::max({max_drive_Nm, std::abs(s.minimum), std::abs(s.maximum)});
    }
    for (const dbc::Signal& s : database.find("ECU_BrakeCmd")->signals) {
      max_brake_Nm = std::max(max_brake_Nm, s.maximum);
    }
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

bool within(const model::VehicleInputs& in, const Setup& s) {
  for (std::size_t w = 0; w < model::kWheelCount; ++w) {
    if (!std::isfinite(in.steer_angle_rad[w]) || !std::isfinite(in.drive_torque_Nm[w]) ||
        !std::isfinite(in.brake_torque_Nm[w]) || std::abs(in.drive_torque_Nm[w]) > s.max_drive_Nm ||
        in.brake_torque_Nm[w] < 0.0 || in.brake_torque_Nm[w] > s.max_brake_Nm) {
      return false;
    }
  }
  return true;
}

bool same(const model::VehicleInputs& a, const model::VehicleInputs& b) {
  return a.steer_angle_rad == b.steer_angle_rad && a.drive_torque_Nm == b.drive_torque_Nm &&
         a.brake_torque_Nm == b.brake_torque_Nm;
}

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::size_t left() const { return size_ - at_; }
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Setup& s = setup();
  rt::test::FuzzWorld& world = rt::test::fuzz_world();
  rt::test::ModelDouble model;
  rt::Engine engine(s.config, s.database, model, world.sim_bus, *world.handoff);
  std::vector<rt::test::EcuMessage> ecu;
  for (const Input& in : s.inputs) ecu.emplace_back(*in.message, in.e2e);
  rt::LoopStats stats;
  std::uint64_t tick = 0;

  Reader r(data, size);
  while (r.left() >= 2) {
    const std::uint8_t op = r.byte();
    const std::uint8_t arg = r.byte();
    const std::size_t which = op & 3U;
    const bool protect = which < s.inputs.size() && (op & 4U) != 0;
    bool flipped = false;
    can::Frame f;
    if (protect) {
      const Input& in = s.inputs[which];
      f.id = in.message->id;
      f.len = static_cast<std::uint8_t>(in.message->length);
      for (std::size_t i = 0; i < f.len; ++i) f.data[i] = r.byte();
      ecu[which].e2e().protect(std::span<std::uint8_t>(f.data.data(), f.len));
      const std::size_t bit = arg % (8U * f.len);
      if ((op & 8U) != 0 && !in.counter_bit[bit]) {
        f.data[bit / 8] ^= static_cast<std::uint8_t>(1U << (bit % 8));
        flipped = true;
      }
    } else {
      if (which < s.inputs.size()) {
        f.id = s.inputs[which].message->id;
      } else {
        for (int i = 0; i < 4; ++i) f.id = (f.id << 8) | r.byte();
      }
      f.extended = (op & 0x10U) != 0;
      f.id &= f.extended ? can::kMaxExtendedId : can::kMaxStandardId;
      f.fd = (op & 0x20U) != 0;
      f.rtr = !f.fd && (op & 0x40U) != 0;
      f.len = static_cast<std::uint8_t>(std::min<std::size_t>(arg % 65, f.fd ? 64 : 8));
      for (std::size_t i = 0; i < f.len; ++i) f.data[i] = r.byte();
    }
    const rt::RxStats before = engine.snapshot().rx;
    const model::VehicleInputs received_before = engine.snapshot().received;
    world.ecu_bus.send(f);
    // Standing for 40 periods (a late wake-up), the tick also times the inputs out.
    rt::test::fuzz_tick(engine, s.config, tick, (op & 0x80U) != 0 ? 40 : 1, stats);
    if (!within(engine.snapshot().received, s) || !within(engine.snapshot().commanded, s)) {
      std::abort();
    }
    const rt::RxStats& after = engine.snapshot().rx;
    if (flipped && (after.rejected() != before.rejected() + 1 ||
                    !same(engine.snapshot().received, received_before))) {
      std::abort();
    }
    if (protect && !flipped &&
        (after.checksum_errors != before.checksum_errors ||
         after.wrong_length != before.wrong_length)) {
      std::abort();
    }
  }
  return 0;
}
