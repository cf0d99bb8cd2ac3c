// hil-command: sends one command to a running hil-sim over LCM (HIL_COMMAND),
// signed with the shared key when one is given. See --help and docs/lcm.md.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <limits>
#include <string>

#include "hil/hil_command_t.hpp"
#include "hil/monitor/channels.hpp"
#include "hil/monitor/command_auth.hpp"
#include "hil/monitor/command_message.hpp"
#include "hil/rt/clock.hpp"

namespace {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,
  kExitUsage = 2,
  kExitKey = 3,
  kExitLcm = 4,
};

constexpr const char* kDescription =
    "hil-command - send one command to a running hil-sim\n\n"
    "Publishes one hil_command_t on HIL_COMMAND: reset, pause, resume, road friction, or a\n"
    "fault on a message the simulator transmits. hil-sim takes commands only when they are\n"
    "enabled (commands.enabled in hil.yaml or --accept-commands); when it has a key, only\n"
    "commands signed with the same key (--key-file) and carrying a sequence above the last\n"
    "one it took and within commands.max_clock_offset_s (5 s) of its clock.\n\n"
    "The sequence is this host's CLOCK_REALTIME in nanoseconds unless --sequence is given,\n"
    "so the clocks of sender and simulator must agree (NTP/PTP). The tag is the\n"
    "HMAC-SHA256 over the canonical bytes of docs/lcm.md. LCM is a datagram transport:\n"
    "sent is not applied; HIL_STATS (commands_applied, monitor_commands_rejected_*) and\n"
    "hil-sim's final report say what happened.";

constexpr const char* kFooter =
    "EXIT STATUS\n"
    "  0  the command was published\n"
    "  1  internal error\n"
    "  2  invalid command line, or a command hil-sim would reject (e.g. friction < 0)\n"
    "  3  the key file is unreadable, shorter than 32 bytes or open to group or others\n"
    "  4  LCM cannot be created on the URL, or the publish failed\n\n"
    "ENVIRONMENT\n"
    "  HIL_COMMAND_URL, HIL_COMMAND_KEY_FILE: defaults for --lcm-url and --key-file\n\n"
    "EXAMPLES\n"
    "  hil-command --key-file /etc/hil-sim/command.key pause\n"
    "  hil-command --key-file key friction 0.3\n"
    "  hil-command --key-file key reset --speed 20\n"
    "  hil-command --key-file key fault-drop 0x200 --count 5\n"
    "  hil-command --key-file key fault-delay 0x200 --ticks 3\n"
    "  hil-command --key-file key fault-clear\n"
    "  hil-command --lcm-url 'udpm://239.255.76.68:7668?ttl=0' --key-file key resume";

struct Options {
  std::string url{hil::monitor::kDefaultLcmUrl};
  std::string key_file;
  std::int64_t sequence = 0;  // 0: CLOCK_REALTIME now
  double speed_mps = std::numeric_limits<double>::quiet_NaN();
  double yaw_rad = std::numeric_limits<double>::quiet_NaN();
  double friction = 1.0;
  std::int64_t message_id = 0;
  bool extended = false;
  std::int32_t count = 0;
  std::int32_t delay_ticks = 0;
};

// The subcommands, in hil_command_t's order, each filling what its command carries.
struct Subcommand {
  const char* name;
  std::int8_t command;
  const char* help;
};
constexpr Subcommand kSubcommands[] = {
    {"reset", hil::hil_command_t::RESET,
     "Model back to the initial condition (--speed, --yaw; default: the configured ones)"},
    {"pause", hil::hil_command_t::PAUSE, "Freeze the model; frames keep leaving, frozen"},
    {"resume", hil::hil_command_t::RESUME, "Step the model again"},
    {"friction", hil::hil_command_t::SET_ROAD_FRICTION,
     "Road friction scale for every tire (1: the tire data as is)"},
    {"fault-drop", hil::hil_command_t::FAULT_DROP,
     "Withhold the next --count frames of message ID (0: until cleared)"},
    {"fault-delay", hil::hil_command_t::FAULT_DELAY,
     "Send each frame of message ID --ticks periods late (until cleared)"},
    {"fault-hold-counter", hil::hil_command_t::FAULT_HOLD_COUNTER,
     "Freeze the E2E counter of message ID for --count frames (0: until cleared)"},
    {"fault-skip-counter", hil::hil_command_t::FAULT_SKIP_COUNTER,
     "Make the E2E counter of message ID jump by --count once (0: 1)"},
    {"fault-corrupt-checksum", hil::hil_command_t::FAULT_CORRUPT_CHECKSUM,
     "Wrong checksum in the next --count frames of message ID (0: until cleared)"},
    {"fault-clear", hil::hil_command_t::FAULT_CLEAR,
     "End every fault on message ID (no ID or 0: on all messages)"},
};

