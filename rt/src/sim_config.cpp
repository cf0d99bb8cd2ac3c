#include "hil/rt/sim_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>

#include "signal_catalog.hpp"

namespace hil::rt {
namespace {

// Reads one YAML document, every error naming file:line.
class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw ConfigError(file_.string() + ":" + std::to_string(line(node)) + ": " + message);
  }
  static int line(const YAML::Node& node) { return node.Mark().line + 1; }

  void require_map(const YAML::Node& node, const std::string& what) const {
    if (!node.IsMap()) fail(node, what + ": expected a mapping");
  }
  void allow_keys(const YAML::Node& map, std::initializer_list<std::string_view> keys,
                  const std::string& where) const {
    for (const auto& entry : map) {
      const std::string key = entry.first.as<std::string>();
      bool known = false;
      for (const std::string_view k : keys) known = known || k == key;
      if (!known) fail(entry.first, "unknown key '" + key + "' in " + where);
    }
  }
  std::string string(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, "key '" + key + "': expected a string");
    return node.as<std::string>();
  }
  double number(const YAML::Node& node, const std::string& key) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
      fail(node, "key '" + key + "': expected a number");
    }
    return value;
  }
  double positive(const YAML::Node& node, const std::string& key) const {
    const double value = number(node, key);
    if (value <= 0.0) fail(node, "key '" + key + "': expected a positive number");
    return value;
  }
  std::int64_t integer(const YAML::Node& node, const std::string& key, std::int64_t min,
                       std::int64_t max) const {
    std::int64_t value = 0;
    if (!node.IsScalar() || !YAML::convert<std::int64_t>::decode(node, value) || value < min ||
        value > max) {
      fail(node, "key '" + key + "': expected an integer in [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
    }
    return value;
  }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

dbc::ChecksumAlgorithm parse_algorithm(const Reader& r, const YAML::Node& node) {
  const std::string name = r.string(node, "algorithm");
  if (name == "none") return dbc::ChecksumAlgorithm::kNone;
  if (name == "crc8_sae_j1850") return dbc::ChecksumAlgorithm::kCrc8SaeJ1850;
  if (name == "autosar_profile1") return dbc::ChecksumAlgorithm::kAutosarProfile1;
  if (name == "autosar_profile2") return dbc::ChecksumAlgorithm::kAutosarProfile2;
  if (name == "byte_sum") return dbc::ChecksumAlgorithm::kByteSum;
  if (name == "nibble_sum") return dbc::ChecksumAlgorithm::kNibbleSum;
  if (name == "xor") return dbc::ChecksumAlgorithm::kXor;
  r.fail(node,
         "key 'algorithm': expected none, crc8_sae_j1850, autosar_profile1, autosar_profile2, "
         "byte_sum, nibble_sum or xor, found '" +
             name + "'");
}

dbc::E2eConfig parse_e2e(const Reader& r, const YAML::Node& node) {
  r.require_map(node, "e2e");
  r.allow_keys(node,
               {"algorithm", "counter", "checksum", "data_id", "data_id_list", "max_counter_jump",
                "sync_frames"},
               "e2e");
  dbc::E2eConfig e2e;
  if (node["algorithm"]) e2e.algorithm = parse_algorithm(r, node["algorithm"]);
  if (node["counter"]) e2e.counter_signal = r.string(node["counter"], "counter");
  if (node["checksum"]) e2e.checksum_signal = r.string(node["checksum"], "checksum");
  if (node["data_id"]) {
    e2e.data_id = static_cast<std::uint16_t>(r.integer(node["data_id"], "data_id", 0, 0xFFFF));
  }
  if (const YAML::Node list = node["data_id_list"]) {
    if (!list.IsSequence() || list.size() != 16) {
      r.fail(list, "key 'data_id_list': expected a list of 16 bytes");
    }
    for (const auto& item : list) {
      e2e.data_id_list.push_back(
          static_cast<std::uint8_t>(r.integer(item, "data_id_list", 0, 255)));
    }
  }
  if (node["max_counter_jump"]) {
    e2e.max_counter_jump =
        static_cast<std::uint32_t>(r.integer(node["max_counter_jump"], "max_counter_jump", 1, 14));
  }
  if (node["sync_frames"]) {
    e2e.sync_frames =
        static_cast<std::uint32_t>(r.integer(node["sync_frames"], "sync_frames", 0, 15));
  }
  const bool has_checksum = !e2e.checksum_signal.empty();
  const bool needs_checksum = e2e.algorithm != dbc::ChecksumAlgorithm::kNone;
  if (has_checksum != needs_checksum) {
    r.fail(node, has_checksum ? "e2e: a checksum signal needs an algorithm other than none"
                              : "e2e: algorithm needs a checksum signal");
  }
  if (e2e.algorithm == dbc::ChecksumAlgorithm::kAutosarProfile2 && e2e.data_id_list.empty()) {
    r.fail(node, "e2e: autosar_profile2 needs data_id_list (16 bytes)");
  }
  return e2e;
}

InputMessageConfig parse_input(const Reader& r, const YAML::Node& node) {
  r.require_map(node, "inputs entry");
  r.allow_keys(node, {"message", "timeout_ms", "e2e", "signals"}, "an inputs entry");
  InputMessageConfig input;
  input.line = Reader::line(node);
  if (!node["message"]) r.fail(node, "inputs entry: key 'message' missing");
  input.message = r.string(node["message"], "message");
  if (node["timeout_ms"]) input.timeout_ms = r.positive(node["timeout_ms"], "timeout_ms");
  if (node["e2e"]) {
    input.e2e = parse_e2e(r, node["e2e"]);
    input.e2e_line = Reader::line(node["e2e"]);
  }
  const YAML::Node signals = node["signals"];
  if (!signals || !signals.IsSequence() || signals.size() == 0) {
    r.fail(node,
           "inputs entry '" + input.message + "': key 'signals' must list at least one signal");
  }
  for (const auto& s : signals) {
    r.require_map(s, "signals entry");
    r.allow_keys(s, {"signal", "input", "unit"}, "an input signal");
    if (!s["signal"] || !s["input"]) r.fail(s, "input signal: keys 'signal' and 'input' required");
    InputSignalConfig signal;
    signal.line = Reader::line(s);
    signal.signal = r.string(s["signal"], "signal");
    const std::string target = r.string(s["input"], "input");
    const InputInfo* known = find_input(target);
    if (known == nullptr) {
      std::string names;
      for (const InputInfo& i : input_catalog())
        names += (names.empty() ? "" : ", ") + std::string(i.name);
      r.fail(s["input"], "unknown model input '" + target + "' (known: " + names + ")");
    }
    signal.target = known->target;
    if (s["unit"]) signal.unit = r.string(s["unit"], "unit");
    input.signals.push_back(signal);
  }
  return input;
}

SensorRealism parse_realism(const Reader& r, const YAML::Node& s) {
  SensorRealism realism;
  if (s["bias"]) realism.bias = r.number(s["bias"], "bias");
  if (s["noise_std"]) {
    realism.noise_std = r.number(s["noise_std"], "noise_std");
    if (realism.noise_std < 0.0) r.fail(s["noise_std"], "key 'noise_std': expected >= 0");
  }
  if (s["seed"]) {
    realism.seed = static_cast<std::uint64_t>(
        r.integer(s["seed"], "seed", 0, std::numeric_limits<std::int64_t>::max()));
  }
  if (s["delay_ticks"]) {
    realism.delay_ticks =
        static_cast<std::uint32_t>(r.integer(s["delay_ticks"], "delay_ticks", 0, 10000));
  }
  return realism;
}

OutputMessageConfig parse_output(const Reader& r, const YAML::Node& node) {
  r.require_map(node, "outputs entry");
  r.allow_keys(node, {"message", "cycle_ms", "phase_ms", "e2e", "signals"}, "an outputs entry");
  OutputMessageConfig output;
  output.line = Reader::line(node);
  if (!node["message"]) r.fail(node, "outputs entry: key 'message' missing");
  output.message = r.string(node["message"], "message");
  if (node["cycle_ms"]) output.cycle_ms = r.positive(node["cycle_ms"], "cycle_ms");
  if (node["phase_ms"]) {
    output.phase_ms = r.number(node["phase_ms"], "phase_ms");
    if (*output.phase_ms < 0.0) r.fail(node["phase_ms"], "key 'phase_ms': expected >= 0");
  }
  if (node["e2e"]) {
    output.e2e = parse_e2e(r, node["e2e"]);
    output.e2e_line = Reader::line(node["e2e"]);
  }
  if (const YAML::Node signals = node["signals"]) {
    if (!signals.IsSequence()) r.fail(signals, "key 'signals': expected a list");
    for (const auto& s : signals) {
      r.require_map(s, "signals entry");
      r.allow_keys(
          s,
          {"signal", "output", "unit", "echo", "range", "bias", "noise_std", "seed", "delay_ticks"},
          "an output signal");
      if (!s["signal"] || !s["output"])
        r.fail(s, "output signal: keys 'signal' and 'output' required");
      OutputSignalConfig signal;
      signal.line = Reader::line(s);
      signal.signal = r.string(s["signal"], "signal");
      const std::string source = r.string(s["output"], "output");
      const OutputInfo* known = find_output(source);
      if (known == nullptr) {
        std::string names;
        for (const OutputInfo& o : output_catalog())
          names += (names.empty() ? "" : ", ") + std::string(o.name);
        r.fail(s["output"], "unknown model output '" + source + "' (known: " + names + ")");
      }
      signal.source = known->source;
      if (s["unit"]) signal.unit = r.string(s["unit"], "unit");
      if (s["echo"]) signal.echo_message = r.string(s["echo"], "echo");
      if (signal.source == OutputSource::kEchoCounter && signal.echo_message.empty()) {
        r.fail(s,
               "output echo_counter needs key 'echo': the input message whose counter it echoes");
      }
      if (const YAML::Node range = s["range"]) {
        if (!range.IsSequence() || range.size() != 2)
          r.fail(range, "key 'range': expected [min, max]");
        signal.range_min = r.number(range[0], "range");
        signal.range_max = r.number(range[1], "range");
        if (*signal.range_min > *signal.range_max) r.fail(range, "key 'range': min > max");
      }
      signal.realism = parse_realism(r, s);
      output.signals.push_back(signal);
    }
  }
  return output;
}

void parse_loop(const Reader& r, const YAML::Node& node, LoopSettings& loop) {
  r.require_map(node, "loop");
  r.allow_keys(
      node, {"period_us", "priority", "cpu", "fault_after_consecutive_misses", "max_step_periods"},
      "loop");
  if (node["period_us"]) {
    loop.period_ns = r.integer(node["period_us"], "period_us", 50, 1'000'000) * 1000;
  }
  if (node["priority"])
    loop.priority = static_cast<int>(r.integer(node["priority"], "priority", 0, 99));
  if (node["cpu"]) loop.cpu = static_cast<int>(r.integer(node["cpu"], "cpu", -1, 1023));
  if (node["fault_after_consecutive_misses"]) {
    loop.fault_after_consecutive_misses = static_cast<std::uint32_t>(r.integer(
        node["fault_after_consecutive_misses"], "fault_after_consecutive_misses", 1, 1'000'000));
  }
  if (node["max_step_periods"]) {
    loop.max_step_periods = static_cast<std::uint32_t>(
        r.integer(node["max_step_periods"], "max_step_periods", 1, 1000));
  }
}

void parse_fallback(const Reader& r, const YAML::Node& node, FallbackConfig& fallback) {
  r.require_map(node, "fallback");
  r.allow_keys(node, {"torque_ramp_Nm_per_s", "brake", "brake_apply_Nm"}, "fallback");
  if (node["torque_ramp_Nm_per_s"]) {
    fallback.torque_ramp_Nm_per_s =
        r.positive(node["torque_ramp_Nm_per_s"], "torque_ramp_Nm_per_s");
  }
  if (node["brake"]) {
    const std::string brake = r.string(node["brake"], "brake");
    if (brake == "hold") {
      fallback.brake = BrakeFallback::kHold;
    } else if (brake == "release") {
      fallback.brake = BrakeFallback::kRelease;
    } else if (brake == "apply") {
      fallback.brake = BrakeFallback::kApply;
    } else {
      r.fail(node["brake"], "key 'brake': expected hold, release or apply, found '" + brake + "'");
    }
  }
  if (node["brake_apply_Nm"]) {
    fallback.brake_apply_Nm = r.number(node["brake_apply_Nm"], "brake_apply_Nm");
    if (fallback.brake_apply_Nm < 0.0)
      r.fail(node["brake_apply_Nm"], "key 'brake_apply_Nm': expected >= 0");
  }
}

SimConfig parse_root(const Reader& r, const YAML::Node& root) {
  if (!root.IsMap()) r.fail(root, "expected a mapping at the top level");
  r.allow_keys(root,
               {"dbc", "vehicle", "initial_speed_mps", "road_friction", "loop", "can", "nodes",
                "fallback", "inputs", "outputs"},
               "the top level");
  SimConfig config;
  config.file = r.file();
  const std::filesystem::path base = r.file().parent_path();
  if (!root["dbc"]) r.fail(root, "key 'dbc' missing (path of the DBC file)");
  config.dbc_file = base / r.string(root["dbc"], "dbc");
  if (!root["vehicle"]) r.fail(root, "key 'vehicle' missing (path of the vehicle YAML)");
  config.vehicle_file = base / r.string(root["vehicle"], "vehicle");
  if (root["initial_speed_mps"]) {
    config.initial_speed_mps = r.number(root["initial_speed_mps"], "initial_speed_mps");
  }
  if (root["road_friction"]) {
    config.road_friction = r.number(root["road_friction"], "road_friction");
    if (!(config.road_friction >= 0.0)) {
      r.fail(root["road_friction"], "key 'road_friction': expected >= 0 (1: the tire data as is)");
    }
  }
  if (root["loop"]) parse_loop(r, root["loop"], config.loop);
  if (const YAML::Node can = root["can"]) {
    r.require_map(can, "can");
    r.allow_keys(can, {"interface"}, "can");
    if (can["interface"]) config.interface = r.string(can["interface"], "interface");
  }
  if (const YAML::Node nodes = root["nodes"]) {
    r.require_map(nodes, "nodes");
    r.allow_keys(nodes, {"simulator", "simulated"}, "nodes");
    if (nodes["simulator"]) config.simulator_node = r.string(nodes["simulator"], "simulator");
    if (const YAML::Node simulated = nodes["simulated"]) {
      if (!simulated.IsSequence())
        r.fail(simulated, "key 'simulated': expected a list of node names");
      for (const auto& n : simulated) config.simulated_nodes.push_back(r.string(n, "simulated"));
    }
  }
  if (root["fallback"]) parse_fallback(r, root["fallback"], config.fallback);
  if (const YAML::Node inputs = root["inputs"]) {
    if (!inputs.IsSequence()) r.fail(inputs, "key 'inputs': expected a list");
    for (const auto& node : inputs) config.inputs.push_back(parse_input(r, node));
  }
  if (const YAML::Node outputs = root["outputs"]) {
    if (!outputs.IsSequence()) r.fail(outputs, "key 'outputs': expected a list");
    for (const auto& node : outputs) config.outputs.push_back(parse_output(r, node));
  }
  return config;
}

}  // namespace

SimConfig parse_sim_config(std::string_view yaml_text, const std::filesystem::path& file_name) {
  const Reader reader(file_name);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    throw ConfigError(file_name.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  try {
    return parse_root(reader, root);
  } catch (const YAML::Exception& e) {  // e.g. a key that is not a scalar
    throw ConfigError(file_name.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

SimConfig load_sim_config(const std::filesystem::path& yaml_file) {
  std::ifstream in(yaml_file);
  if (!in) throw ConfigError(yaml_file.string() + ": cannot open the configuration file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_sim_config(text.str(), yaml_file);
}

}  // namespace hil::rt
