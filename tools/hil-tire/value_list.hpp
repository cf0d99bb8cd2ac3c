#pragma once
// Operating-point lists on the command line: "4000", "2000,4000,6000", "-0.3:0.3:61"
// (start:stop:count, both ends included), or a comma list mixing both forms.
#include <string>
#include <vector>

namespace hil::tools {

// Throws std::invalid_argument with a message naming the bad item.
std::vector<double> parse_value_list(const std::string& spec);

}  // namespace hil::tools
