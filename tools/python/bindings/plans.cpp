// Methods, plans, the validator and the lower bounds (docs/python.md): methods, method_info,
// plan, Plan, load_plan, validate, bound.

#include <pybind11/stl.h>

#include <limits>
#include <map>
#include <sstream>

#include "planner/check/validator.hpp"
#include "planner/io/hashes.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/method_params.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/text_file.hpp"
#include "planner/methods/registry.hpp"
#include "tools/python/bindings/bindings.hpp"
#include "tools/study/pipeline.hpp"
#include "tools/study/text.hpp"

namespace relayfleet::python {

namespace {

// Keyword arguments of plan() are read as if they were a mapping in a file named this.
constexpr const char* kPlanArguments = "plan()";

const methods::MethodInfo& method_named(const std::string& name) {
  const methods::MethodInfo* m = methods::find_method(name);
  if (m == nullptr) {
    throw InputError({kPlanArguments, 0, 0, "method"}, methods::unknown_method_message(name));
  }
  return *m;
}

const char* type_word(methods::ParamType t) {
  switch (t) {
    case methods::ParamType::kBool:
      return "bool";
    case methods::ParamType::kInt:
      return "int";
    case methods::ParamType::kDouble:
      return "float";
    case methods::ParamType::kChoice:
      return "choice";
  }
  return "";
}

py::dict param_record(const methods::ParamSpec& p) {
  py::dict d;
  d["name"] = p.name;
  d["type"] = type_word(p.type);
  d["default"] = param_object(p.default_value);
  d["doc"] = p.doc;
  if (p.type == methods::ParamType::kInt || p.type == methods::ParamType::kDouble) {
    d["min"] = p.min;
    d["max"] = p.max;
  }
  if (!p.choices.empty()) d["choices"] = p.choices;
  return d;
}

std::string method_text(const methods::MethodInfo& m) {
  std::ostringstream out;
  out << m.name << ": " << m.summary << " (" << m.page << ")\n";
  for (const auto& p : m.params) {
    out << "  " << p.name << " = " << param_text(p.default_value) << "  " << p.doc << "\n";
  }
  return out.str();
}

// The parameters of one plan() call: `seed` and `time_limit` for the methods that declare
// them (as --time-limit applies to the methods that search), then **params, all read by the
// reader of a file's `params:` mapping and of --set.
methods::ParamValues plan_params(const methods::MethodInfo& m, py::handle seed,
                                 py::handle time_limit, const py::kwargs& params) {
  py::dict given;
  if (!seed.is_none() && methods::find_param(m, "seed") != nullptr) given["seed"] = seed;
  if (!time_limit.is_none() && methods::find_param(m, "time_limit") != nullptr) {
    given["time_limit"] = time_limit;
  }
  for (const auto item : params) given[item.first] = item.second;
  const io::Document doc = to_document(given, kPlanArguments);
  return io::read_method_params(m, doc, &doc.root, "");
}

std::string plan_repr(const PyPlan& p) {
  const Plan& plan = p.plan;
  std::ostringstream out;
  out << "<Plan " << plan.method << " " << to_string(plan.status);
  if (plan.status != PlanStatus::kUnsupported) {
    out << ": " << study::fixed(plan.predicted.fleet_distance, 1) << " m, makespan "
        << study::fixed(plan.predicted.makespan, 1) << " s";
    if (plan.predicted.handoffs > 0) out << ", " << plan.predicted.handoffs << " handoffs";
  }
  if (!plan.unserved.empty()) out << ", " << plan.unserved.size() << " unserved";
  out << ">";
  return out.str();
}

py::list action_records(const Plan& plan) {
  py::list out;
  for (const Timeline& t : plan.timelines) {
    for (std::size_t i = 0; i < t.actions.size(); ++i) {
      const Action& a = t.actions[i];
      py::dict d;
      d["robot"] = t.robot;
      d["index"] = i;
      d["kind"] = to_string(a.kind);
      d["x"] = a.to.x;
      d["y"] = a.to.y;
      d["packages"] = a.packages;
      d["relay"] = a.relay;
      d["t_start"] = a.t_start;
      d["t_end"] = a.t_end;
      out.append(d);
    }
  }
  return out;
}

PyPlan plan_scenario(const PyScenario& s, const std::string& method, py::object seed,
                     py::object time_limit, py::object progress, const py::kwargs& params) {
  const methods::MethodInfo& m = method_named(method);
  const methods::ParamValues values = plan_params(m, seed, time_limit, params);
  Callback callback(std::move(progress));
  PyPlan out;
  {
    py::gil_scoped_release release;
    io::require_servable(s.scenario, s.doc.get(), s.source);
    SearchClock::Callback hear;
    if (!callback.empty()) hear = [&callback](const SearchProgress& p) { callback(p); };
    out.plan = methods::run_method(m, s.scenario, values, hear);
    io::record_source(s.scenario, s.world_file, &out.plan);
  }
  callback.rethrow();
  return out;
}

struct PyValidation {
  std::vector<check::Violation> violations;
};

py::list violation_records(const std::vector<check::Violation>& violations) {
  py::list out;
  for (const auto& v : violations) {
    py::dict d;
    d["kind"] = v.kind;
    d["robot"] = v.robot;
    d["action"] = v.action;
    d["package"] = v.package;
    d["message"] = v.message;
    out.append(d);
  }
  return out;
}

py::dict validation_dict(const PyValidation& v) {
  py::dict d;
  d["valid"] = v.violations.empty();
  d["violations"] = violation_records(v.violations);
  return d;
}

std::string validation_repr(const PyValidation& v) {
  if (v.violations.empty()) return "<Validation: valid>";
  std::map<std::string, int> kinds;
  for (const auto& x : v.violations) ++kinds[x.kind];
  std::ostringstream out;
  out << "<Validation: " << v.violations.size() << " violation"
      << (v.violations.size() == 1 ? "" : "s") << " (";
  bool first = true;
  for (const auto& [kind, n] : kinds) {
    out << (first ? "" : ", ") << kind << " " << n;
    first = false;
  }
  out << ")>";
  return out.str();
}

PyPlan plan_from(const io::Document& doc) { return {io::plan_from_doc(doc), doc.file}; }

}  // namespace

void bind_plans(py::module_& m) {
  m.def(
      "methods", [] { return methods::method_names(); },
      "The names of every planning method, in the order they are reported (docs/method.md).");
  m.def(
      "method_info",
      [](const std::string& name) {
        const methods::MethodInfo& info = method_named(name);
        py::dict d;
        d["name"] = info.name;
        d["summary"] = info.summary;
        d["page"] = info.page;
        py::list params;
        for (const auto& p : info.params) params.append(param_record(p));
        d["params"] = params;
        d["text"] = method_text(info);
        return d;
      },
      py::arg("name"),
      "What a method is and takes: 'summary', 'page' (its docs page), 'params' (per "
      "parameter 'name', 'type', 'default', 'doc' with units, 'min'/'max' or 'choices') and "
      "'text' (all of it, readable).");

  py::class_<SearchProgress>(m, "PlanProgress",
                             "A report of a search in progress, handed to plan()'s progress "
                             "callable.")
      .def_readonly("stage", &SearchProgress::stage, "What is being solved, e.g. 'route solver'.")
      .def_readonly("best_cost", &SearchProgress::best_cost,
                    "m, the best feasible cost so far of what is being solved (0: none yet).")
      .def_readonly("elapsed", &SearchProgress::elapsed, "s since the method started.")
      .def_readonly("limit", &SearchProgress::limit, "s, the method's time limit (0: none).")
      .def("__repr__", [](const SearchProgress& p) {
        return "<PlanProgress " + p.stage + ": best " + study::fixed(p.best_cost, 1) + " m at " +
               study::fixed(p.elapsed, 2) + " s of " + study::fixed(p.limit, 2) + " s>";
      });

  py::class_<PyPlan>(m, "Plan",
                     "A method's answer (docs/formats.md): one timeline of actions per robot, "
                     "with the predicted distances (m) and times (s). `status` is 'ok', "
                     "'infeasible', 'timeout' or 'unsupported'; a plan that is not ok says why "
                     "in `reason` and lists its `unserved` packages. Made by plan(), "
                     "load_plan() or Plan.from_json().")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& name) {
            return plan_from(io::parse_json(text, name));
          },
          py::arg("text"), py::arg("name") = "a JSON string", "Reads a plan JSON text.")
      .def_property_readonly("method", [](const PyPlan& p) { return p.plan.method; })
      .def_property_readonly(
          "params", [](const PyPlan& p) { return params_dict(p.plan.params); },
          "The method's parameters, every one resolved (defaults filled in).")
      .def_property_readonly("status", [](const PyPlan& p) { return to_string(p.plan.status); })
      .def_property_readonly("ok", [](const PyPlan& p) { return p.plan.status == PlanStatus::kOk; })
      .def_property_readonly(
          "reason", [](const PyPlan& p) { return p.plan.reason; },
          "Why the status is not ok: package, robot and amount ('' when ok).")
      .def_property_readonly(
          "reason_kind", [](const PyPlan& p) { return to_string(p.plan.reason_kind); },
          "'range', 'deadline', 'zone', 'makespan', 'method' or ''.")
      .def_property_readonly(
          "unserved", [](const PyPlan& p) { return p.plan.unserved; },
          "The packages the plan does not deliver, increasing.")
      .def_property_readonly(
          "fleet_distance", [](const PyPlan& p) { return p.plan.predicted.fleet_distance; },
          "m, predicted: the sum of robot_distance.")
      .def_property_readonly(
          "makespan", [](const PyPlan& p) { return p.plan.predicted.makespan; },
          "s, predicted end of the last delivery.")
      .def_property_readonly("packages_per_km",
                             [](const PyPlan& p) { return p.plan.predicted.packages_per_km; })
      .def_property_readonly(
          "handoffs", [](const PyPlan& p) { return p.plan.predicted.handoffs; }, "Relay deposits.")
      .def_property_readonly(
          "robot_distance",
          [](const PyPlan& p) { return numbers_array(p.plan.predicted.robot_distance); },
          "(robots,) array, m, predicted per robot.")
      .def_property_readonly(
          "robot_finish",
          [](const PyPlan& p) { return numbers_array(p.plan.predicted.robot_finish); },
          "(robots,) array, s: the end of each robot's last action.")
      .def_property_readonly(
          "relays", [](const PyPlan& p) { return points_array(p.plan.relays); },
          "(relays, 2) array, m: relay positions by relay id.")
      .def_property_readonly(
          "planner_seconds", [](const PyPlan& p) { return p.plan.planner_seconds; },
          "s of wall clock the method took.")
      .def_property_readonly(
          "time_limit", [](const PyPlan& p) { return p.plan.budget.time_limit; },
          "s of planning time the method had (0: none).")
      .def_property_readonly(
          "stopped", [](const PyPlan& p) { return p.plan.budget.stopped; },
          "How the search ended: 'converged', 'time_limit' or 'complete'.")
      .def_property_readonly(
          "scenario_hash", [](const PyPlan& p) { return p.plan.source.scenario_hash; },
          "The hash of the scenario it was made for (0: not recorded).")
      .def_property_readonly(
          "hash", [](const PyPlan& p) { return io::plan_hash(p.plan); },
          "FNV-1a of its JSON without planner_seconds and its source: the "
          "plan_hash logs and summaries record.")
      .def(
          "actions", [](const PyPlan& p) { return action_records(p.plan); },
          "Every action as a record (a dict): robot, index, kind ('travel', 'pickup', "
          "'deposit', 'deliver', 'wait'), x and y (m, where it goes or happens), packages, "
          "relay (-1: none), t_start and t_end (s). pandas.DataFrame(plan.actions()) tabulates "
          "them.")
      .def(
          "to_json", [](const PyPlan& p) { return io::plan_to_json(p.plan); },
          "The plan JSON, the bytes `relayfleet plan` writes.")
      .def("to_dict", [](const PyPlan& p) { return json_value(io::plan_to_json(p.plan)); })
      .def(
          "write",
          [](const PyPlan& p, const FilePath& path) {
            io::write_file(path, io::plan_to_json(p.plan));
          },
          py::arg("path"), "Writes the plan JSON to `path`, whole or not at all.")
      .def(py::pickle(
          [](const PyPlan& p) { return py::make_tuple(io::plan_to_json(p.plan), p.source); },
          [](const py::tuple& t) {
            return plan_from(io::parse_json(t[0].cast<std::string>(), t[1].cast<std::string>()));
          }))
      .def("__repr__", &plan_repr);

  m.def(
      "load_plan",
      [](const FilePath& path) {
        return plan_from(io::load_json_file(path, io::kPlanFileLimit));
      },
      py::arg("path"), "Reads a plan JSON file.");

  m.def("plan", &plan_scenario, py::arg("scenario"), py::arg("method"), py::kw_only(),
        py::arg("seed") = py::none(), py::arg("time_limit") = py::none(),
        py::arg("progress") = py::none(),
        "Plans `scenario` with `method` (one of methods()), as `relayfleet plan` does: the same "
        "inputs give the same plan bytes but for planner_seconds (and, when a search stops at "
        "its time limit, the plan itself).\n\n"
        "seed: the method's seed (int), for the methods that take one; ignored by the others, "
        "which are deterministic.\n"
        "time_limit: s of planning for the methods that search (cvrp, relay, pdp), 'auto' "
        "(5 s + 1 s per 400 goals, at most 50 s) or 0 for none; ignored by the others.\n"
        "progress: called with a PlanProgress as the search goes; an exception it raises is "
        "raised once the method returns.\n"
        "**params: the method's parameters (method_info(method)['params']), read as a config "
        "file's params: mapping is: a wrong name or value raises InputError naming it.\n\n"
        "Returns a Plan whatever its status: an infeasible or unsupported plan is a value with "
        "its status and reason, not an exception. The GIL is released while the method runs.");

  py::class_<PyValidation>(m, "Validation",
                           "What the static validator found (`relayfleet validate`): `valid`, "
                           "and `violations` as records (kind, robot, action, package, "
                           "message; -1: not about one).")
      .def_property_readonly("valid", [](const PyValidation& v) { return v.violations.empty(); })
      .def_property_readonly("violations",
                             [](const PyValidation& v) { return violation_records(v.violations); })
      .def_property_readonly(
          "text",
          [](const PyValidation& v) {
            return study::format_violations(v.violations, std::numeric_limits<std::size_t>::max());
          },
          "One line per violation, as `relayfleet validate` prints them.")
      .def("to_dict", &validation_dict, "{'valid': ..., 'violations': [...]}.")
      .def(
          "to_json", [](const PyValidation& v) { return json_text(validation_dict(v)); },
          "to_dict() as JSON text.")
      .def("__repr__", &validation_repr);

  m.def(
      "validate",
      [](const PyScenario& s, const PyPlan& p) {
        py::gil_scoped_release release;
        io::require_plan_for(s.scenario, name_or(s.source, "the scenario"), p.plan,
                             name_or(p.source, "the plan"));
        return PyValidation{check::validate_plan(s.scenario, p.plan)};
      },
      py::arg("scenario"), py::arg("plan"),
      "Checks `plan` statically against `scenario` (docs/formats.md): custody, capacity, "
      "times, speeds, services, limits and the predictions. A plan made for another scenario "
      "raises InputError naming both.");

  struct PyBounds {
    study::BoundReport report;
  };
  py::class_<PyBounds>(m, "Bounds",
                       "Proven lower bounds on any plan's fleet distance, m (docs/bounds.md).")
      .def_property_readonly(
          "lower_bound", [](const PyBounds& b) { return b.report.bounds.lower_bound; },
          "m, the largest of the bounds below.")
      .def_property_readonly("emst", [](const PyBounds& b) { return b.report.bounds.emst; })
      .def_property_readonly("steiner", [](const PyBounds& b) { return b.report.bounds.steiner; })
      .def_property_readonly("capacity", [](const PyBounds& b) { return b.report.bounds.capacity; })
      .def_property_readonly("radial", [](const PyBounds& b) { return b.report.bounds.radial; })
      .def(
          "to_json", [](const PyBounds& b) { return study::bound_report_json(b.report); },
          "The JSON `relayfleet bound` prints, with what the limits prove when the scenario "
          "has them.")
      .def("to_dict",
           [](const PyBounds& b) { return json_value(study::bound_report_json(b.report)); })
      .def("__repr__", [](const PyBounds& b) {
        return "<Bounds: lower bound " + study::fixed(b.report.bounds.lower_bound, 1) + " m>";
      });

  m.def(
      "bound",
      [](const PyScenario& s) {
        py::gil_scoped_release release;
        return PyBounds{study::bound_report(s.scenario)};
      },
      py::arg("scenario"), "The lower bounds of `scenario` (`relayfleet bound`).");
}

}  // namespace relayfleet::python
