#pragma once
// Test harness: the engine with the default hil.yaml/hil.dbc on a VirtualBus,
// a scripted ECU on the other endpoint, a model double, ticked in lock-step.
#include <array>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hil/can/virtual_bus.hpp"
#include "hil/dbc/codec.hpp"
#include "hil/dbc/database.hpp"
#include "hil/dbc/e2e.hpp"
#include "hil/rt/engine.hpp"
#include "hil/rt/sim_config.hpp"

namespace hil::rt::test {

inline std::filesystem::path source_dir() {
  const char* dir = std::getenv("HIL_SOURCE_DIR");
  return dir != nullptr ? std::filesystem::path(dir) : std::filesystem::current_path();
}

// Records what the engine gives it; outputs are set by the test.
class ModelDouble final : public model::VehicleModel {
 public:
  model::StepStatus step(const model::VehicleInputs& inputs, double dt_s) override {
    last_inputs = inputs;
    last_dt_s = dt_s;
    ++steps;
    total_time_s += dt_s;
    out.time_s = total_time_s;
    return model::StepStatus::kOk;
  }
  const model::VehicleOutputs& outputs() const override { return out; }
  void reset(const model::InitialCondition& initial) override {
    ++resets;
    out = model::VehicleOutputs{};
    out.speed_over_ground_mps = initial.speed_mps;
  }
  void set_road_friction(double scale) override { friction = scale; }
  std::uint64_t rejected_steps() const override { return 0; }
  std::string_view name() const override { return "model double"; }

  model::VehicleOutputs out{};
  model::VehicleInputs last_inputs{};
  double last_dt_s = 0.0;
  double total_time_s = 0.0;
  std::uint64_t steps = 0;
  int resets = 0;
  double friction = 1.0;
};

struct SeenFrame {
  std::uint64_t tick;
  can::Frame frame;
};

// The ECU's side of one message: codec and E2E with hil.yaml's settings.
class EcuMessage {
 public:
  EcuMessage(const dbc::Message& message, const dbc::E2eConfig& e2e)
      : codec_(std::make_unique<dbc::MessageCodec>(message)), phys_(codec_->signal_count(), 0.0) {
    if (!e2e.counter_signal.empty() || !e2e.checksum_signal.empty()) {
      e2e_ = std::make_unique<dbc::E2eTransmitter>(*codec_, e2e);
    }
  }
  void set(const std::string& signal, double value) {
    phys_[*codec_->signal_index(signal)] = value;
  }
  can::Frame frame() {
    can::Frame f;
    f.id = codec_->message().id;
    f.len = static_cast<std::uint8_t>(codec_->message().length);
    std::span<std::uint8_t> payload(f.data.data(), f.len);
    codec_->encode(phys_, payload);
    if (e2e_) e2e_->protect(payload);
    return f;
  }
  dbc::E2eTransmitter& e2e() { return *e2e_; }
  const dbc::MessageCodec& codec() const { return *codec_; }

 private:
  std::unique_ptr<dbc::MessageCodec> codec_;
  std::unique_ptr<dbc::E2eTransmitter> e2e_;
  std::vector<double> phys_;
};

class EngineRig {
 public:
  explicit EngineRig(SimConfig cfg) : config(std::move(cfg)) {
    database = dbc::parse_file(config.dbc_file);
    // Both ends opened as hil-sim opens its bus: CAN FD where the configuration has it.
    const bool fd = required_bus_options(config, database).fd;
    sim_bus.emplace(medium, roomy(fd));
    ecu_bus.emplace(medium, roomy(fd));
    handoff = std::make_unique<Handoff>();
    engine = std::make_unique<Engine>(config, database, model, *sim_bus, *handoff);
  }
  EngineRig() : EngineRig(load_sim_config(source_dir() / "config" / "hil.yaml")) {}

  // One tick (standing for `periods` periods), then whatever the ECU received.
  void tick(std::uint32_t periods = 1) {
    next_tick += periods - 1;
    TickContext context;
    context.tick = next_tick;
    context.periods = periods;
    context.period_ns = config.loop.period_ns;
    context.deadline_ns = static_cast<std::int64_t>(next_tick + 1) * context.period_ns;
    context.wake_ns = context.deadline_ns;
    context.wall_ns = context.deadline_ns;
    stats.ticks += 1;
    stats.missed_ticks += periods - 1;
    engine->on_tick(context, stats);
    std::array<can::Frame, 32> batch;
    while (const std::size_t n = ecu_bus->receive(batch)) {
      for (std::size_t i = 0; i < n; ++i) seen.push_back({next_tick, batch[i]});
    }
    ++next_tick;
  }
  void ticks(std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) tick();
  }

  EcuMessage& ecu(const std::string& name) {
    auto it = ecu_messages.find(name);
    if (it == ecu_messages.end()) {
      dbc::E2eConfig e2e;
      for (const InputMessageConfig& in : config.inputs) {
        if (in.message == name) e2e = in.e2e;
      }
      it =
          ecu_messages.emplace(name, std::make_unique<EcuMessage>(*database.find(name), e2e)).first;
    }
    return *it->second;
  }
  void ecu_send(const can::Frame& frame) { ecu_bus->send(frame); }
  void ecu_send(const std::string& name) { ecu_bus->send(ecu(name).frame()); }
  // A frame whose counter the engine's check synchronises on and holds back (the
  // default sync_frames 1), so that the next frame of the message, sent in the same
  // period or later, is the first one applied.
  void ecu_synchronise(const std::string& name) { ecu_send(name); }

  std::vector<SeenFrame> frames_with_id(std::uint32_t id) const {
    std::vector<SeenFrame> out;
    for (const SeenFrame& f : seen) {
      if (f.frame.id == id) out.push_back(f);
    }
    return out;
  }
  // Decodes one signal of a frame the ECU received.
  double decode(const std::string& message, const std::string& signal,
                const can::Frame& frame) const {
    const dbc::Message& m = *database.find(message);
    dbc::MessageCodec codec(m);
    std::vector<double> phys(codec.signal_count());
    std::vector<std::uint8_t> valid(codec.signal_count());
    codec.decode(std::span<const std::uint8_t>(frame.data.data(), frame.len), phys, valid);
    return phys[*codec.signal_index(signal)];
  }
  std::uint32_t id_of(const std::string& message) const { return database.find(message)->id; }
  const Snapshot& snapshot() const { return engine->snapshot(); }

  SimConfig config;
  dbc::Database database;
  ModelDouble model;
  can::VirtualMedium medium;
  // Room for more than one tick's receive bound (1024 frames), so a test can flood it.
  static can::VirtualBusOptions roomy(bool fd) {
    can::VirtualBusOptions options;
    options.receive_queue_capacity = 4096;
    options.fd = fd;
    return options;
  }
  std::optional<can::VirtualBus> sim_bus;
  std::optional<can::VirtualBus> ecu_bus;
  std::unique_ptr<Handoff> handoff;
  std::unique_ptr<Engine> engine;
  LoopStats stats;
  std::uint64_t next_tick = 0;
  std::vector<SeenFrame> seen;
  std::map<std::string, std::unique_ptr<EcuMessage>> ecu_messages;
};

}  // namespace hil::rt::test
