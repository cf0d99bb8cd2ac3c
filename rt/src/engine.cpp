#include "hil/rt/engine.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "signal_plan.hpp"

namespace hil::rt {
namespace {

constexpr std::size_t kReceiveBatch = 64;
constexpr std::size_t kMaxFramesPerTick = 1024;  // bounds the tick's work under a flood
constexpr std::size_t kMaxCommandsPerTick = 16;

double move_toward_zero(double value, double step) {
  if (value > step) return value - step;
  if (value < -step) return value + step;
  return 0.0;
}

}  // namespace

struct Engine::State {
  State(const SimConfig& c, const dbc::Database& db, model::VehicleModel& m, can::Bus& b,
        Handoff& h)
      : config(c), plan(compile_signal_plan(c, db)), model(m), bus(b), handoff(h) {
    snapshot.input_count = static_cast<std::uint32_t>(plan.rx.size());
    snapshot.input_age_ns.fill(-1);
    snapshot.rx.inputs_timed_out =
        plan.rx.empty() ? 0U : static_cast<std::uint32_t>((std::uint64_t{1} << plan.rx.size()) - 1);
  }

  void apply_commands(TickResult& result);
  void apply_fault(const Command& command);
  void receive();
  void accept_frame(const can::Frame& frame);
  void update_inputs(double dt_s);
  void step_model(const TickContext& context);
  void sample_outputs(const TickContext& context, const LoopStats& stats);
  double output_value(const TxSignal& signal, const TickContext& context,
                      const LoopStats& stats) const;
  void transmit(const TickContext& context);
  void send(const can::Frame& frame, std::int64_t wall_ns);
  void publish(const TickContext& context);

  const SimConfig& config;
  SignalPlan plan;
  model::VehicleModel& model;
  can::Bus& bus;
  Handoff& handoff;

