#include "signal_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hil/rt/config_error.hpp"
#include "hil/rt/snapshot.hpp"
#include "hil/rt/units.hpp"

namespace hil::rt {
namespace {

class Checker {
 public:
  Checker(const SimConfig& config, const dbc::Database& database)
      : config_(config), db_(database), dbc_name_(config.dbc_file.filename().string()) {}

  [[noreturn]] void fail(int line, const std::string& message) const {
    throw ConfigError(config_.file.string() + ":" + std::to_string(line) + ": " + message);
  }

  const dbc::Message& message(const std::string& name, int line) const {
    const dbc::Message* m = db_.find(name);
    if (m == nullptr) fail(line, "unknown message '" + name + "' (not in " + dbc_name_ + ")");
    return *m;
  }

  const dbc::Signal& signal(const dbc::Message& m, const std::string& name, int line) const {
    const dbc::Signal* s = m.find_signal(name);
    if (s == nullptr) {
      fail(line, "unknown signal '" + name + "' in message " + m.name + " (" + dbc_name_ + ")");
    }
    return *s;
  }

  bool sent_by_us(const dbc::Message& m) const {
    auto ours = [&](const std::string& node) {
      return node == config_.simulator_node ||
             std::find(config_.simulated_nodes.begin(), config_.simulated_nodes.end(), node) !=
                 config_.simulated_nodes.end();
    };
    if (ours(m.transmitter)) return true;
    return std::any_of(m.extra_transmitters.begin(), m.extra_transmitters.end(), ours);
  }

  // The signal's unit as the engine will convert it: the YAML's `unit:` where the
  // DBC has none or one the unit table does not know; it must agree with the DBC otherwise.
  Unit unit(const dbc::Signal& s, const std::string& yaml_unit, Dimension needed,
            const std::string& role, int line) const {
    const std::optional<Unit> from_dbc = find_unit(s.unit);
    std::optional<Unit> chosen = from_dbc;
    if (!yaml_unit.empty()) {
      const std::optional<Unit> from_yaml = find_unit(yaml_unit);
      if (!from_yaml) fail(line, "unknown unit '" + yaml_unit + "'");
      if (!s.unit.empty() && from_dbc &&
          (from_dbc->dimension != from_yaml->dimension || from_dbc->to_si != from_yaml->to_si)) {
        fail(line, "unit mismatch: hil.yaml says '" + yaml_unit + "', " + dbc_name_ + " says '" +
                       s.unit + "' for signal " + s.name);
      }
      chosen = from_yaml;
    }
    if (!chosen) {
      fail(line, "signal " + s.name + " has unit '" + s.unit +
                     "', which the unit table does not know; give its unit with `unit:`");
    }
    if (chosen->dimension != needed) {
      fail(line,
           "unit mismatch: signal " + s.name + " is in '" + std::string(chosen->name) + "' (" +
               to_string(chosen->dimension) + ") but " + role + " is a" +
               (needed == Dimension::kAngle || needed == Dimension::kAcceleration ? "n " : " ") +
               to_string(needed) + " value");
    }
    return *chosen;
  }

  const SimConfig& config() const { return config_; }
  const dbc::Database& db() const { return db_; }
  const std::string& dbc_name() const { return dbc_name_; }

