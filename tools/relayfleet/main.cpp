// relayfleet: plan, simulate, check and render relay-based multi-robot delivery.
// The only place that catches exceptions and maps them to exit codes.

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "planner/core/error.hpp"
#include "planner/core/suggest.hpp"
#include "tools/relayfleet/commands.hpp"
#include "tools/relayfleet/version.hpp"

int main(int argc, char** argv) {
  using namespace relayfleet::cli;
  CLI::App app{"relayfleet: relay-based multi-robot pickup and delivery (VCST-RCP and baselines)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("relayfleet ") + relayfleet::kVersion);
  const std::vector<Command> commands = {
      add_sample_command(app), add_plan_command(app),  add_bound_command(app),
      add_validate_command(app), add_sim_command(app), add_check_command(app),
      add_render_command(app), add_run_command(app),   add_batch_command(app),
      add_report_command(app), add_cvrplib_command(app), add_pdpt_command(app),
      add_bench_command(app),
  };

  // CLI11 answers an unknown first word with "A subcommand is required"; name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const Command& c : commands) names.push_back(c.app->get_name());
    const std::string word = argv[1];
    if (std::find(names.begin(), names.end(), word) == names.end()) {
      std::cerr << "error: unknown subcommand '" << word << "'";
      const std::string near = relayfleet::closest_match(word, names);
      if (!near.empty()) std::cerr << " (did you mean '" << near << "'?)";
      std::string all;
      for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
      std::cerr << "; expected one of: " << all << "\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  try {
    for (const Command& c : commands) {
      if (c.app->parsed()) return c.run();
    }
    return kExitBadInput;
  } catch (const relayfleet::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
