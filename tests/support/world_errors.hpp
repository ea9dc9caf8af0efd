#pragma once
// Bad world YAML for tests: load and sample a world given as text, and check the InputError.

#include <catch2/catch.hpp>
#include <string>

#include "planner/core/error.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/io/yaml_doc.hpp"

namespace relayfleet::testing {

/// A valid world of today's keys, one per line (line 4 is `robots:`); tests replace or append
/// lines to make it invalid or to give it the general keys.
inline const std::string kInlineWorld =
    "name: inline\n"
    "workspace: {rectangle: {width: 100, height: 80}}\n"
    "depot: {position: [50, 40]}\n"
    "robots: {count: 4}\n"
    "goals: {placement: clustered, count: 30, clusters: 3, spread: 5}\n"
    "capacity: 3\n"
    "speed: 1.5\n"
    "service_time: 2\n";

/// Loads `yaml` (as "inline.yaml") and samples seed 1, expects an InputError, and checks its
/// location and message. The world's own rules fail in load_world, the sampled scenario's
/// (points inside the workspace, zones) in sample_world: either way at the
/// world key's line and column.
inline void require_world_error(const std::string& yaml, int line, int column,
                                const std::string& key, const std::string& text) {
  INFO(yaml);
  try {
    const io::Document doc = io::parse_yaml(yaml, "inline.yaml");
    io::sample_world(doc, io::load_world(doc), 1);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    const std::string message = e.what();
    INFO(message);
    REQUIRE(e.where().file == "inline.yaml");
    REQUIRE(e.where().key == key);
    REQUIRE(e.where().line == line);
    REQUIRE(e.where().column == column);
    const std::string expected_prefix =
        "inline.yaml:" + std::to_string(line) + ":" + std::to_string(column) + ":";
    REQUIRE_THAT(message, Catch::StartsWith(expected_prefix));
    REQUIRE_THAT(message, Catch::Contains(key));
    REQUIRE_THAT(message, Catch::Contains(text));
  }
}

}  // namespace relayfleet::testing
