#pragma once
// The three jobs of hil-dbc; each returns the process exit status.
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "hil/dbc/database.hpp"

namespace hil::dbc_tool {

inline constexpr int kExitOk = 0;
inline constexpr int kExitDbcError = 1;  // DBC or log file cannot be read or parsed
inline constexpr int kExitUsage = 2;     // bad arguments (unknown message, signal, value)
inline constexpr int kExitBadLines = 3;  // decode: some log lines were not frames

int dump(const dbc::Database& db, std::ostream& out);
// "warning: file:line:column: text", one per line.
int print_warnings(const dbc::Database& db, std::ostream& out);

struct DecodeOptions {
  bool raw = false;  // machine-readable: raw values only
};
int decode(const dbc::Database& db, std::istream& in, std::ostream& out, std::ostream& err,
           const DecodeOptions& options);

int encode(const dbc::Database& db, const std::string& message,
           const std::vector<std::string>& assignments, int fd_flags, std::ostream& out,
           std::ostream& err);

// "%.10g" without trailing noise, for physical values.
std::string format_number(double value);

}  // namespace hil::dbc_tool
