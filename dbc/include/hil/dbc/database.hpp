#pragma once
// A parsed DBC file: nodes, messages, signals, value tables, attributes.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hil::dbc {

enum class ByteOrder : std::uint8_t { kIntel, kMotorola };  // @1, @0
enum class ValueType : std::uint8_t { kUnsigned, kSigned, kFloat32, kFloat64 };

struct ValueDescription {
  std::int64_t raw = 0;
  std::string text;
};

using AttributeValue = std::variant<std::int64_t, double, std::string>;
using Attributes = std::map<std::string, AttributeValue, std::less<>>;

// Multiplexing. A plain signal has kind kNone. A multiplexed signal (mN) is
// present when its multiplexor has one of the listed values; SG_MUL_VAL_ ranges
// and cascaded multiplexors (mNM) are expressed by `multiplexor` and `ranges`.
struct MuxRange {
  std::uint64_t low = 0;
  std::uint64_t high = 0;
};
struct Multiplexing {
  bool is_multiplexor = false;   // M, or mNM for a cascaded one
  bool is_multiplexed = false;   // mN
  std::string multiplexor;       // name of the switch this signal depends on
  std::vector<MuxRange> ranges;  // switch values selecting this signal
};

struct Signal {
  std::string name;
  std::uint32_t start_bit =
      0;                     // as written in the DBC (Motorola: MSB position in sawtooth numbering)
  std::uint32_t length = 0;  // bits
  ByteOrder byte_order = ByteOrder::kIntel;
  ValueType value_type = ValueType::kUnsigned;
  double factor = 1.0;
  double offset = 0.0;
  double minimum = 0.0;
  double maximum = 0.0;
  std::string unit;
  std::vector<std::string> receivers;
  Multiplexing mux;
  std::vector<ValueDescription> values;  // VAL_
  std::string comment;
  Attributes attributes;                  // BA_ ... SG_
  std::optional<double> start_value_raw;  // GenSigStartValue (raw)
  int line = 0;                           // where it was declared, for messages to the user

  // VAL_ text of a raw value (sign-extended for signed signals), empty if none.
  std::string_view value_text(std::int64_t raw) const;
};

struct Message {
  std::uint32_t id = 0;   // without the extended flag
  bool extended = false;  // bit 31 of the DBC id
  std::string name;
  std::uint32_t length = 0;  // bytes, 0..64
  bool fd = false;           // VFrameFormat is one of the CAN FD formats
  std::string transmitter;
  std::vector<std::string> extra_transmitters;  // BO_TX_BU_
  std::vector<Signal> signals;
  std::optional<std::uint32_t> cycle_time_ms;  // GenMsgCycleTime
  std::string comment;
  Attributes attributes;
  int line = 0;

  const Signal* find_signal(std::string_view signal_name) const;
};

struct Database {
  std::string version;
  std::string comment;  // CM_ "..." without an object
  std::vector<std::string> nodes;
  std::vector<Message> messages;
  std::map<std::string, std::vector<ValueDescription>, std::less<>> value_tables;
  Attributes database_attributes;
  // Tolerated sloppiness and skipped sections, each "file:line:column: text".
  std::vector<std::string> warnings;

  const Message* find(std::uint32_t id, bool extended) const;
  const Message* find(std::string_view message_name) const;
};

// Resource limits: a file beyond them fails with a ParseError instead of
// exhausting memory. No real DBC file comes close.
inline constexpr std::size_t kMaxFileBytes = 256u << 20;
inline constexpr std::size_t kMaxMessages = 1u << 16;
inline constexpr std::size_t kMaxSignals = 1u << 18;  // over all messages

// what() reads "file:line:column: expected X, found Y".
class ParseError : public std::runtime_error {
 public:
  ParseError(std::string file, int line, int column, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  std::string file_;
  int line_;
  int column_;
};

struct ParseOptions {
  // Signals sharing a bit while they can be present together, and signals
  // reaching past their frame, are errors; by default they are warnings (both
  // overlapping signals decode; a signal past the frame is always absent).
  bool strict = false;
};

Database parse_file(const std::filesystem::path& path, const ParseOptions& options = {});
Database parse_string(std::string_view text, std::string_view file_name = "<string>",
                      const ParseOptions& options = {});

}  // namespace hil::dbc
