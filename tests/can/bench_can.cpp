// Frames per second through SocketCanBus on vcan against can-utils, measured in the same
// run (needs vcan: run inside tests/vm/run-in-vm where the kernel has none):
//   receive: cangen -g 0 floods; SocketCanBus vs candump receives.  ratio = bus / candump
//   send:    SocketCanBus vs cangen -g 0 sends, candump listening. ratio = bus / cangen
// Receive rates count frames that reached the receiver (a receiver that cannot keep up
// loses frames: bus_loss), over the sender's run time. Send rates count frames the kernel
// accepted; candump listens in both halves so that the kernel does the same work per frame
// (delivery, receive timestamps). The cangen start-up (measured with -n 1 in each iteration) is
// subtracted. Frames per flood: HIL_BENCH_CAN_FRAMES (default 200000).
#include <benchmark/benchmark.h>
#include <sched.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "hil/can/socketcan_bus.hpp"
#include "vcan_support.hpp"

namespace hil::can {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint32_t kFloodId = 0x42A;

std::size_t frames_per_flood() {
  const char* env = std::getenv("HIL_BENCH_CAN_FRAMES");
  return env ? std::stoul(env) : 200'000;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

testing::VcanInterface& interface() {
  static std::unique_ptr<testing::VcanInterface> vcan = testing::VcanInterface::create();
  return *vcan;
}

// Receivers bound to the interface, from the kernel's own list.
int receivers_on(const std::string& name) {
  std::ifstream in("/proc/net/can/rcvlist_all");
  int count = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("   " + name + " ", 0) == 0) ++count;
  }
  return count;
}

// Time a receiver gets after the sender has finished to drain its socket queue.
constexpr auto kDrainTime = std::chrono::milliseconds(500);

// candump as the independent receiver: started, waited for until its socket is bound,
// stopped (SIGTERM: it flushes and exits) after the drain time, then its lines counted.
class Candump {
 public:
  Candump()
      : path_(testing::temp_path("bench-candump")),
        before_(receivers_on(interface().name())),
        process_({"candump", "-L", interface().name()}, path_) {
    testing::eventually([this] { return receivers_on(interface().name()) > before_; });
  }
  ~Candump() { std::remove(path_.c_str()); }
  std::size_t flood_frames_received() {
    std::this_thread::sleep_for(kDrainTime);
    process_.stop();
    const std::string dump = testing::read_file(path_);
    std::size_t count = 0;
    char id[8];
    std::snprintf(id, sizeof(id), " %03X#", kFloodId);
    for (std::size_t at = dump.find(id); at != std::string::npos; at = dump.find(id, at + 1)) {
      ++count;
    }
    return count;
  }

 private:
  std::string path_;
  int before_;
  testing::BackgroundProcess process_;
};

// Runs cangen to completion; returns its run time without process start-up, or a
// negative value if cangen failed (e.g. ENOBUFS, which it reports and exits on).
double cangen_seconds(std::size_t frames) {
  auto run = [](std::size_t n) {
    char id[8];
    std::snprintf(id, sizeof(id), "%03X", kFloodId);
    const auto start = Clock::now();
    testing::BackgroundProcess cangen({"cangen", interface().name(), "-g", "0", "-I", id, "-L", "8",
                                       "-D", "i", "-n", std::to_string(n)},
                                      "/dev/null");
    return cangen.wait() == 0 ? seconds_since(start) : -1.0;
  };
  const double startup = run(1);
  const double total = run(frames);
  if (startup < 0 || total < 0) return -1.0;
  return std::max(total - startup, 1e-9);
}

SocketCanOptions bus_options() {
  SocketCanOptions options;
  options.interface = interface().name();
  return options;
}

void report(benchmark::State& state, double bus_fps, double canutils_fps, double loss) {
  state.counters["bus_fps"] = bus_fps;
  state.counters["canutils_fps"] = canutils_fps;
  state.counters["ratio"] = bus_fps / canutils_fps;
  state.counters["bus_loss"] = loss;
}

void BM_ReceiveVsCandump(benchmark::State& state) {
  const std::size_t frames = frames_per_flood();
  double bus_fps = 0, candump_fps = 0, loss = 0;
  for (auto _ : state) {
    double candump_s = 0;
    std::size_t candump_got = 0;
    {
      Candump candump;
      candump_s = cangen_seconds(frames);
      if (candump_s < 0) return state.SkipWithError("cangen failed");
      candump_got = candump.flood_frames_received();
    }
    SocketCanBus bus(bus_options());
    std::atomic<bool> sender_done{false};
    std::size_t got = 0;
    std::thread receiver([&] {
      std::array<Frame, 64> batch;
      auto idle_since = Clock::now();
      while (!sender_done || Clock::now() - idle_since < kDrainTime) {
        const std::size_t n = bus.receive(batch);
        for (std::size_t i = 0; i < n; ++i) got += batch[i].id == kFloodId ? 1 : 0;
        if (n == 0) {
          sched_yield();
        } else {
          idle_since = Clock::now();
        }
      }
    });
    const double bus_s = cangen_seconds(frames);
    sender_done = true;
    receiver.join();
    if (bus_s < 0) return state.SkipWithError("cangen failed");
    state.SetIterationTime(bus_s);
    bus_fps += static_cast<double>(got) / bus_s;
    candump_fps += static_cast<double>(candump_got) / candump_s;
    loss += 1.0 - static_cast<double>(got) / static_cast<double>(frames);
  }
  const auto n = static_cast<double>(state.iterations());
  report(state, bus_fps / n, candump_fps / n, loss / n);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(frames));
}

void BM_SendVsCangen(benchmark::State& state) {
  const std::size_t frames = frames_per_flood();
  double bus_fps = 0, cangen_fps = 0, loss = 0;
  for (auto _ : state) {
    double cangen_s = 0;
    {
      Candump candump;
      cangen_s = cangen_seconds(frames);
      candump.flood_frames_received();
    }
    if (cangen_s < 0) return state.SkipWithError("cangen failed");
    Candump candump;
    SocketCanBus bus(bus_options());
    Frame frame;
    frame.id = kFloodId;
    frame.len = 8;
    const auto start = Clock::now();
    for (std::size_t i = 0; i < frames; ++i) {
      frame.data[0] = static_cast<std::uint8_t>(i);
      bus.send(frame);
    }
    const double bus_s = seconds_since(start);
    candump.flood_frames_received();
    state.SetIterationTime(bus_s);
    bus_fps += static_cast<double>(bus.counters().tx_frames) / bus_s;
    cangen_fps += static_cast<double>(frames) / cangen_s;
    loss += 1.0 - static_cast<double>(bus.counters().tx_frames) / static_cast<double>(frames);
  }
  const auto n = static_cast<double>(state.iterations());
  report(state, bus_fps / n, cangen_fps / n, loss / n);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(frames));
}

BENCHMARK(BM_ReceiveVsCandump)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SendVsCangen)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hil::can

int main(int argc, char** argv) {
  if (!hil::can::testing::VcanInterface::create()) {
    std::fprintf(stderr, "bench_can: skipped, %s\n", hil::can::testing::kNoVcan);
    return 77;  // ctest SKIP_RETURN_CODE
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