void add_subcommands(CLI::App& app, Options& o) {
  for (const Subcommand& s : kSubcommands) {
    CLI::App* sub = app.add_subcommand(s.name, s.help);
    if (s.command == hil::hil_command_t::RESET) {
      sub->add_option("--speed", o.speed_mps, "Speed in m/s");
      sub->add_option("--yaw", o.yaw_rad, "Yaw angle in rad");
    } else if (s.command == hil::hil_command_t::SET_ROAD_FRICTION) {
      sub->add_option("SCALE", o.friction, "Friction scale, >= 0")->required();
    } else if (s.command >= hil::hil_command_t::FAULT_DROP) {
      CLI::Option* id = sub->add_option("ID", o.message_id,
                                        "CAN identifier of a message hil-sim sends (0x200 or 512)");
      if (s.command != hil::hil_command_t::FAULT_CLEAR) id->required();
      sub->add_flag("--extended", o.extended, "ID is a 29-bit identifier");
      if (s.command == hil::hil_command_t::FAULT_DELAY) {
        sub->add_option("--ticks", o.delay_ticks, "Delay in loop periods, > 0")->required();
      } else if (s.command != hil::hil_command_t::FAULT_CLEAR) {
        sub->add_option("--count", o.count, "Number of frames (see above)");
      }
    }
  }
  app.require_subcommand(1);
}

hil::hil_command_t make_message(std::int8_t command, const Options& o) {
  hil::hil_command_t message{};
  message.sequence = o.sequence != 0 ? o.sequence : hil::rt::MonotonicClock().wall_ns();
  message.command = command;
  message.value = command == hil::hil_command_t::RESET               ? o.speed_mps
                  : command == hil::hil_command_t::SET_ROAD_FRICTION ? o.friction
                                                                     : 0.0;
  message.yaw_rad = command == hil::hil_command_t::RESET ? o.yaw_rad : 0.0;
  message.message_id = static_cast<std::int32_t>(
      std::clamp<std::int64_t>(o.message_id, -1, std::numeric_limits<std::int32_t>::max()));
  message.extended = o.extended ? 1 : 0;
  message.count = o.count;
  message.delay_ticks = o.delay_ticks;
  message.tag_length = 0;
  return message;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "hil-command"};
  app.footer(kFooter);
  Options o;
  app.add_option("-l,--lcm-url", o.url,
                 "LCM URL hil-sim takes commands on (its commands.url, else its --lcm-url)")
      ->envname("HIL_COMMAND_URL")
      ->capture_default_str();
  app.add_option("-k,--key-file", o.key_file,
                 "Shared key to sign with (hil-sim's commands.key_file); without it the "
                 "command goes unsigned")
      ->envname("HIL_COMMAND_KEY_FILE");
  app.add_option("--sequence", o.sequence,
                 "Sequence number (default: CLOCK_REALTIME in ns; must exceed the last one "
                 "hil-sim took)")
      ->check(CLI::PositiveNumber);
  add_subcommands(app, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  try {
    const CLI::App* chosen = app.get_subcommands().front();
    std::int8_t command = 0;
    for (const Subcommand& s : kSubcommands) {
      if (chosen->get_name() == s.name) command = s.command;
    }
    hil::hil_command_t message = make_message(command, o);
    // The simulator's own validation, so that a command it would refuse is not sent.
    const hil::monitor::CommandDecodeResult valid = hil::monitor::to_command(message);
    if (!valid.command) {
      std::cerr << "hil-command: " << valid.error << "\n";
      return kExitUsage;
    }
    if (!o.key_file.empty()) {
      try {
        hil::monitor::sign_command(hil::monitor::load_command_key(o.key_file), message);
      } catch (const std::exception& e) {
        std::cerr << "hil-command: " << e.what() << "\n";
        return kExitKey;
      }
    }
    lcm::LCM lcm(o.url);
    if (!lcm.good()) {
      std::cerr << "hil-command: cannot create LCM on '" << o.url
                << "' (no multicast route? see docs/lcm.md)\n";
      return kExitLcm;
    }
    if (lcm.publish(std::string(hil::monitor::kCommandChannel), &message) != 0) {
      std::cerr << "hil-command: publishing on '" << o.url << "' failed\n";
      return kExitLcm;
    }
    std::cout << "hil-command: sent " << chosen->get_name() << " (sequence " << message.sequence
              << ", " << (message.tag_length > 0 ? "signed" : "unsigned") << ") on " << o.url
              << "\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "hil-command: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