  std::array<can::Frame, kReceiveBatch> rx_buffer{};
  model::VehicleInputs received{};   // latest decoded values (SI)
  model::VehicleInputs commanded{};  // after timeout fallback
  std::uint32_t steer_mode = 0;
  bool paused = false;
  std::int64_t now_ns = 0;  // simulated time of this tick (deadline index * period)
  std::int64_t latency_window_max_ns = 0;
  Snapshot snapshot{};
};

void Engine::State::apply_commands(TickResult& result) {
  Command command;
  for (std::size_t n = 0; n < kMaxCommandsPerTick && handoff.commands.pop(command); ++n) {
    switch (command.type) {
      case CommandType::kReset: {
        model::InitialCondition initial;
        initial.speed_mps = std::isfinite(command.value) ? command.value : config.initial_speed_mps;
        initial.yaw_rad = std::isfinite(command.yaw_rad) ? command.yaw_rad : 0.0;
        model.reset(initial);
        commanded = model::VehicleInputs{};
        result.clear_fault = true;
        ++snapshot.commands_applied;
        break;
      }
      case CommandType::kPause:
        paused = true;
        ++snapshot.commands_applied;
        break;
      case CommandType::kResume:
        paused = false;
        ++snapshot.commands_applied;
        break;
      case CommandType::kSetRoadFriction:
        if (std::isfinite(command.value) && command.value >= 0.0) {
          model.set_road_friction(command.value);
          ++snapshot.commands_applied;
        } else {
          ++snapshot.commands_rejected;
        }
        break;
      default:
        apply_fault(command);
        break;
    }
  }
}

void Engine::State::apply_fault(const Command& command) {
  bool matched = false;
  for (TxMessage& tx : plan.tx) {
    const bool all = command.type == CommandType::kFaultClear && command.message_id == 0;
    if (!all && (tx.message->id != command.message_id || tx.message->extended != command.extended))
      continue;
    TxFaults& f = tx.faults;
    switch (command.type) {
      case CommandType::kFaultDrop:
        f.drop = command.count;
        f.drop_forever = command.count == 0;
        break;
      case CommandType::kFaultDelay:
        f.delay_ns = static_cast<std::int64_t>(command.delay_ticks) * config.loop.period_ns;
        break;
      case CommandType::kFaultHoldCounter:
        if (!tx.has_counter) continue;
        f.hold = command.count;
        f.hold_forever = command.count == 0;
        break;
      case CommandType::kFaultSkipCounter:
        if (!tx.has_counter) continue;
        tx.e2e->skip_counter(command.count == 0 ? 1 : command.count);
        break;
      case CommandType::kFaultCorruptChecksum:
        if (!tx.has_checksum) continue;
        f.corrupt = command.count;
        f.corrupt_forever = command.count == 0;
        break;
      case CommandType::kFaultClear:
        f.drop = f.hold = f.corrupt = 0;
        f.drop_forever = f.hold_forever = f.corrupt_forever = false;
        f.delay_ns = 0;  // frames already held still leave at their due time
        break;
      default:
        continue;
    }
    matched = true;
  }
  if (matched) {
    ++snapshot.commands_applied;
  } else {
    ++snapshot.commands_rejected;
  }
}

void Engine::State::receive() {
  const bool mirror = handoff.frames.enabled();
  std::size_t budget = kMaxFramesPerTick;
  while (budget > 0) {
    const std::size_t wanted = std::min(budget, rx_buffer.size());
    const std::size_t got = bus.receive(std::span<can::Frame>(rx_buffer.data(), wanted));
    for (std::size_t i = 0; i < got; ++i) {
      ++snapshot.rx.frames_in;
      if (mirror) {
        handoff.frames.push(
            FrameRecord{FrameDirection::kReceived, rx_buffer[i].timestamp_ns, rx_buffer[i]});
      }
      accept_frame(rx_buffer[i]);
    }
    budget -= got;
    if (got < wanted) break;
  }
}

void Engine::State::accept_frame(const can::Frame& frame) {
  RxStats& stats = snapshot.rx;
  const std::int16_t index = plan.lookup(frame.id, frame.extended);
  if (index == kUnknownId) {
    ++stats.unknown_id;
    return;
  }
  if (index == kNotAnInput || frame.rtr) {
    ++stats.ignored;
    return;
  }
  RxMessage& rx = plan.rx[static_cast<std::size_t>(index)];
  if (frame.len != rx.message->length || frame.fd != rx.message->fd) {
    ++stats.wrong_length;
    return;
  }
  const std::span<const std::uint8_t> payload(frame.data.data(), frame.len);
  if (rx.e2e) {
    const dbc::E2eStatus status = rx.e2e->check(payload);
    switch (status) {
      case dbc::E2eStatus::kOk:
      case dbc::E2eStatus::kFirstFrame:
        break;
      case dbc::E2eStatus::kWrongLength:
        ++stats.wrong_length;
        return;
      case dbc::E2eStatus::kChecksumError:
        ++stats.checksum_errors;
        return;
      case dbc::E2eStatus::kCounterRepeated:
      case dbc::E2eStatus::kCounterJump:
        ++stats.counter_errors;
        return;
      case dbc::E2eStatus::kSyncing:
        ++stats.sync_held;
        return;
    }
  }
  rx.codec->decode(payload, rx.phys, rx.valid);
  for (const RxSignal& s : rx.signals) {
    const double value = rx.phys[s.index];
    if (rx.valid[s.index] == 0) {
      ++stats.wrong_length;
      return;
    }
    if (!std::isfinite(value)) {
      ++stats.non_finite;
      return;
    }
    if (s.range_checked && (value < s.minimum || value > s.maximum)) {
      ++stats.out_of_range;
      return;
    }
  }
  for (const RxSignal& s : rx.signals) {
    const double si = rx.phys[s.index] * s.to_si;
    switch (s.target) {
      case InputTarget::kSteerFL:
        received.steer_angle_rad[0] = si;
        break;
      case InputTarget::kSteerFR:
        received.steer_angle_rad[1] = si;
        break;
      case InputTarget::kSteerRL:
        received.steer_angle_rad[2] = si;
        break;
      case InputTarget::kSteerRR:
        received.steer_angle_rad[3] = si;
        break;
      case InputTarget::kSteerFront:
        received.steer_angle_rad[0] = received.steer_angle_rad[1] = si;
        break;
      case InputTarget::kSteerRear:
        received.steer_angle_rad[2] = received.steer_angle_rad[3] = si;
        break;
      case InputTarget::kSteerMode:
        steer_mode = static_cast<std::uint32_t>(std::lround(si));
        break;
      case InputTarget::kDriveFL:
        received.drive_torque_Nm[0] = si;
        break;
      case InputTarget::kDriveFR:
        received.drive_torque_Nm[1] = si;
        break;
      case InputTarget::kDriveRL:
        received.drive_torque_Nm[2] = si;
        break;
      case InputTarget::kDriveRR:
        received.drive_torque_Nm[3] = si;
        break;
      case InputTarget::kBrakeFL:
        received.brake_torque_Nm[0] = si;
        break;
      case InputTarget::kBrakeFR:
        received.brake_torque_Nm[1] = si;
        break;
      case InputTarget::kBrakeRL:
        received.brake_torque_Nm[2] = si;
        break;
      case InputTarget::kBrakeRR:
        received.brake_torque_Nm[3] = si;
        break;
    }
  }
  if (rx.counter_index) rx.last_counter = rx.codec->decode_raw(payload, *rx.counter_index);
  rx.last_valid_ns = now_ns;
  rx.ever_valid = true;
  rx.timed_out = false;
}

void Engine::State::update_inputs(double dt_s) {
  std::uint32_t mask = 0;
  for (std::size_t i = 0; i < plan.rx.size(); ++i) {
    RxMessage& rx = plan.rx[i];
    if (!rx.timed_out && now_ns - rx.last_valid_ns > rx.timeout_ns) {
      rx.timed_out = true;
      ++snapshot.rx.timeouts;
      if (rx.e2e) rx.e2e->resynchronise();
    }
    if (rx.timed_out) mask |= 1U << i;
    snapshot.input_age_ns[i] = rx.ever_valid ? now_ns - rx.last_valid_ns : -1;
  }
  snapshot.rx.inputs_timed_out = mask;

  auto live = [&](std::int16_t owner) {
    return owner >= 0 && !plan.rx[static_cast<std::size_t>(owner)].timed_out;
  };
  const ChannelOwners& o = plan.owners;
  const FallbackConfig& fallback = config.fallback;
  // Steering mode 2 (hold) and a timed-out mode message both hold the angles.
  const bool mode_live = o.steer_mode < 0 || live(o.steer_mode);
  const std::uint32_t mode = o.steer_mode < 0 ? 1U : steer_mode;
  for (std::size_t w = 0; w < model::kWheelCount; ++w) {
    if (o.steer[w] >= 0 && live(o.steer[w]) && mode_live && mode != 2U) {
      const bool rear = w >= model::kRearLeft;
      commanded.steer_angle_rad[w] =
          (rear && mode == 0U && o.steer_mode >= 0) ? 0.0 : received.steer_angle_rad[w];
    }  // otherwise: hold
    if (live(o.drive[w])) {
      commanded.drive_torque_Nm[w] = received.drive_torque_Nm[w];
    } else {
      commanded.drive_torque_Nm[w] =
          move_toward_zero(commanded.drive_torque_Nm[w], fallback.torque_ramp_Nm_per_s * dt_s);
    }
    if (live(o.brake[w])) {
      commanded.brake_torque_Nm[w] = received.brake_torque_Nm[w];
    } else if (o.brake[w] >= 0) {
      switch (fallback.brake) {
        case BrakeFallback::kHold:
          break;
        case BrakeFallback::kRelease:
          commanded.brake_torque_Nm[w] = 0.0;
          break;
        case BrakeFallback::kApply:
          commanded.brake_torque_Nm[w] = fallback.brake_apply_Nm;
          break;
      }
    }
  }
}

void Engine::State::step_model(const TickContext& context) {
  if (paused) return;
  const std::uint32_t chunk = config.loop.max_step_periods;
  std::uint32_t remaining = context.periods;
  while (remaining > 0) {
    const std::uint32_t n = std::min(remaining, chunk);
    const double dt_s = static_cast<double>(n) * static_cast<double>(context.period_ns) * 1e-9;
    if (model.step(commanded, dt_s) != model::StepStatus::kOk) ++snapshot.model_rejected_steps;
    remaining -= n;
  }
}

double Engine::State::output_value(const TxSignal& signal, const TickContext& context,
                                   const LoopStats& stats) const {
  const model::VehicleOutputs& out = model.outputs();
  switch (signal.source) {
    case OutputSource::kWheelSpeedFL:
      return out.wheel[0].speed_mps;
    case OutputSource::kWheelSpeedFR:
      return out.wheel[1].speed_mps;
    case OutputSource::kWheelSpeedRL:
      return out.wheel[2].speed_mps;
    case OutputSource::kWheelSpeedRR:
      return out.wheel[3].speed_mps;
    case OutputSource::kWheelOmegaFL:
      return out.wheel[0].omega_radps;
    case OutputSource::kWheelOmegaFR:
      return out.wheel[1].omega_radps;
    case OutputSource::kWheelOmegaRL:
      return out.wheel[2].omega_radps;
    case OutputSource::kWheelOmegaRR:
      return out.wheel[3].omega_radps;
    case OutputSource::kAccelX:
      return out.imu_specific_force_mps2.x();
    case OutputSource::kAccelY:
      return out.imu_specific_force_mps2.y();
    case OutputSource::kAccelZ:
      return out.imu_specific_force_mps2.z();
    case OutputSource::kRollRate:
      return out.angular_rate_body_radps.x();
    case OutputSource::kPitchRate:
      return out.angular_rate_body_radps.y();
    case OutputSource::kYawRate:
      return out.angular_rate_body_radps.z();
    case OutputSource::kVehicleSpeed:
      return out.speed_over_ground_mps;
    case OutputSource::kVelocityX:
      return out.velocity_body_mps.x();
    case OutputSource::kVelocityY:
      return out.velocity_body_mps.y();
    case OutputSource::kRoll:
      return out.euler_rad.x();
    case OutputSource::kPitch:
      return out.euler_rad.y();
    case OutputSource::kYaw:
      return std::remainder(out.euler_rad.z(), 2.0 * std::numbers::pi);
    case OutputSource::kSimState:
      return static_cast<double>(snapshot.sim_state);
    case OutputSource::kEchoCounter:
      return static_cast<double>(plan.rx[signal.echo_rx].last_counter);
    case OutputSource::kTickCounter:
      return static_cast<double>(context.tick);
    case OutputSource::kDeadlineMisses:
      return static_cast<double>(stats.missed_ticks);
    case OutputSource::kRxRejected:
      return static_cast<double>(snapshot.rx.rejected());
    case OutputSource::kLoopLatencyMax:
      return static_cast<double>(latency_window_max_ns) * 1e-9;
    case OutputSource::kInputsTimedOut:
      return static_cast<double>(snapshot.rx.inputs_timed_out);
  }
  return 0.0;
}

void Engine::State::sample_outputs(const TickContext& context, const LoopStats& stats) {
  // Every tick, so that a delay in ticks is one whatever the message's cycle.
  for (TxMessage& tx : plan.tx) {
    for (TxSignal& s : tx.signals) {
      if (s.delay.delay() > 0) s.delayed_value = s.delay.push(output_value(s, context, stats));
    }
  }
}

void Engine::State::send(const can::Frame& frame, std::int64_t wall_ns) {
  const can::SendResult result = bus.send(frame);
  if (result == can::SendResult::kSent || result == can::SendResult::kQueuedForRetry) {
    ++snapshot.rx.frames_out;
    if (handoff.frames.enabled())
      handoff.frames.push(FrameRecord{FrameDirection::kSent, wall_ns, frame});
  } else {
    ++snapshot.rx.send_failed;
  }
}

void Engine::State::transmit(const TickContext& context) {
  for (TxMessage& tx : plan.tx) {
    DelayedFrames& held = tx.faults.delayed;
    while (held.count > 0 && held.due_ns[held.head] <= now_ns) {
      send(held.frames[held.head], context.wall_ns);
      held.head = (held.head + 1) % kDelayedFrameCapacity;
      --held.count;
    }
    if (now_ns < tx.next_due_ns) continue;
    // One frame per due message and tick; deadlines skipped by a miss are not made up.
    tx.next_due_ns += tx.cycle_ns;
    if (tx.next_due_ns <= now_ns)
      tx.next_due_ns += ((now_ns - tx.next_due_ns) / tx.cycle_ns + 1) * tx.cycle_ns;

    for (TxSignal& s : tx.signals) {
      double value =
          s.delay.delay() > 0 ? s.delayed_value : output_value(s, context, snapshot.loop);
      value *= s.from_si;
      if (s.encoding == Encoding::kWrap) {
        value = static_cast<double>(static_cast<std::uint64_t>(std::max(value, 0.0)) % s.modulus);
      } else if (s.realism.bias != 0.0 || s.realism.noise_std != 0.0) {
        value += s.realism.bias +
                 (s.realism.noise_std > 0.0 ? s.noise.sample(s.realism.noise_std) : 0.0);
      }
      tx.phys[s.index] = value;
    }
    can::Frame frame;
    frame.id = tx.message->id;
    frame.extended = tx.message->extended;
    frame.fd = tx.message->fd;
    frame.len = static_cast<std::uint8_t>(tx.message->length);
    const std::span<std::uint8_t> payload(frame.data.data(), frame.len);
    const dbc::EncodeResult encoded = tx.codec->encode(tx.phys, payload, tx.saturated);
    std::size_t diagnostics_clamped = 0;
    for (const TxSignal& s : tx.signals) {
      if (s.kind == OutputKind::kDiagnostic && tx.saturated[s.index] != 0) ++diagnostics_clamped;
    }
    snapshot.rx.saturated_out += encoded.saturated - diagnostics_clamped;
    snapshot.rx.saturated_diagnostics += diagnostics_clamped;
    if (tx.carries_latency_max) latency_window_max_ns = 0;

    TxFaults& f = tx.faults;
    if (tx.e2e) {
      const bool hold = f.hold_forever || f.hold > 0;
      tx.e2e->hold_counter(hold);
      if (f.hold > 0) --f.hold;
      if (f.corrupt_forever || f.corrupt > 0) {
        tx.e2e->corrupt_next_checksum();
        if (f.corrupt > 0) --f.corrupt;
      }
      tx.e2e->protect(payload);
    }
    frame.timestamp_ns = context.wall_ns;
    if (f.drop_forever || f.drop > 0) {
      if (f.drop > 0) --f.drop;
      ++snapshot.rx.fault_dropped;
      continue;
    }
    if (f.delay_ns > 0) {
      if (held.count == kDelayedFrameCapacity) {
        ++snapshot.rx.fault_dropped;
        continue;
      }
      const std::size_t slot = (held.head + held.count) % kDelayedFrameCapacity;
      held.frames[slot] = frame;
      held.due_ns[slot] = now_ns + f.delay_ns;
      ++held.count;
      continue;
    }
    send(frame, context.wall_ns);
  }
}

void Engine::State::publish(const TickContext& context) {
  snapshot.tick = context.tick;
  snapshot.monotonic_ns = context.deadline_ns;
  snapshot.wall_time_ns = context.wall_ns;
  snapshot.received = received;
  snapshot.commanded = commanded;
  snapshot.outputs = model.outputs();
  snapshot.bus_state = bus.state();
  snapshot.bus = bus.counters();
  snapshot.paused = paused;
  snapshot.model_rejected_steps = model.rejected_steps();
  snapshot.frames_mirror_dropped = handoff.frames.dropped();
  handoff.snapshots.write_slot() = snapshot;
  handoff.snapshots.publish();
}

Engine::Engine(const SimConfig& config, const dbc::Database& database, model::VehicleModel& model,
               can::Bus& bus, Handoff& handoff)
    : state_(std::make_unique<State>(config, database, model, bus, handoff)) {}

Engine::~Engine() = default;

const Snapshot& Engine::snapshot() const { return state_->snapshot; }

TickResult Engine::on_tick(const TickContext& context, const LoopStats& stats) {
  State& s = *state_;
  TickResult result;
  s.now_ns = static_cast<std::int64_t>(context.tick) * context.period_ns;
  s.snapshot.loop = stats;
  s.latency_window_max_ns = std::max(s.latency_window_max_ns, stats.latency_last_ns);
  s.apply_commands(result);
  if (result.clear_fault) {
    s.snapshot.loop.fault = false;
    s.snapshot.loop.consecutive_misses = 0;
  }
  s.bus.poll();
  s.receive();
  const double dt_s =
      static_cast<double>(context.periods) * static_cast<double>(context.period_ns) * 1e-9;
  s.update_inputs(dt_s);
  s.step_model(context);
  if (!s.paused) s.snapshot.sim_time_s += dt_s;
  if (s.snapshot.loop.fault) {
    s.snapshot.sim_state = SimState::kFault;
  } else if (s.paused) {
    s.snapshot.sim_state = SimState::kPaused;
  } else if (s.snapshot.rx.inputs_timed_out != 0) {
    s.snapshot.sim_state = SimState::kEcuTimeout;
  } else {
    s.snapshot.sim_state = SimState::kRunning;
  }
  s.sample_outputs(context, s.snapshot.loop);
  s.transmit(context);
  s.publish(context);
  return result;
}

void validate_sim_config(const SimConfig& config, const dbc::Database& database) {
  (void)compile_signal_plan(config, database);
}

can::BusOptions required_bus_options(const SimConfig& config, const dbc::Database& database) {
  const SignalPlan plan = compile_signal_plan(config, database);
  can::BusOptions options;
  for (const RxMessage& rx : plan.rx) {
    options.receive_ids.push_back({rx.message->id, rx.message->extended});
    options.fd = options.fd || rx.message->fd;
  }
  for (const TxMessage& tx : plan.tx) options.fd = options.fd || tx.message->fd;
  return options;
}

}  // namespace hil::rt
