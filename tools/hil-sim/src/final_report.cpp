#include "final_report.hpp"

#include <iomanip>
#include <ostream>

#include "hil/rt/latency_summary.hpp"

namespace hil::sim {

void print_final_report(std::ostream& out, const rt::Snapshot& s, const rt::SimConfig& config) {
  const rt::LatencySummary latency = rt::summarize_latency(s.loop);
  const rt::RxStats& rx = s.rx;
  out << std::fixed << std::setprecision(3);
  out << "hil-sim: " << s.loop.ticks << " ticks executed, " << s.sim_time_s
      << " s simulated, period " << static_cast<double>(config.loop.period_ns) / 1000.0 << " us\n";
  out << "  deadline misses: " << s.loop.missed_ticks
      << " (fault: " << (s.loop.fault ? "yes" : "no") << ")\n";
  out << std::setprecision(1);
  out << "  wake-up latency: p50 " << latency.p50_us << " us, p99 " << latency.p99_us
      << " us, p99.9 " << latency.p999_us << " us, max " << latency.max_us << " us\n";
  out << "  compute per tick: max " << static_cast<double>(s.loop.compute_max_ns) / 1000.0
      << " us, " << s.loop.compute_over_half_period << " ticks at half a period or more\n";
  out << "  frames: in " << rx.frames_in << ", out " << rx.frames_out << ", send failed "
      << rx.send_failed << ", withheld by fault injection " << rx.fault_dropped << "\n";
  out << "  rejected: " << rx.rejected() << " (unknown id " << rx.unknown_id << ", wrong length "
      << rx.wrong_length << ", checksum " << rx.checksum_errors << ", counter " << rx.counter_errors
      << ", non-finite " << rx.non_finite << ", out of range " << rx.out_of_range << "); ignored "
      << rx.ignored << "; held while synchronising " << rx.sync_held << "\n";
  out << "  timeouts: " << rx.timeouts << "; in timeout now:";
  bool any = false;
  for (std::size_t i = 0; i < config.inputs.size(); ++i) {
    if ((rx.inputs_timed_out >> i) & 1U) {
      out << " " << config.inputs[i].message;
      any = true;
    }
  }
  out << (any ? "\n" : " none\n");
  out << "  saturated outputs: " << rx.saturated_out << " (diagnostics " << rx.saturated_diagnostics
      << "), model rejected steps " << s.model_rejected_steps << "\n";
  out << "  bus: " << can::to_string(s.bus_state) << ", rx dropped by kernel "
      << s.bus.rx_dropped_by_kernel << ", tx dropped " << s.bus.tx_dropped << ", reconnects "
      << s.bus.reconnects << "\n";
  out << "  vehicle: speed over ground " << s.outputs.speed_over_ground_mps << " m/s, model time "
      << s.outputs.time_s << " s\n";
  out << "  commands: applied " << s.commands_applied << ", rejected " << s.commands_rejected
      << "\n";
}

}  // namespace hil::sim
