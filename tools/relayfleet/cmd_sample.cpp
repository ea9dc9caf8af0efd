// relayfleet sample WORLD.yaml --seed S -o scenario.json

#include <iostream>
#include <memory>

#include "planner/io/text_file.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/world/world.hpp"
#include "tools/relayfleet/commands.hpp"
#include "tools/study/text.hpp"

namespace relayfleet::cli {

namespace {

struct SampleArgs {
  std::string world;
  std::uint64_t seed = 0;
  std::string out;
};

int sample_command(const SampleArgs& a) {
  const io::Document doc = io::load_yaml_file(a.world, io::kWorldFileLimit);
  const Scenario s = io::sample_world(doc, io::load_world(doc), a.seed);
  io::require_servable(s, &doc, a.world);
  const std::string json = io::scenario_to_json(s);
  if (a.out.empty()) {
    std::cout << json;
  } else {
    io::write_file(a.out, json);
    std::cerr << "wrote " << a.out << ": " << s.goals.size() << " packages, "
              << s.robots.size() << " robots\n";
  }
  return kExitOk;
}

}  // namespace

Command add_sample_command(CLI::App& app) {
  auto a = std::make_shared<SampleArgs>();
  CLI::App* sub = app.add_subcommand("sample", "draw one concrete scenario from a world definition");
  sub->add_option("WORLD", a->world, "world YAML (see docs/worlds.md)")->required();
  sub->add_option("--seed", a->seed, "sampling seed; the same world and seed give the same bytes")
      ->required();
  sub->add_option("-o,--output", a->out, "scenario JSON to write (default: standard output)");
  return {sub, [a] { return sample_command(*a); }};
}

}  // namespace relayfleet::cli
