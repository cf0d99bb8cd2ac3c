// hil-dbc: inspect a DBC file, decode candump logs with it, encode frames for cansend.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "commands.hpp"

namespace {

constexpr const char* kDescription =
    R"HELP(hil-dbc - inspect DBC files, decode candump logs, encode frames

The DBC file is parsed with the same parser and codec that hil-sim uses on its
real-time path, so what hil-dbc shows is what the simulator will send and read.
)HELP";

constexpr const char* kFooter = R"HELP(
COMMANDS
  dump FILE.dbc
      Every message (id in hex, length, extended / CAN FD, transmitter, cycle time)
      with its signals (start bit|length as in the DBC, byte order, type, factor,
      offset, [min, max], unit, multiplexing, value table) and a map of the frame
      (one row per byte, bits 7..0, a letter per signal, '#' where multiplexed
      signals share a bit). Warnings about tolerated sloppiness come last, one
      per line as "warning: FILE:LINE:COLUMN: text".
      --warnings prints only the warnings, nothing else.

  decode FILE.dbc [LOG]
      Reads a candump log from LOG or standard input and prints one line per
      frame:  (timestamp) interface ID Message Signal=value unit (value name) ...
      Signals of factor 1 and offset 0 print as exact integers (also 64-bit ones).
      Accepted lines: candump -L  "(1436509052.249713) vcan0 123#DEADBEEF",
      CAN FD "123##1<data>"; the default candump screen format
      "vcan0  123   [4]  DE AD BE EF" (also with a leading "(timestamp)");
      and bare cansend strings "123#DEADBEEF". 8-digit ids are extended.
      Frames of unknown ids print "unknown id"; a frame shorter than its
      message decodes the signals wholly inside it and says how many are missing;
      signals not selected by their multiplexor are left out.
      --raw prints raw values only (signed signals sign-extended, IEEE signals as
      numbers), one frame per line "ID Message Signal=raw ...", for scripts.

  encode FILE.dbc MESSAGE SIGNAL=VALUE ...
      MESSAGE is a message name or id (decimal or 0x hex). VALUE is a physical
      value or a value-table name (Gear=Drive). Unassigned signals take their
      GenSigStartValue, else 0. Values outside [min, max] or the raw range are
      saturated (with a warning on stderr), rounded half to even. An integer VALUE
      of a signal with factor 1 and offset 0 is encoded exactly, not through a
      double (56- and 64-bit counters, ids, serial numbers). Prints a frame
      for cansend: "123#DEADBEEF", extended "18FEF1FE#...", CAN FD "123##1...".

OPTIONS OF EVERY COMMAND
  --strict
      Signals sharing bits (aliases, a raw and a scaled view of the same bits)
      and signals reaching past their frame are errors (exit status 1). Without
      it they are warnings: overlapping signals all decode; a signal past its
      frame is never decoded ("missing") nor encoded. decode and encode print
      the DBC file's warnings on stderr.

EXAMPLES
  hil-dbc dump /etc/hil-sim/hil.dbc
  hil-dbc dump --warnings --strict vendor.dbc
  candump -L vcan0 | hil-dbc decode /etc/hil-sim/hil.dbc
  cansend vcan0 $(hil-dbc encode hil.dbc ECU_TorqueCmd TorqueCmd_FL=100 TorqueCmd_FR=100)

EXIT STATUS
  0 success; 1 the DBC (or log) file cannot be read or parsed, with
  "file:line:column: expected X, found Y" on stderr; 2 bad arguments (unknown
  message, signal or value); 3 decode met lines that are not CAN frames (each is
  reported on stderr with its line number; all other lines are decoded).
)HELP";

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "hil-dbc"};
  app.footer(kFooter);
  app.require_subcommand(1);

  std::string dbc_path;
  std::string log_path;
  std::string message;
  std::vector<std::string> assignments;
  hil::dbc_tool::DecodeOptions decode_options;
  hil::dbc::ParseOptions parse_options;
  bool warnings_only = false;
  int fd_flags = 1;
  const auto add_strict = [&](CLI::App* command) {
    command->add_flag("--strict", parse_options.strict,
                      "Overlapping signals and signals past their frame are errors");
  };

  auto* dump = app.add_subcommand("dump", "Print messages, signals and frame layout");
  dump->add_option("FILE", dbc_path, "DBC file")->required()->check(CLI::ExistingFile);
  dump->add_flag("--warnings", warnings_only, "Print only the warnings");
  add_strict(dump);

  auto* decode = app.add_subcommand("decode", "Decode a candump log (file or stdin)");
  decode->add_option("FILE", dbc_path, "DBC file")->required()->check(CLI::ExistingFile);
  decode->add_option("LOG", log_path, "candump log; standard input if absent or '-'");
  decode->add_flag("--raw", decode_options.raw, "Raw values only, machine-readable");
  add_strict(decode);

  auto* encode = app.add_subcommand("encode", "Encode one frame for cansend");
  encode->add_option("FILE", dbc_path, "DBC file")->required()->check(CLI::ExistingFile);
  encode->add_option("MESSAGE", message, "Message name or id")->required();
  encode->add_option("SIGNAL=VALUE", assignments, "Physical value or value name per signal");
  encode->add_option("--fd-flags", fd_flags, "CAN FD flags digit after '##' (1: bit-rate switch)")
      ->check(CLI::Range(0, 15));
  add_strict(encode);

  CLI11_PARSE(app, argc, argv);

  hil::dbc::Database db;
  try {
    db = hil::dbc::parse_file(dbc_path, parse_options);
  } catch (const hil::dbc::ParseError& e) {
    std::cerr << e.what() << "\n";
    return hil::dbc_tool::kExitDbcError;
  }
  if (*dump) {
    if (warnings_only) return hil::dbc_tool::print_warnings(db, std::cout);
    return hil::dbc_tool::dump(db, std::cout);
  }
  hil::dbc_tool::print_warnings(db, std::cerr);
  if (*encode) {
    return hil::dbc_tool::encode(db, message, assignments, fd_flags, std::cout, std::cerr);
  }
  std::ios::sync_with_stdio(false);
  if (log_path.empty() || log_path == "-") {
    return hil::dbc_tool::decode(db, std::cin, std::cout, std::cerr, decode_options);
  }
  std::ifstream log(log_path);
  if (!log) {
    std::cerr << "hil-dbc: cannot open " << log_path << "\n";
    return hil::dbc_tool::kExitDbcError;
  }
  return hil::dbc_tool::decode(db, log, std::cout, std::cerr, decode_options);
}
