#include "tools/study/config.hpp"

#include <filesystem>
#include <system_error>

#include "planner/io/fields.hpp"
#include "planner/io/limits_doc.hpp"
#include "planner/io/method_params.hpp"
#include "planner/io/text_file.hpp"
#include "planner/io/world_yaml.hpp"
#include "sim/io/config_io.hpp"

namespace relayfleet::study {
namespace {

// A path written in a config file is relative to that file's folder.
std::string resolve_path(const io::Document& doc, const std::string& p) {
  const std::filesystem::path path(p);
  if (path.is_absolute()) return p;
  return (std::filesystem::path(doc.file).parent_path() / path).lexically_normal().string();
}

// Labels name output folders and table rows: not empty, without `forbidden` characters,
// unique within the list.
template <typename Entry>
void require_unique_label(const io::Document& doc, const io::DocNode& node, const std::string& path,
                          const std::vector<Entry>& earlier, const std::string& label,
                          const std::string& what, const char* forbidden) {
  if (label.empty() || label.find_first_of(forbidden) != std::string::npos) {
    io::fail(doc, node, path,
             "expected a " + what + " label without " +
                 (std::string(forbidden).find(' ') != std::string::npos ? "spaces or " : "") +
                 "slashes (it names an output folder), got \"" + label + "\"");
  }
  for (const Entry& other : earlier) {
    if (other.label == label) {
      io::fail(doc, node, path, what + " label '" + label + "' is used twice; give one entry a distinct 'label'");
    }
  }
}

const methods::MethodInfo& method_named(const io::Value& v) {
  const std::string name = v.text();
  if (const auto* m = methods::find_method(name)) return *m;
  v.fail(methods::unknown_method_message(name));
}

// A method name, or a mapping {method, label, params}; `shared` holds the file's top-level
// time_limit, which a method's own params override.
MethodRun method_entry(const io::Document& doc, const io::DocNode& node, const std::string& path,
                       const ParamList& shared) {
  MethodRun run;
  if (node.kind != io::DocKind::kObject) {
    run.method = &method_named(io::Value(doc, node, path));
    run.label = run.method->name;
    run.params = io::read_method_params(*run.method, doc, nullptr, path, shared);
    return run;
  }
  const io::Fields f(doc, node, path, {"method", "label", "params"});
  run.method = &method_named(f.value("method"));
  run.label = run.method->name;
  f.read("label", &run.label);
  run.params =
      io::read_method_params(*run.method, doc, f.optional("params"), f.path_of("params"), shared);
  return run;
}

std::vector<MethodRun> method_entries(const io::Fields& f) {
  const io::DocNode& list = f.required("methods");
  if (list.kind != io::DocKind::kArray || list.items.empty()) {
    io::fail(f.doc(), list, f.path_of("methods"), "expected a non-empty list of methods");
  }
  ParamList shared;
  if (const io::DocNode* t = f.optional("time_limit")) {
    shared.emplace_back("time_limit", io::read_time_limit(f.doc(), *t, f.path_of("time_limit")));
  }
  std::vector<MethodRun> runs;
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const std::string path = io::index_key(f.path_of("methods"), i);
    MethodRun run = method_entry(f.doc(), list.items[i], path, shared);
    require_unique_label(f.doc(), list.items[i], path, runs, run.label, "method", "/\\ ");
    runs.push_back(std::move(run));
  }
  return runs;
}

// The `sim:`, `check:` and `render:` sections, each read by its module.
Sections read_sections(const io::Fields& f) {
  Sections s;
  if (const io::DocNode* n = f.optional("sim")) {
    s.sim = sim::io::sim_config_from(io::Fields(f.doc(), *n, f.path_of("sim"), sim::io::sim_config_keys()));
  }
  if (const io::DocNode* n = f.optional("check")) {
    s.check = sim::io::check_tolerances_from(io::Fields(f.doc(), *n, f.path_of("check"), sim::io::check_keys()));
  }
  if (const io::DocNode* n = f.optional("render")) {
    s.render = render::io::render_settings_from(
        io::Fields(f.doc(), *n, f.path_of("render"), render::io::render_keys()));
  }
  return s;
}

// The limit keys of a run config's root or a batch world entry.
LimitOverrides read_overrides(const io::Fields& f) {
  LimitOverrides o;
  if (f.optional("zones") != nullptr) o.zones = io::read_zones(f, /*allow_grid=*/true);
  if (f.optional("range") != nullptr) o.range = io::read_world_range(f);
  if (f.optional("deadline") != nullptr) o.deadline = io::read_deadline(f);
  return o;
}

StudyWorld world_entry(const io::Document& doc, const io::DocNode& n, const std::string& path) {
  StudyWorld w;
  const io::DocNode* file_node = &n;
  std::string key = path;
  LimitOverrides limits;
  if (n.kind == io::DocKind::kObject) {
    const io::Fields f(doc, n, path, {"path", "label", "zones", "range", "deadline"});
    file_node = &f.required("path");
    key = f.path_of("path");
    f.read("label", &w.label);
    limits = read_overrides(f);
  }
  w.path = resolve_path(doc, io::Value(doc, *file_node, key).text());
  // The non-throwing overload: a path the system refuses (too long, say) is bad input too.
  std::error_code ec;
  if (!std::filesystem::exists(w.path, ec)) {
    io::fail(doc, *file_node, key,
             "no world file at " + w.path + (ec ? " (" + ec.message() + ")" : std::string()));
  }
  w.world = with_limits(io::load_world_file(w.path), limits);
  w.limits = limits;
  if (w.label.empty()) w.label = w.world.name;
  return w;
}

}  // namespace

