#pragma once
// What the statement parser collects besides the Database itself: the
// statements that refer to messages and signals (CM_, BA_, VAL_, SIG_VALTYPE_,
// BO_TX_BU_, SG_MUL_VAL_). Real files put them in any order, so they are
// applied and checked only after the whole file has been read.
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "hil/dbc/database.hpp"
#include "scanner.hpp"

namespace hil::dbc::detail {

enum class ObjectKind : std::uint8_t { kDatabase, kNode, kMessage, kSignal, kEnvVar };

struct ObjectRef {
  ObjectKind kind = ObjectKind::kDatabase;
  std::uint32_t message_id = 0;  // DBC id as written (bit 31: extended)
  std::string name;              // node, signal or environment variable
  Position at;
};

enum class AttributeType : std::uint8_t { kInt, kHex, kFloat, kString, kEnum };

struct AttributeDefinition {
  ObjectKind kind = ObjectKind::kDatabase;
  AttributeType type = AttributeType::kString;
  std::vector<std::string> enum_values;
  std::variant<std::monostate, double, std::string> default_value;
};

struct PendingComment {
  ObjectRef object;
  std::string text;
};

struct PendingAttribute {
  ObjectRef object;
  std::string name;
  std::variant<double, std::string> value;
};

struct PendingValues {
  ObjectRef object;  // kSignal
  std::vector<ValueDescription> values;
};

struct PendingValueType {
  ObjectRef object;        // kSignal
  std::uint64_t type = 0;  // 0 integer, 1 float, 2 double
};

struct PendingTransmitters {
  ObjectRef object;  // kMessage
  std::vector<std::string> nodes;
};

struct PendingMuxValues {
  ObjectRef object;  // kSignal
  std::string multiplexor;
  std::vector<MuxRange> ranges;
};

struct ParseState {
  std::string file_name;
  bool strict = false;  // ParseOptions::strict
  // DBC ids of VECTOR__INDEPENDENT_SIG_MSG: statements naming them are dropped silently.
  std::vector<std::uint32_t> independent_ids;
  // Parallel to Database::messages / Message::signals: where each was written.
  std::vector<Position> message_at;
  std::vector<Position> message_length_at;
  std::vector<std::vector<Position>> signal_start_at;
  std::map<std::string, AttributeDefinition, std::less<>> attribute_definitions;
  std::vector<PendingComment> comments;
  std::vector<PendingAttribute> attributes;
  std::vector<PendingValues> values;
  std::vector<PendingValueType> value_types;
  std::vector<PendingTransmitters> transmitters;
  std::vector<PendingMuxValues> mux_values;
};

// Applies the pending statements to db and checks it; throws ParseError.
void resolve_and_check(Database& db, ParseState& state);

}  // namespace hil::dbc::detail
