// 10 000 ticks of the loop and the engine with the real twin-track model and ECU
// traffic: no heap allocation and no mutex, counted by replacing operator new
// and interposing malloc and pthread_mutex_lock in this test binary.
#include <gtest/gtest.h>
#include <pthread.h>

// The replacement operators below pair new with free() on purpose; GCC's check
// cannot see that every new here is malloc-based.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "engine_rig.hpp"
#include "fixed_queue_bus.hpp"
#include "hil/model/vehicle_factory.hpp"
#include "hil/rt/periodic_loop.hpp"

namespace {

thread_local bool counting = false;
std::atomic<long> allocations{0};
std::atomic<long> mutex_locks{0};

void note_allocation() {
  if (counting) allocations.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

// operator new in all its forms.
void* operator new(std::size_t size) {
  note_allocation();
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  note_allocation();
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void* operator new(std::size_t size, std::align_val_t align) {
  note_allocation();
  void* p = nullptr;
  if (posix_memalign(&p, static_cast<std::size_t>(align), size == 0 ? 1 : size) != 0)
    throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t size, std::align_val_t align) { return operator new(size, align); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

#if defined(__SANITIZE_ADDRESS__)
// ASan owns malloc and the pthread interceptors: only operator new is counted
// there; the Release build of this test counts malloc and mutexes as well.
#define HIL_INTERPOSE_LIBC 0
#else
#define HIL_INTERPOSE_LIBC 1
#endif

extern "C" {
#if HIL_INTERPOSE_LIBC
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t size) {
  note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  note_allocation();
  return __libc_realloc(p, size);
}
// glibc keeps the implementation under this older versioned name as well.
int hil_real_mutex_lock(pthread_mutex_t*);
int hil_real_mutex_trylock(pthread_mutex_t*);
__asm__(".symver hil_real_mutex_lock,__pthread_mutex_lock@GLIBC_2.2.5");
__asm__(".symver hil_real_mutex_trylock,__pthread_mutex_trylock@GLIBC_2.2.5");
int pthread_mutex_lock(pthread_mutex_t* mutex) {
  if (counting) mutex_locks.fetch_add(1, std::memory_order_relaxed);
  return hil_real_mutex_lock(mutex);
}
int pthread_mutex_trylock(pthread_mutex_t* mutex) {
  if (counting) mutex_locks.fetch_add(1, std::memory_order_relaxed);
  return hil_real_mutex_trylock(mutex);
}
#endif
}

namespace hil::rt::test {
namespace {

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

TEST(RealTimePath, TenThousandTicksAllocateNothingAndLockNothing) {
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

  counting = true;
  loop.run(script, stop, kTicks);
  counting = false;

  EXPECT_EQ(allocations.load(), 0);
  EXPECT_EQ(mutex_locks.load(), 0);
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

TEST(RealTimePath, TheCountersSeeAllocationsAndLocks) {
  // The instruments themselves: an allocation and a mutex must register.
  counting = true;
  auto* p = new int(3);
  std::vector<int> v(10);
  pthread_mutex_t m = PTHREAD_MUTEX_INITIALIZER;
  pthread_mutex_lock(&m);
  pthread_mutex_unlock(&m);
  counting = false;
  delete p;
  EXPECT_GE(allocations.load(), 2);
  EXPECT_EQ(mutex_locks.load(), HIL_INTERPOSE_LIBC ? 1 : 0);
  allocations = 0;
  mutex_locks = 0;
}

}  // namespace
}  // namespace hil::rt::test
