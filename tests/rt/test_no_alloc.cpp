// 10 000 ticks of the loop and the engine with the real twin-track model and ECU
// traffic: no heap allocation and no mutex, counted by tests/support's CountingScope,
// and no log line: nothing written to stdout or stderr while the loop runs.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <vector>

#include "counting_scope.hpp"
#include "engine_rig.hpp"
#include "fixed_queue_bus.hpp"
#include "hil/model/vehicle_factory.hpp"
#include "hil/rt/periodic_loop.hpp"

namespace hil::rt::test {
namespace {

// Points stdout and stderr at a temporary file while it lives; bytes() is what was
// written to either (stdio flushed first).
class StdoutStderrCapture {
 public:
  StdoutStderrCapture() : file_(std::tmpfile()) {
    std::fflush(nullptr);
    saved_out_ = dup(STDOUT_FILENO);
    saved_err_ = dup(STDERR_FILENO);
    dup2(fileno(file_), STDOUT_FILENO);
    dup2(fileno(file_), STDERR_FILENO);
  }
  ~StdoutStderrCapture() {
    restore();
    std::fclose(file_);
  }
  long bytes() {
    restore();
    struct stat info {};
    fstat(fileno(file_), &info);
    return static_cast<long>(info.st_size);
  }

 private:
  void restore() {
    if (saved_out_ < 0) return;
    std::fflush(nullptr);
    dup2(saved_out_, STDOUT_FILENO);
    dup2(saved_err_, STDERR_FILENO);
    close(saved_out_);
    close(saved_err_);
    saved_out_ = saved_err_ = -1;
  }
  std::FILE* file_;
  int saved_out_ = -1, saved_err_ = -1;
};

// Before each engine tick, the ECU's pre-encoded frames arrive every 10 ticks;
// commands come in now and then.
class EcuScript final : public TickHandler {
 public:
  EcuScript(Engine& engine, FixedQueueBus& bus, Handoff& handoff, std::vector<can::Frame> frames)
      : engine_(engine), bus_(bus), handoff_(handoff), frames_(std::move(frames)) {}
  TickResult on_tick(const TickContext& context, const LoopStats& stats) override {
    if (context.tick % 10 == 0 && next_ + 3 <= frames_.size()) {
      for (int i = 0; i < 3; ++i) bus_.inject(frames_[next_++]);
    }
    if (context.tick == 5000) {
      Command fault;
      fault.type = CommandType::kFaultCorruptChecksum;
      fault.message_id = 0x200;
      fault.count = 3;
      handoff_.commands.push(fault);
    }
    // Silence for 100 ms in the middle: timeouts and fallbacks are exercised too.
    if (context.tick == 6000) silence_until_ = 6100;
    if (context.tick < silence_until_) {
      while (bus_.receive(std::span<can::Frame>(drain_.data(), drain_.size())) > 0) {
      }
    }
    return engine_.on_tick(context, stats);
  }

 private:
  Engine& engine_;
  FixedQueueBus& bus_;
  Handoff& handoff_;
  std::vector<can::Frame> frames_;
  std::size_t next_ = 0;
  std::uint64_t silence_until_ = 0;
  std::array<can::Frame, 64> drain_{};
};

TEST(RealTimePath, TenThousandTicksAllocateNothingLockNothingLogNothing) {
  constexpr std::uint64_t kTicks = 10'000;
  SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  const dbc::Database database = dbc::parse_file(config.dbc_file);
  std::unique_ptr<model::VehicleModel> model = model::load_vehicle_model(config.vehicle_file);
  model->reset(model::InitialCondition{10.0, 0.0});
  FixedQueueBus bus;
  auto handoff = std::make_unique<Handoff>();
  handoff->frames.enable(true);
  Engine engine(config, database, *model, bus, *handoff);

  // The ECU's frames for the whole run, encoded with hil.yaml's E2E settings.
  std::vector<can::Frame> frames;
  std::vector<std::unique_ptr<EcuMessage>> ecu;
  for (const InputMessageConfig& in : config.inputs) {
    ecu.push_back(std::make_unique<EcuMessage>(*database.find(in.message), in.e2e));
  }
  ecu[0]->set("TorqueCmd_FL", 150.0);
  ecu[0]->set("TorqueCmd_FR", 150.0);
  ecu[1]->set("BrakeCmd_RL", 20.0);
  ecu[2]->set("SteerCmd_Mode", 0);
  ecu[2]->set("SteerCmd_FrontAngle", 2.0);
  for (std::uint64_t t = 0; t < kTicks / 10; ++t) {
    for (auto& m : ecu) frames.push_back(m->frame());
  }
  EcuScript script(engine, bus, *handoff, std::move(frames));

  SimulatedClock clock;
  clock.set_wake_latency_ns(2'000);
  LoopConfig loop_config;
  loop_config.period_ns = config.loop.period_ns;
  PeriodicLoop loop(clock, loop_config);
  std::atomic<bool> stop{false};

  StdoutStderrCapture output;
  long allocations = 0, mutex_locks = 0;
  {
    hil::test::CountingScope counting;
    loop.run(script, stop, kTicks);
    allocations = counting.allocations();
    mutex_locks = counting.mutex_locks();
  }
  EXPECT_EQ(output.bytes(), 0) << "the loop logged";
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(mutex_locks, 0);
  // The run did what it should have, so the zero counts mean something.
  const Snapshot& s = engine.snapshot();
  EXPECT_EQ(s.loop.ticks, kTicks);
  EXPECT_GE(s.rx.frames_in, 2900U);
  EXPECT_EQ(s.rx.rejected(), 0U);
  EXPECT_GE(s.rx.timeouts, 3U);  // the 100 ms silence
  EXPECT_GT(s.rx.frames_out, kTicks);
  EXPECT_GT(s.outputs.speed_over_ground_mps, 10.0);  // 300 Nm drive accelerated the car
  EXPECT_EQ(s.commands_applied, 1U);
}

TEST(RealTimePath, TheOutputCaptureSeesALogLine) {
  StdoutStderrCapture output;
  std::fprintf(stderr, "a log line\n");
  EXPECT_EQ(output.bytes(), 11);
}

}  // namespace
}  // namespace hil::rt::test
