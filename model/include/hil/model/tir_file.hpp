#pragma once
// Reader of MSC ADAMS / MF-Tyre tire property files (.tir) of the PAC2002 / MF-Tyre 5.2
// kind (FITTYP 6). Keys and section names are case-insensitive, `$` and `!` start
// comments, values are numbers or quoted strings after `=`. Values are converted from
// the file's [UNITS] to SI. Sections other than the ones the steady-state model needs
// ([SHAPE], [TIRE_CONDITIONS], ...) are skipped with a note.
//
// A key that is absent takes the MF-Tyre default (see Pac2002Parameters) and is listed
// in `warnings`. A file that cannot be used throws ConfigError naming the file, the line
// and the key ("tire.tir:87: key 'PCX1': expected a number, found '1,6'").
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hil/model/pac2002_parameters.hpp"

namespace hil::model {

struct TirFile {
  Pac2002Parameters parameters;       // SI units, ISO-W axes
  std::vector<std::string> warnings;  // defaults taken, sections skipped, keys ignored
};

TirFile read_tir_file(const std::filesystem::path& tir_file);

// The same for text already in memory; file_name only labels the messages.
TirFile parse_tir_text(std::string_view text, const std::string& file_name);

}  // namespace hil::model
