// Worlds, sampling and scenarios (docs/python.md): load_world, world_from_dict, sample,
// load_scenario, Scenario.

#include <pybind11/stl.h>

#include <sstream>

#include "planner/io/hashes.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/text_file.hpp"
#include "planner/io/world_yaml.hpp"
#include "tools/python/bindings/bindings.hpp"

namespace relayfleet::python {

namespace {

PyWorld world_from_doc(io::Document doc, std::string file) {
  auto shared = std::make_shared<const io::Document>(std::move(doc));
  return {io::load_world(*shared), shared, std::move(file)};
}

PyWorld load_world_file(const FilePath& path) {
  return world_from_doc(io::load_yaml_file(path, io::kWorldFileLimit), path.text);
}

// As `relayfleet sample`: the scenario of the world and seed, refused when its zones leave
// goals no method can serve.
PyScenario sample_scenario(const PyWorld& w, std::uint64_t seed) {
  PyScenario s;
  {
    py::gil_scoped_release release;
    s.scenario = io::sample_world(*w.doc, w.world, seed);
    io::require_servable(s.scenario, w.doc.get(), w.doc->file);
  }
  s.source = w.doc->file;
  s.world_file = w.file;
  s.doc = w.doc;
  return s;
}

PyScenario scenario_from(io::Document doc) {
  auto shared = std::make_shared<const io::Document>(std::move(doc));
  PyScenario s;
  s.scenario = io::scenario_from_doc(*shared);
  s.source = shared->file;
  s.doc = shared;
  return s;
}

std::string world_repr(const PyWorld& w) {
  std::ostringstream out;
  out << "<World '" << w.world.name << "'";
  if (!w.world.source.empty()) out << " from " << w.world.source;
  out << ">";
  return out.str();
}

std::string scenario_repr(const PyScenario& p) {
  const Scenario& s = p.scenario;
  std::ostringstream out;
  out << "<Scenario";
  if (!s.world.empty()) out << " '" << s.world << "' seed " << s.seed;
  out << ": " << s.packages() << " packages, " << s.fleet_size() << " robots";
  if (s.capacities.empty()) out << ", capacity " << s.capacity;
  if (!s.obstacles.empty()) out << ", " << s.obstacles.size() << " obstacles";
  if (s.has_limits()) out << ", operating limits";
  out << ">";
  return out.str();
}

template <class T, class F>
std::vector<T> per_item(int n, F f) {
  std::vector<T> out;
  for (int i = 0; i < n; ++i) out.push_back(f(i));
  return out;
}

}  // namespace

void bind_scenarios(py::module_& m) {
  py::class_<PyWorld>(m, "World",
                      "A world definition (docs/worlds.md): the recipe a scenario is sampled "
                      "from. Made by load_world() or world_from_dict(); sample it with "
                      "sample() or World.sample().")
      .def_property_readonly("name", [](const PyWorld& w) { return w.world.name; })
      .def_property_readonly("description", [](const PyWorld& w) { return w.world.description; })
      .def_property_readonly(
          "source", [](const PyWorld& w) { return w.world.source; },
          "The file it was read from, or what made it.")
      .def_property_readonly(
          "workspace", [](const PyWorld& w) { return points_array(w.world.workspace); },
          "The workspace polygon, counter-clockwise, as an (n, 2) array in m.")
      .def("sample", &sample_scenario, py::arg("seed"),
           "The scenario this world gives with `seed` (an int in [0, 2**64)): the same world "
           "and seed give the same scenario, byte for byte, as `relayfleet sample`.")
      .def("__repr__", &world_repr);

  m.def("load_world", &load_world_file, py::arg("path"),
      "Reads a world YAML file (docs/worlds.md). Bad input raises InputError naming the file, "
      "line, column and key, with the command line's message.");
  m.def(
      "world_from_dict",
      [](py::handle definition, const std::string& name) {
        return world_from_doc(to_document(definition, name), "");
      },
      py::arg("definition"), py::arg("name") = "a Python dict",
      "A world from a mapping with the keys of a world YAML file (docs/worlds.md), read and "
      "checked by the same reader. `name` names it in error messages. A map file it names is "
      "found relative to the working folder.");
  m.def("sample", &sample_scenario, py::arg("world"), py::arg("seed"),
        "The scenario `world` (from load_world or world_from_dict, or the path of a world "
        "YAML file) gives with `seed`; as World.sample.");
  m.def(
      "sample",
      [](const FilePath& path, std::uint64_t seed) {
        return sample_scenario(load_world_file(path), seed);
      },
      py::arg("world"), py::arg("seed"));

  py::class_<PyScenario>(m, "Scenario",
                         "One concrete problem (docs/design.md §1, docs/formats.md): where the "
                         "packages wait and go, the robots and their limits. Coordinates in m, "
                         "times in s, speeds in m/s. Made by sample(), load_scenario(), "
                         "Scenario.from_json() or Scenario.from_dict().")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& name) {
            return scenario_from(io::parse_json(text, name));
          },
          py::arg("text"), py::arg("name") = "a JSON string",
          "Reads a scenario JSON text (docs/formats.md); `name` names it in error messages.")
      .def_static(
          "from_dict",
          [](py::handle data, const std::string& name) {
            return scenario_from(to_document(data, name));
          },
          py::arg("data"), py::arg("name") = "a Python dict",
          "Reads a scenario from a mapping with the keys of a scenario JSON file (as "
          "to_dict() gives), with the same checks.")
      .def_property_readonly(
          "workspace", [](const PyScenario& s) { return points_array(s.scenario.workspace); },
          "(n, 2) array, m: the workspace polygon, counter-clockwise.")
      .def_property_readonly(
          "depot",
          [](const PyScenario& s) {
            return optional_point(s.scenario.has_depot ? std::optional(s.scenario.depot)
                                                       : std::nullopt);
          },
          "(x, y) in m, or None when every package has its own origin.")
      .def_property_readonly(
          "goals", [](const PyScenario& s) { return points_array(s.scenario.goals); },
          "(packages, 2) array, m: goals[k] is package k's destination.")
      .def_property_readonly(
          "origins",
          [](const PyScenario& s) {
            return points_array(per_item<Vec2>(s.scenario.packages(),
                                               [&](int k) { return s.scenario.origin_of(k); }));
          },
          "(packages, 2) array, m: where each package waits at time 0 (the depot unless it has "
          "an origin).")
      .def_property_readonly(
          "sizes",
          [](const PyScenario& s) {
            return integers_array(
                per_item<int>(s.scenario.packages(), [&](int k) { return s.scenario.size_of(k); }));
          },
          "(packages,) int array: each package's size in capacity units.")
      .def_property_readonly(
          "robots", [](const PyScenario& s) { return points_array(s.scenario.robots); },
          "(robots, 2) array, m: each robot's start.")
      .def_property_readonly(
          "capacities",
          [](const PyScenario& s) {
            return integers_array(per_item<int>(s.scenario.fleet_size(),
                                                [&](int r) { return s.scenario.capacity_of(r); }));
          },
          "(robots,) int array: what each robot carries at once, in size units.")
      .def_property_readonly(
          "speeds",
          [](const PyScenario& s) {
            return numbers_array(per_item<double>(s.scenario.fleet_size(),
                                                  [&](int r) { return s.scenario.speed_of(r); }));
          },
          "(robots,) array, m/s.")
      .def_property_readonly(
          "ends",
          [](const PyScenario& s) {
            py::list out;
            for (int r = 0; r < s.scenario.fleet_size(); ++r) {
              out.append(optional_point(s.scenario.end_of(r)));
            }
            return out;
          },
          "Per robot, (x, y) in m where it must finish, or None.")
      .def_property_readonly(
          "transfer_points",
          [](const PyScenario& s) { return points_array(s.scenario.transfer_points); },
          "(n, 2) array, m: the only places of handoffs (empty: anywhere).")
      .def_property_readonly(
          "obstacles",
          [](const PyScenario& s) {
            py::list out;
            for (const auto& o : s.scenario.obstacles) out.append(points_array(o));
            return out;
          },
          "Walls and shelves: a list of (n, 2) arrays, m, simple polygons.")
      .def_property_readonly(
          "robot_radius", [](const PyScenario& s) { return s.scenario.robot_radius; },
          "m, the robots' disc around obstacles (0: points).")
      .def_property_readonly(
          "capacity", [](const PyScenario& s) { return s.scenario.capacity; },
          "The fleet's capacity in size units (see capacities).")
      .def_property_readonly(
          "speed", [](const PyScenario& s) { return s.scenario.speed; },
          "The fleet's speed, m/s (see speeds).")
      .def_property_readonly(
          "service_time", [](const PyScenario& s) { return s.scenario.service_time; },
          "s, of every pickup, deposit and delivery.")
      .def_property_readonly("packages", [](const PyScenario& s) { return s.scenario.packages(); })
      .def_property_readonly("fleet_size",
                             [](const PyScenario& s) { return s.scenario.fleet_size(); })
      .def_property_readonly(
          "seed", [](const PyScenario& s) { return s.scenario.seed; },
          "The sampling seed (0 for a hand-written scenario).")
      .def_property_readonly(
          "world", [](const PyScenario& s) { return s.scenario.world; },
          "The world's name (\"\" for a hand-written scenario).")
      .def_property_readonly(
          "source", [](const PyScenario& s) { return s.source; },
          "The file it was read or sampled from, or what made it.")
      .def_property_readonly(
          "has_limits", [](const PyScenario& s) { return s.scenario.has_limits(); },
          "True with zones, ranges or a deadline (docs/design.md §9).")
      .def_property_readonly(
          "features",
          [](const PyScenario& s) {
            std::vector<std::string> out;
            for (const FeatureUse& f : find_features(s.scenario))
              out.emplace_back(to_string(f.feature));
            return out;
          },
          "The features of the general form it uses: 'origins', 'sizes', 'ends', ... "
          "(docs/design.md §1); empty for one depot, unit packages and one kind of robot.")
      .def_property_readonly(
          "hash", [](const PyScenario& s) { return io::scenario_hash(s.scenario); },
          "FNV-1a of its JSON: the scenario_hash plans, logs and summaries record.")
      .def(
          "to_json", [](const PyScenario& s) { return io::scenario_to_json(s.scenario); },
          "The scenario JSON, the bytes `relayfleet sample` writes.")
      .def(
          "to_dict",
          [](const PyScenario& s) { return json_value(io::scenario_to_json(s.scenario)); },
          "The scenario JSON as Python values.")
      .def(
          "write",
          [](const PyScenario& s, const FilePath& path) {
            io::write_file(path, io::scenario_to_json(s.scenario));
          },
          py::arg("path"), "Writes the scenario JSON to `path`, whole or not at all.")
      .def(py::pickle(
          [](const PyScenario& s) {
            return py::make_tuple(io::scenario_to_json(s.scenario), s.source, s.world_file);
          },
          [](const py::tuple& t) {
            PyScenario s =
                scenario_from(io::parse_json(t[0].cast<std::string>(), t[1].cast<std::string>()));
            s.world_file = t[2].cast<std::string>();
            return s;
          }))
      .def("__repr__", &scenario_repr);

  m.def(
      "load_scenario",
      [](const FilePath& path) {
        return scenario_from(io::load_json_file(path, io::kScenarioFileLimit));
      },
      py::arg("path"), "Reads a scenario JSON file (docs/formats.md).");
}

}  // namespace relayfleet::python