 private:
  const SimConfig& config_;
  const dbc::Database& db_;
  std::string dbc_name_;
};

struct PhysicalSpan {
  double low;
  double high;
};

// What the signal can carry: its raw range scaled, narrowed by the DBC's [min|max].
PhysicalSpan holdable(const dbc::Signal& s) {
  PhysicalSpan span{-std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  if (s.value_type == dbc::ValueType::kUnsigned || s.value_type == dbc::ValueType::kSigned) {
    const double bits = static_cast<double>(s.length);
    const double raw_low = s.value_type == dbc::ValueType::kSigned ? -std::exp2(bits - 1) : 0.0;
    const double raw_high =
        s.value_type == dbc::ValueType::kSigned ? std::exp2(bits - 1) - 1.0 : std::exp2(bits) - 1.0;
    const double a = raw_low * s.factor + s.offset;
    const double b = raw_high * s.factor + s.offset;
    span = {std::min(a, b), std::max(a, b)};
  }
  if (s.minimum != 0.0 || s.maximum != 0.0) {
    span.low = std::max(span.low, s.minimum);
    span.high = std::min(span.high, s.maximum);
  }
  return span;
}

std::string number(double v) {
  std::string text = std::to_string(v);
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

std::unique_ptr<dbc::MessageCodec> make_codec(const dbc::Message& m) {
  return std::make_unique<dbc::MessageCodec>(m);
}

void check_e2e_signals(const Checker& c, const dbc::Message& m, const dbc::E2eConfig& e2e,
                       int line) {
  if (!e2e.counter_signal.empty()) c.signal(m, e2e.counter_signal, line);
  if (!e2e.checksum_signal.empty()) c.signal(m, e2e.checksum_signal, line);
}

bool is_e2e_signal(const dbc::E2eConfig& e2e, const std::string& name) {
  return name == e2e.counter_signal || name == e2e.checksum_signal;
}

void claim(const Checker& c, std::int16_t& owner, std::int16_t rx, const std::string& what,
           int line) {
  if (owner >= 0 && owner != rx) {
    c.fail(line, "model input " + what + " is already driven by message " +
                     c.config().inputs[static_cast<std::size_t>(owner)].message);
  }
  if (owner == rx) c.fail(line, "model input " + what + " is mapped twice in this message");
  owner = rx;
}

void claim_target(const Checker& c, ChannelOwners& owners, InputTarget target, std::int16_t rx,
                  int line) {
  const std::string name(to_string(target));
  switch (target) {
    case InputTarget::kSteerFL:
      claim(c, owners.steer[0], rx, name, line);
      break;
    case InputTarget::kSteerFR:
      claim(c, owners.steer[1], rx, name, line);
      break;
    case InputTarget::kSteerRL:
      claim(c, owners.steer[2], rx, name, line);
      break;
    case InputTarget::kSteerRR:
      claim(c, owners.steer[3], rx, name, line);
      break;
    case InputTarget::kSteerFront:
      claim(c, owners.steer[0], rx, name + " (front left)", line);
      claim(c, owners.steer[1], rx, name + " (front right)", line);
      break;
    case InputTarget::kSteerRear:
      claim(c, owners.steer[2], rx, name + " (rear left)", line);
      claim(c, owners.steer[3], rx, name + " (rear right)", line);
      break;
    case InputTarget::kSteerMode:
      claim(c, owners.steer_mode, rx, name, line);
      break;
    case InputTarget::kDriveFL:
      claim(c, owners.drive[0], rx, name, line);
      break;
    case InputTarget::kDriveFR:
      claim(c, owners.drive[1], rx, name, line);
      break;
    case InputTarget::kDriveRL:
      claim(c, owners.drive[2], rx, name, line);
      break;
    case InputTarget::kDriveRR:
      claim(c, owners.drive[3], rx, name, line);
      break;
    case InputTarget::kBrakeFL:
      claim(c, owners.brake[0], rx, name, line);
      break;
    case InputTarget::kBrakeFR:
      claim(c, owners.brake[1], rx, name, line);
      break;
    case InputTarget::kBrakeRL:
      claim(c, owners.brake[2], rx, name, line);
      break;
    case InputTarget::kBrakeRR:
      claim(c, owners.brake[3], rx, name, line);
      break;
  }
}

RxMessage compile_input(const Checker& c, const InputMessageConfig& in, std::int16_t rx_index,
                        ChannelOwners& owners) {
  const dbc::Message& m = c.message(in.message, in.line);
  if (c.sent_by_us(m)) {
    c.fail(in.line, "message " + m.name + " is sent by " + m.transmitter +
                        ", which hil-sim simulates; it cannot be an input");
  }
  RxMessage rx;
  rx.message = &m;
  rx.codec = make_codec(m);
  check_e2e_signals(c, m, in.e2e, in.e2e_line);
  if (!in.e2e.counter_signal.empty() || !in.e2e.checksum_signal.empty()) {
    try {
      rx.e2e = std::make_unique<dbc::E2eReceiver>(*rx.codec, in.e2e);
    } catch (const std::invalid_argument& e) {
      c.fail(in.e2e_line, "e2e of " + m.name + ": " + e.what());
    }
    if (!in.e2e.counter_signal.empty())
      rx.counter_index = rx.codec->signal_index(in.e2e.counter_signal);
  }
  if (in.timeout_ms) {
    rx.timeout_ns = static_cast<std::int64_t>(std::llround(*in.timeout_ms * 1e6));
  } else if (m.cycle_time_ms && *m.cycle_time_ms > 0) {
    // Two lost frames, and the next one up to half a cycle late: 3.5 cycles.
    rx.timeout_ns = 7 * static_cast<std::int64_t>(*m.cycle_time_ms) * 1'000'000 / 2;
  } else {
    c.fail(in.line, "message " + m.name + " has no GenMsgCycleTime in " + c.dbc_name() +
                        "; give its timeout with `timeout_ms:`");
  }
  if (rx.timeout_ns < c.config().loop.period_ns) {
    c.fail(in.line, "timeout of " + m.name + " is shorter than the loop period");
  }
  for (const InputSignalConfig& sc : in.signals) {
    const dbc::Signal& s = c.signal(m, sc.signal, sc.line);
    if (is_e2e_signal(in.e2e, s.name))
      c.fail(sc.line, "signal " + s.name + " is the message's E2E counter or checksum");
    const InputInfo& target = info(sc.target);
    const Unit u =
        c.unit(s, sc.unit, target.dimension, "model input " + std::string(target.name), sc.line);
    RxSignal signal;
    signal.index = *rx.codec->signal_index(s.name);
    signal.target = sc.target;
    signal.to_si = u.to_si;
    signal.range_checked = s.minimum != 0.0 || s.maximum != 0.0;
    signal.minimum = s.minimum;
    signal.maximum = s.maximum;
    claim_target(c, owners, sc.target, rx_index, sc.line);
    rx.signals.push_back(signal);
  }
  rx.phys.assign(rx.codec->signal_count(), 0.0);
  rx.valid.assign(rx.codec->signal_count(), 0);
  return rx;
}

TxSignal compile_output_signal(const Checker& c, const SignalPlan& plan, const dbc::Message& m,
                               const OutputMessageConfig& out, const OutputSignalConfig& sc,
                               std::size_t position) {
  const dbc::Signal& s = c.signal(m, sc.signal, sc.line);
  if (is_e2e_signal(out.e2e, s.name))
    c.fail(sc.line, "signal " + s.name + " is the message's E2E counter or checksum");
  const OutputInfo& source = info(sc.source);
  const Unit u =
      c.unit(s, sc.unit, source.dimension, "model output " + std::string(source.name), sc.line);
  TxSignal signal;
  signal.source = sc.source;
  signal.encoding = source.encoding;
  signal.from_si = 1.0 / u.to_si;
  signal.kind = source.kind;
  signal.realism = sc.realism;
  const bool realistic =
      sc.realism.bias != 0.0 || sc.realism.noise_std != 0.0 || sc.realism.delay_ticks != 0;
  if (realistic && source.kind != OutputKind::kMeasurement) {
    c.fail(sc.line, "bias, noise and delay apply to measured outputs only, not to " +
                        std::string(source.name));
  }
  signal.noise = GaussianNoise(sc.realism.seed != 0 ? sc.realism.seed : 0x5EED0000ULL + position);
  signal.delay = DelayLine(sc.realism.delay_ticks);

  const PhysicalSpan can_hold = holdable(s);
  if (source.encoding == Encoding::kWrap) {
    if (s.value_type != dbc::ValueType::kUnsigned || s.factor != 1.0 || s.offset != 0.0 ||
        s.length >= 64) {
      c.fail(sc.line, "output " + std::string(source.name) + " is a counter: signal " + s.name +
                          " must be unsigned with factor 1 and offset 0");
    }
    signal.modulus = std::uint64_t{1} << s.length;
  }
  if (sc.source == OutputSource::kEchoCounter) {
    const auto& inputs = c.config().inputs;
    const auto it = std::find_if(inputs.begin(), inputs.end(), [&](const InputMessageConfig& i) {
      return i.message == sc.echo_message;
    });
    if (it == inputs.end())
      c.fail(sc.line, "key 'echo': '" + sc.echo_message + "' is not one of the inputs");
    if (it->e2e.counter_signal.empty()) {
      c.fail(sc.line, "key 'echo': input " + sc.echo_message + " has no e2e counter to echo");
    }
    signal.echo_rx = static_cast<std::size_t>(it - inputs.begin());
    const dbc::Signal& counter =
        c.signal(*plan.rx[signal.echo_rx].message, it->e2e.counter_signal, sc.line);
    if (counter.length > s.length) {
      c.fail(sc.line, "signal " + s.name + " (" + std::to_string(s.length) +
                          " bits) cannot hold counter " + counter.name + " (" +
                          std::to_string(counter.length) + " bits)");
    }
  }
  double need_low = source.expected_min_si * signal.from_si;
  double need_high = source.expected_max_si * signal.from_si;
  if (sc.source == OutputSource::kInputsTimedOut) {
    need_low = 0.0;
    need_high = std::exp2(static_cast<double>(c.config().inputs.size())) - 1.0;
  }
  if (sc.range_min) need_low = *sc.range_min;
  if (sc.range_max) need_high = *sc.range_max;
  if (source.encoding == Encoding::kSaturate) {
    const double tolerance = std::abs(s.factor) / 2.0;
    if (can_hold.low > need_low + tolerance || can_hold.high < need_high - tolerance) {
      c.fail(sc.line, "signal " + s.name + " holds [" + number(can_hold.low) + ", " +
                          number(can_hold.high) + "] " + s.unit + " but output " +
                          std::string(source.name) + " needs [" + number(need_low) + ", " +
                          number(need_high) + "] " + s.unit +
                          " (set `range:` if this vehicle stays inside the signal's range)");
    }
  }
  signal.index = *plan.tx.back().codec->signal_index(s.name);
  return signal;
}

void compile_outputs(const Checker& c, SignalPlan& plan) {
  const SimConfig& config = c.config();
  for (const OutputMessageConfig& out : config.outputs) {
    const dbc::Message& m = c.message(out.message, out.line);
    if (!c.sent_by_us(m)) {
      c.fail(out.line, "message " + m.name + " is sent by " + m.transmitter +
                           ", which is neither " + config.simulator_node + " nor a simulated node");
    }
    const auto same =
        std::count_if(config.outputs.begin(), config.outputs.end(),
                      [&](const OutputMessageConfig& o) { return o.message == out.message; });
    if (same > 1) c.fail(out.line, "message " + m.name + " is listed twice in outputs");
  }
  std::size_t position = 0;
  for (const dbc::Message& m : c.db().messages) {
    if (!c.sent_by_us(m)) continue;
    const auto it = std::find_if(config.outputs.begin(), config.outputs.end(),
                                 [&](const OutputMessageConfig& o) { return o.message == m.name; });
    const OutputMessageConfig empty;
    const OutputMessageConfig& out = it != config.outputs.end() ? *it : empty;
    const int line = it != config.outputs.end() ? out.line : 1;

    plan.tx.emplace_back();
    TxMessage& tx = plan.tx.back();
    tx.message = &m;
    tx.codec = make_codec(m);
    check_e2e_signals(c, m, out.e2e, out.e2e_line);
    if (!out.e2e.counter_signal.empty() || !out.e2e.checksum_signal.empty()) {
      try {
        tx.e2e = std::make_unique<dbc::E2eTransmitter>(*tx.codec, out.e2e);
      } catch (const std::invalid_argument& e) {
        c.fail(out.e2e_line, "e2e of " + m.name + ": " + e.what());
      }
      tx.has_counter = !out.e2e.counter_signal.empty();
      tx.has_checksum = !out.e2e.checksum_signal.empty();
    }
    double cycle_ms = 0.0;
    if (out.cycle_ms) {
      cycle_ms = *out.cycle_ms;
    } else if (m.cycle_time_ms && *m.cycle_time_ms > 0) {
      cycle_ms = static_cast<double>(*m.cycle_time_ms);
    } else {
      c.fail(line, "message " + m.name + " has no GenMsgCycleTime in " + c.dbc_name() +
                       "; give it with `cycle_ms:` in an outputs entry");
    }
    tx.cycle_ns = static_cast<std::int64_t>(std::llround(cycle_ms * 1e6));
    if (tx.cycle_ns < config.loop.period_ns) {
      c.fail(line, "cycle time of " + m.name + " (" + number(cycle_ms) +
                       " ms) is shorter than the loop period");
    }
    // Staggered: the n-th transmitted message first leaves in tick n (modulo its cycle).
    const std::int64_t phase_ns = out.phase_ms
                                      ? static_cast<std::int64_t>(std::llround(*out.phase_ms * 1e6))
                                      : static_cast<std::int64_t>(position) * config.loop.period_ns;
    tx.next_due_ns = phase_ns % tx.cycle_ns;

    tx.start_phys.resize(tx.codec->signal_count());
    for (std::size_t i = 0; i < m.signals.size(); ++i) {
      const dbc::Signal& s = m.signals[i];
      tx.start_phys[*tx.codec->signal_index(s.name)] =
          s.start_value_raw.value_or(0.0) * s.factor + s.offset;
    }
    tx.phys = tx.start_phys;
    tx.saturated.assign(tx.codec->signal_count(), 0);
    for (const OutputSignalConfig& sc : out.signals) {
      const auto mapped =
          std::count_if(out.signals.begin(), out.signals.end(),
                        [&](const OutputSignalConfig& o) { return o.signal == sc.signal; });
      if (mapped > 1) c.fail(sc.line, "signal " + sc.signal + " is mapped twice");
      tx.signals.push_back(
          compile_output_signal(c, plan, m, out, sc, tx.signals.size() + 16 * position));
      tx.carries_latency_max = tx.carries_latency_max || sc.source == OutputSource::kLoopLatencyMax;
    }
    tx.faults.delayed.frames.resize(kDelayedFrameCapacity);
    tx.faults.delayed.due_ns.resize(kDelayedFrameCapacity);
    ++position;
  }
}

}  // namespace

std::int16_t SignalPlan::lookup(std::uint32_t id, bool extended) const {
  if (!extended) return id <= can::kMaxStandardId ? standard_ids[id] : kUnknownId;
  const auto it =
      std::lower_bound(extended_ids.begin(), extended_ids.end(), id,
                       [](const auto& entry, std::uint32_t key) { return entry.first < key; });
  return it != extended_ids.end() && it->first == id ? it->second : kUnknownId;
}

SignalPlan compile_signal_plan(const SimConfig& config, const dbc::Database& database) {
  const Checker c(config, database);
  auto node_known = [&](const std::string& node) {
    return std::find(database.nodes.begin(), database.nodes.end(), node) != database.nodes.end();
  };
  if (!node_known(config.simulator_node)) {
    c.fail(1, "nodes.simulator: node '" + config.simulator_node + "' is not in " + c.dbc_name());
  }
  for (const std::string& node : config.simulated_nodes) {
    if (!node_known(node))
      c.fail(1, "nodes.simulated: node '" + node + "' is not in " + c.dbc_name());
  }
  if (config.inputs.size() > kMaxInputMessages) {
    c.fail(config.inputs[kMaxInputMessages].line,
           "at most " + std::to_string(kMaxInputMessages) + " input messages");
  }
  SignalPlan plan;
  plan.rx.reserve(config.inputs.size());
  for (std::size_t i = 0; i < config.inputs.size(); ++i) {
    const InputMessageConfig& in = config.inputs[i];
    for (std::size_t j = 0; j < i; ++j) {
      if (config.inputs[j].message == in.message)
        c.fail(in.line, "message " + in.message + " is listed twice in inputs");
    }
    plan.rx.push_back(compile_input(c, in, static_cast<std::int16_t>(i), plan.owners));
  }
  compile_outputs(c, plan);

  plan.standard_ids.fill(kUnknownId);
  for (const dbc::Message& m : database.messages) {
    std::int16_t value = kNotAnInput;
    for (std::size_t i = 0; i < plan.rx.size(); ++i) {
      if (plan.rx[i].message == &m) value = static_cast<std::int16_t>(i);
    }
    if (m.extended) {
      plan.extended_ids.emplace_back(m.id, value);
    } else if (m.id <= can::kMaxStandardId) {
      plan.standard_ids[m.id] = value;
    }
  }
  std::sort(plan.extended_ids.begin(), plan.extended_ids.end());
  return plan;
}

}  // namespace hil::rt