std::vector<std::string> LimitOverrides::keys() const {
  std::vector<std::string> out;
  if (zones) out.emplace_back("zones");
  if (range) out.emplace_back("range");
  if (deadline) out.emplace_back("deadline");
  return out;
}

world::World with_limits(world::World world, const LimitOverrides& limits) {
  if (limits.zones) world.zones = *limits.zones;
  if (limits.range) world.range = *limits.range;
  if (limits.deadline) world.deadline = *limits.deadline;
  return world;
}

RunConfig run_config_from_doc(const io::Document& doc) {
  const io::Fields f(doc, doc.root, "",
                     {"world", "scenario", "seed", "output", "methods", "time_limit", "sim",
                      "check", "render", "zones", "range", "deadline"});
  RunConfig c;
  c.file = doc.file;
  const io::DocNode* world = f.optional("world");
  const io::DocNode* scenario = f.optional("scenario");
  if ((world == nullptr) == (scenario == nullptr)) {
    f.fail_at(world ? "world" : "scenario",
              "expected exactly one of 'world' (a world YAML) or 'scenario' (a scenario JSON)");
  }
  if (world) c.world_path = resolve_path(doc, f.text("world"));
  if (scenario) {
    c.scenario_path = resolve_path(doc, f.text("scenario"));
    f.forbid("seed", "'seed' applies to 'world' only: a scenario file is already sampled");
    for (const char* k : {"zones", "range", "deadline"}) {
      f.forbid(k, std::string("'") + k +
                      "' applies to 'world' only: a scenario file carries its own limits");
    }
  }
  c.limits = read_overrides(f);
  f.read("seed", &c.seed);
  c.output = "out/" + std::filesystem::path(doc.file).stem().string();
  f.read("output", &c.output);
  c.methods = method_entries(f);
  c.sections = read_sections(f);
  return c;
}

RunConfig load_run_config(const std::string& path) {
  return run_config_from_doc(io::load_yaml_file(path, io::kConfigFileLimit));
}

BatchConfig batch_config_from_doc(const io::Document& doc) {
  const io::Fields f(doc, doc.root, "",
                     {"name", "worlds", "methods", "time_limit", "trials", "seed", "simulate",
                      "sim", "check", "replays", "render"});
  BatchConfig c;
  c.file = doc.file;
  c.name = std::filesystem::path(doc.file).stem().string();
  f.read("name", &c.name);
  const io::DocNode& worlds = f.required("worlds");
  if (worlds.kind != io::DocKind::kArray || worlds.items.empty()) {
    io::fail(doc, worlds, "worlds", "expected a non-empty list of world files");
  }
  for (std::size_t i = 0; i < worlds.items.size(); ++i) {
    const std::string path = io::index_key("worlds", i);
    StudyWorld w = world_entry(doc, worlds.items[i], path);
    require_unique_label(doc, worlds.items[i], path, c.worlds, w.label, "world", "/\\");
    c.worlds.push_back(std::move(w));
  }
  c.methods = method_entries(f);
  c.trials = static_cast<int>(f.integer("trials", 1, 1000000));
  f.read("seed", &c.base_seed);
  // Every world's first trial is drawn now, so that a world the scenario rules refuse (an
  // explicit point outside the workspace, overlapping zones) stops the batch before it starts.
  for (const StudyWorld& w : c.worlds) {
    io::sample_world_file(w.path, w.world, c.base_seed, w.limits.keys());
  }
  f.read("simulate", &c.simulate);
  if (!c.simulate) f.forbid("sim", "'sim' settings apply only with 'simulate: true'");
  c.sections = read_sections(f);
  if (f.optional("replays") != nullptr) {
    c.replays = f.choice("replays", {"none", "first"}) == "first" ? ReplayPolicy::kFirstTrial
                                                                 : ReplayPolicy::kNone;
    if (c.replays == ReplayPolicy::kFirstTrial && !c.simulate) {
      f.fail_at("replays", "replays need 'simulate: true'");
    }
  }
  return c;
}

BatchConfig load_batch_config(const std::string& path) {
  return batch_config_from_doc(io::load_yaml_file(path, io::kConfigFileLimit));
}

}  // namespace relayfleet::study
