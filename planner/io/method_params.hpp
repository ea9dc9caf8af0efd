#pragma once
// Method parameters read from a config file's `params:` mapping or from `--set key=value`
// arguments, through one typed reader: a number is a number in both (`iterations: 5e3` and
// `--set iterations=5e3` are the integer 5000), and both refuse the same values the same way.

#include <string>
#include <vector>

#include "planner/io/doc.hpp"
#include "planner/methods/registry.hpp"

namespace relayfleet::io {

/// The parameters of `method` from the mapping `node` (nullptr: none given), every value
/// converted to its declared type and checked against its range or choices, defaults filled
/// in. `shared` values (a config's top-level `time_limit`) count as given before the mapping's
/// own, for the keys the method declares. Throws InputError at the value (or at an unknown key,
/// with a did-you-mean).
methods::ParamValues read_method_params(const methods::MethodInfo& method, const Document& doc,
                                        const DocNode* node, const std::string& path,
                                        const ParamList& shared = {});

/// A time limit for every method that searches (a config's `time_limit`, `--time-limit`): a
/// number of seconds >= 0 or "auto", read as the methods' own `time_limit` is. Throws
/// InputError at the value.
ParamValue read_time_limit(const Document& doc, const DocNode& node, const std::string& path);

/// `key=value` arguments as a document whose values are plain scalars, exactly as the same
/// keys would read in a YAML mapping; the last value for a key wins. `file` names the source in
/// errors ("command line (--set)"). Throws InputError for an argument without "key=".
Document assignments_document(const std::vector<std::string>& assignments,
                              const std::string& file);

}  // namespace relayfleet::io
