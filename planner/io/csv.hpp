#pragma once
// CSV output as RFC 4180 defines it: fields holding a comma, a double quote or a line break are
// quoted, with every double quote doubled; lines end in "\n".

#include <string>
#include <string_view>
#include <vector>

namespace relayfleet::io {

/// One field, quoted when it needs to be.
std::string csv_field(std::string_view value);
/// One record: the fields joined by commas, ending in '\n'.
std::string csv_record(const std::vector<std::string>& fields);

}  // namespace relayfleet::io
