// relayfleet pdpt FILE [-o scenario.json]: read a PDPT benchmark instance (docs/formats.md,
// "PDPT instances") and write it as a scenario JSON of the general form (version 3).

#include <iostream>
#include <memory>

#include "planner/core/error.hpp"
#include "planner/io/pdpt.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/text_file.hpp"
#include "tools/relayfleet/commands.hpp"

namespace relayfleet::cli {

namespace {

struct PdptArgs {
  std::string file;
  std::string out;
};

int pdpt_command(const PdptArgs& a) {
  const io::PdptInstance inst = io::read_pdpt_instance(a.file);
  // The reader builds only usable scenarios; a problem here is a bug of the mapping.
  for (const ScenarioProblem& p : find_scenario_problems(inst.scenario)) {
    throw InputError({a.file, 0, 0, p.key}, p.message);
  }
  const std::string json = io::scenario_to_json(inst.scenario);
  if (a.out.empty()) {
    std::cout << json;
  } else {
    io::write_file(a.out, json);
    std::cerr << "wrote " << a.out << ": " << inst.scenario.packages() << " requests, "
              << inst.scenario.fleet_size() << " vehicles, " << inst.scenario.transfer_points.size()
              << " transfer points\n";
  }
  return kExitOk;
}

}  // namespace

Command add_pdpt_command(CLI::App& app) {
  auto a = std::make_shared<PdptArgs>();
  CLI::App* sub = app.add_subcommand(
      "pdpt", "read a PDPT benchmark instance and write it as a scenario JSON (docs/formats.md)");
  sub->add_option("FILE", a->file, "PDPT instance file (PDPT-R5-K2-T1-Q100-0.txt)")->required();
  sub->add_option("-o,--output", a->out, "scenario JSON to write (default: standard output)");
  return {sub, [a] { return pdpt_command(*a); }};
}

}  // namespace relayfleet::cli
