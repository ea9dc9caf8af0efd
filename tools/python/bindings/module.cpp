// relayfleet._relayfleet: the compiled part of the Python package (docs/python.md). The package's
// __init__.py re-exports it with the pure-Python helpers.

#include "tools/python/bindings/bindings.hpp"
#include "tools/relayfleet/version.hpp"

PYBIND11_MODULE(_relayfleet, m) {
  using namespace relayfleet::python;
  m.doc() =
      "relayfleet's libraries: worlds, scenarios, planning methods, the validator, the "
      "simulator, the check, replays and batch studies.";
  m.attr("__version__") = relayfleet::kVersion;
  bind_errors(m);
  bind_scenarios(m);
  bind_plans(m);
  bind_runs(m);
  bind_studies(m);
}
