// Simulation, logs, summaries, the plan-vs-simulation check and replays (docs/python.md):
// simulate, SimLog, Summary, load_log, load_summary, check, render, render_still.

#include <pybind11/stl.h>

#include <optional>
#include <sstream>

#include "planner/io/fields.hpp"
#include "planner/io/hashes.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/text_file.hpp"
#include "render/io/options_io.hpp"
#include "render/replay.hpp"
#include "sim/check.hpp"
#include "sim/io/config_io.hpp"
#include "sim/io/log_jsonl.hpp"
#include "sim/simulate.hpp"
#include "tools/python/bindings/bindings.hpp"
#include "tools/study/pipeline.hpp"
#include "tools/study/run_files.hpp"
#include "tools/study/text.hpp"

namespace relayfleet::python {

namespace {

py::list event_records(const std::vector<sim::SimEvent>& events) {
  py::list out;
  for (const sim::SimEvent& e : events) {
    py::dict d;
    d["t"] = e.t;
    d["t_start"] = e.t_start;
    d["robot"] = e.robot;
    d["kind"] = e.kind;
    d["packages"] = e.packages;
    d["relay"] = e.relay;
    d["x"] = e.pos.x;
    d["y"] = e.pos.y;
    d["action"] = e.action;
    d["violation"] = e.violation;
    d["message"] = e.message;
    out.append(d);
  }
  return out;
}

py::dict config_dict(const sim::SimConfig& c) {
  py::dict d;
  for (const sim::io::SimNumberKey& k : sim::io::sim_number_keys()) d[k.key] = c.*k.member;
  d["collisions"] = c.collisions;
  d["fixed_steps"] = c.fixed_steps;
  return d;
}

// (samples,) times, (samples, robots, 2) positions, (samples, robots) loads.
py::array_t<double> pose_times(const std::vector<sim::PoseSample>& poses) {
  std::vector<double> t;
  for (const auto& p : poses) t.push_back(p.t);
  return numbers_array(t);
}

py::array_t<double> pose_positions(const sim::SimLog& log) {
  const auto n = static_cast<py::ssize_t>(log.poses.size());
  const auto robots = static_cast<py::ssize_t>(log.robots);
  py::array_t<double> a({n, robots, py::ssize_t{2}});
  auto w = a.mutable_unchecked<3>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& pos = log.poses[static_cast<std::size_t>(i)].pos;
    for (py::ssize_t r = 0; r < robots && r < static_cast<py::ssize_t>(pos.size()); ++r) {
      w(i, r, 0) = pos[static_cast<std::size_t>(r)].x;
      w(i, r, 1) = pos[static_cast<std::size_t>(r)].y;
    }
  }
  return a;
}

py::array_t<long long> pose_loads(const sim::SimLog& log) {
  const auto n = static_cast<py::ssize_t>(log.poses.size());
  const auto robots = static_cast<py::ssize_t>(log.robots);
  py::array_t<long long> a({n, robots});
  auto w = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& load = log.poses[static_cast<std::size_t>(i)].load;
    for (py::ssize_t r = 0; r < robots && r < static_cast<py::ssize_t>(load.size()); ++r) {
      w(i, r) = load[static_cast<std::size_t>(r)];
    }
  }
  return a;
}

std::string summary_repr(const sim::SimSummary& s) {
  std::ostringstream out;
  out << "<Summary " << s.method << ": " << study::fixed(s.fleet_distance, 1) << " m, makespan "
      << study::fixed(s.makespan, 1) << " s, " << s.delivered << "/" << s.packages << " delivered, "
      << s.violations << " violation" << (s.violations == 1 ? "" : "s") << ">";
  return out.str();
}

// Keyword arguments read as a mapping of a file with `keys` (the sim:, check: or render:
// section), so that each is checked, and worded when wrong, as it is there.
template <class Read>
auto read_section(const py::kwargs& kwargs, const char* call, std::vector<std::string> keys,
                  Read read) {
  const io::Document doc = to_document(kwargs, call);
  const io::Fields f(doc, doc.root, "", std::move(keys));
  return read(f);
}

PySimLog run_simulation(const PyScenario& s, const PyPlan& p, std::optional<FilePath> log_file,
                        bool keep_poses, const py::kwargs& options) {
  const sim::SimConfig config =
      read_section(options, "simulate()", sim::io::sim_config_keys(),
                   [](const io::Fields& f) { return sim::io::sim_config_from(f); });
  PySimLog out;
  py::gil_scoped_release release;
  study::require_simulable(s.scenario, name_or(s.source, "the scenario"), p.plan,
                           name_or(p.source, "the plan"));
  if (log_file) {
    // As `relayfleet sim`: poses go to the file as they are taken.
    sim::io::LogFileWriter writer(*log_file, sim::io::log_header(s.scenario, p.plan, config));
    out.log =
        sim::io::stamped(sim::simulate(s.scenario, p.plan, config, &writer), s.scenario, p.plan);
    writer.finish(out.log.summary);
    out.source = log_file->text;
  } else if (keep_poses) {
    out.log = sim::io::stamped(sim::simulate(s.scenario, p.plan, config), s.scenario, p.plan);
  } else {
    sim::DropLines drop;
    out.log =
        sim::io::stamped(sim::simulate(s.scenario, p.plan, config, &drop), s.scenario, p.plan);
  }
  return out;
}

const sim::SimSummary& summary_of(py::handle run, std::string* source) {
  if (py::isinstance<PySimLog>(run)) {
    const auto& log = run.cast<const PySimLog&>();
    *source = name_or(log.source, "the log");
    return log.log.summary;
  }
  if (!py::isinstance<PySummary>(run)) {
    throw py::type_error("run must be a SimLog or a Summary, got a " +
                         py::str(py::type::handle_of(run).attr("__name__")).cast<std::string>());
  }
  const auto& summary = run.cast<const PySummary&>();
  *source = name_or(summary.source, "the summary");
  return summary.summary;
}

struct PyCheck {
  sim::CheckReport report;
};

py::list check_records(const sim::CheckReport& report) {
  py::list out;
  for (const sim::CheckRow& r : report.rows) {
    py::dict d;
    d["quantity"] = r.quantity;
    d["planned"] = r.planned;
    d["simulated"] = r.simulated;
    d["difference_pct"] = r.difference_pct;
    d["limit"] = r.limit;
    d["ok"] = r.ok;
    out.append(d);
  }
  return out;
}

py::dict check_dict(const PyCheck& c) {
  py::dict d;
  d["passed"] = c.report.passed;
  d["rows"] = check_records(c.report);
  return d;
}

/// A frame drawn, for render()'s progress callable.
struct RenderProgress {
  int frame = 0;  // 1 .. total
  int total = 0;
};

// The render options of render() and render_still(), as a file's render: section gives them
// (whose `enabled` says whether a run writes replays at all, so it is no option here).
render::RenderOptions render_options(const py::kwargs& options, const char* call) {
  if (options.contains("enabled")) {
    throw InputError({call, 0, 0, "enabled"},
                     "applies to a run or batch file's render: section only");
  }
  return read_section(options, call, render::io::render_keys(), [](const io::Fields& f) {
    return render::io::render_settings_from(f).options;
  });
}

// The inputs of a replay must belong together, and the log must hold its poses.
void require_renderable(const PyScenario& s, const PyPlan& p, const PySimLog& l) {
  const std::string scenario = name_or(s.source, "the scenario");
  const std::string plan = name_or(p.source, "the plan");
  const std::string log = name_or(l.source, "the log");
  io::require_plan_for(s.scenario, scenario, p.plan, plan);
  render::check_log_matches(
      s.scenario, p.plan, l.log,
      {io::scenario_hash(s.scenario), io::plan_hash(p.plan), log, scenario, plan});
  if (l.log.poses.empty()) {
    throw InputError({log, 0, 0, "poses"},
                     "the log holds no pose samples to draw: simulate() with log_file= keeps "
                     "them in that file (load_log reads it) and with keep_poses=False keeps none");
  }
}

}  // namespace

void bind_runs(py::module_& m) {
  py::class_<PySummary>(m, "Summary",
                        "What a simulation measured (docs/simulator.md): odometry in m, times "
                        "in s, packages delivered and violations.")
      .def_property_readonly(
          "fleet_distance", [](const PySummary& s) { return s.summary.fleet_distance; },
          "m, odometry summed over the robots.")
      .def_property_readonly(
          "makespan", [](const PySummary& s) { return s.summary.makespan; },
          "s, the end of the last delivery.")
      .def_property_readonly("delivered", [](const PySummary& s) { return s.summary.delivered; })
      .def_property_readonly("packages", [](const PySummary& s) { return s.summary.packages; })
      .def_property_readonly("violations", [](const PySummary& s) { return s.summary.violations; })
      .def_property_readonly(
          "violation_kinds", [](const PySummary& s) { return s.summary.violation_kinds; },
          "Violations counted by kind, e.g. {'over-capacity': 2}.")
      .def_property_readonly(
          "robot_distance",
          [](const PySummary& s) { return numbers_array(s.summary.robot_distance); },
          "(robots,) array, m, odometry per robot.")
      .def_property_readonly(
          "sim_seconds", [](const PySummary& s) { return s.summary.sim_seconds; },
          "s of simulated time at the end.")
      .def_property_readonly(
          "steps", [](const PySummary& s) { return s.summary.steps; },
          "Box2D steps taken (0: event to event).")
      .def_property_readonly(
          "late", [](const PySummary& s) { return s.summary.late; },
          "Packages delivered after the deadline.")
      .def_property_readonly(
          "undelivered", [](const PySummary& s) { return s.summary.undelivered; },
          "Packages not at their goal at the end (scenarios with limits).")
      .def_property_readonly("method", [](const PySummary& s) { return s.summary.method; })
      .def(
          "to_json", [](const PySummary& s) { return sim::io::summary_to_json(s.summary); },
          "The summary JSON, the bytes `relayfleet sim --summary` writes.")
      .def("to_dict",
           [](const PySummary& s) { return json_value(sim::io::summary_to_json(s.summary)); })
      .def(
          "write",
          [](const PySummary& s, const FilePath& path) {
            sim::io::save_summary_file(path, s.summary);
          },
          py::arg("path"), "Writes the summary JSON to `path`, whole or not at all.")
      .def(py::pickle(
          [](const PySummary& s) {
            return py::make_tuple(sim::io::summary_to_json(s.summary), s.source);
          },
          [](const py::tuple& t) {
            const std::string source = t[1].cast<std::string>();
            return PySummary{
                sim::io::summary_from_doc(io::parse_json(t[0].cast<std::string>(), source)),
                source};
          }))
      .def("__repr__", [](const PySummary& s) { return summary_repr(s.summary); });

  py::class_<PySimLog>(m, "SimLog",
                       "A simulation's log (docs/simulator.md): events as records, poses as "
                       "NumPy arrays and the summary.")
      .def_property_readonly("summary",
                             [](const PySimLog& l) {
                               return PySummary{l.log.summary, l.source};
                             })
      .def_property_readonly("method", [](const PySimLog& l) { return l.log.method; })
      .def_property_readonly(
          "config", [](const PySimLog& l) { return config_dict(l.log.config); },
          "The simulator settings of the run (docs/simulator.md).")
      .def_property_readonly(
          "events", [](const PySimLog& l) { return event_records(l.log.events); },
          "Every event in time order as a record (a dict): t and t_start (s), robot, kind "
          "('pickup', 'deposit', 'deliver', 'wait', 'finish', 'violation'), packages, relay, "
          "x and y (m), action, and for violations violation and message.")
      .def_property_readonly(
          "times", [](const PySimLog& l) { return pose_times(l.log.poses); },
          "(samples,) array, s: when the poses were sampled.")
      .def_property_readonly(
          "positions", [](const PySimLog& l) { return pose_positions(l.log); },
          "(samples, robots, 2) array, m: every robot's position.")
      .def_property_readonly(
          "loads", [](const PySimLog& l) { return pose_loads(l.log); },
          "(samples, robots) int array: packages each robot carries.")
      .def_property_readonly(
          "poses",
          [](const PySimLog& l) {
            py::dict d;
            d["t"] = pose_times(l.log.poses);
            d["pos"] = pose_positions(l.log);
            d["load"] = pose_loads(l.log);
            return d;
          },
          "The three pose arrays under the keys of the log's pose lines: 't' (times), 'pos' "
          "(positions) and 'load' (loads).")
      .def_property_readonly(
          "source", [](const PySimLog& l) { return l.source; },
          "The log file it was read from or written to ('' when in memory).")
      .def(
          "to_jsonl", [](const PySimLog& l) { return sim::io::log_to_jsonl(l.log); },
          "The log as JSON Lines, the bytes `relayfleet sim` writes (with the poses it holds).")
      .def(
          "write",
          [](const PySimLog& l, const FilePath& path) { sim::io::save_log_file(path, l.log); },
          py::arg("path"), "Writes the log as JSON Lines to `path`, whole or not at all.")
      .def(py::pickle(
          [](const PySimLog& l) { return py::make_tuple(sim::io::log_to_jsonl(l.log), l.source); },
          [](const py::tuple& t) {
            const std::string source = t[1].cast<std::string>();
            return PySimLog{sim::io::log_from_jsonl(t[0].cast<std::string>(), source), source};
          }))
      .def("__repr__", [](const PySimLog& l) {
        return "<SimLog " + l.log.method + ": " + std::to_string(l.log.events.size()) +
               " events, " + std::to_string(l.log.poses.size()) + " pose samples; " +
               summary_repr(l.log.summary) + ">";
      });

  m.def("simulate", &run_simulation, py::arg("scenario"), py::arg("plan"), py::kw_only(),
        py::arg("log_file") = py::none(), py::arg("keep_poses") = true,
        "Executes `plan` on `scenario` in the Box2D world, as `relayfleet sim` does: the same "
        "inputs and settings give the same log, byte for byte.\n\n"
        "log_file: also write the log there as JSON Lines while the run goes, keeping the "
        "poses out of memory (the returned log then has events and summary only).\n"
        "keep_poses: False drops the pose samples (for runs that need the summary only).\n"
        "**options: the simulator's settings, as a file's sim: section names them (dt in s, "
        "robot_radius in m, max_acceleration in m/s^2, collisions, fixed_steps, ...; "
        "docs/simulator.md).\n\n"
        "Violations are events and counts in the summary, not exceptions. The GIL is released "
        "while the simulation runs.");

  m.def(
      "load_log",
      [](const FilePath& path) {
        return PySimLog{sim::io::load_log_file(path), path.text};
      },
      py::arg("path"), "Reads a log written by `relayfleet sim` or simulate(log_file=...).");
  m.def(
      "load_summary",
      [](const FilePath& path) {
        return PySummary{sim::io::load_summary_file(path), path.text};
      },
      py::arg("path"), "Reads a summary JSON file.");

  py::class_<PyCheck>(m, "CheckReport",
                      "The plan-vs-simulation check (`relayfleet check`): `passed`, and `rows` "
                      "as records (quantity, planned, simulated, difference_pct, limit, ok).")
      .def_property_readonly("passed", [](const PyCheck& c) { return c.report.passed; })
      .def_property_readonly("rows", [](const PyCheck& c) { return check_records(c.report); })
      .def_property_readonly(
          "text", [](const PyCheck& c) { return sim::format_check_report(c.report); },
          "The table `relayfleet check` prints.")
      .def("to_dict", &check_dict, "{'passed': ..., 'rows': [...]}.")
      .def(
          "to_json", [](const PyCheck& c) { return json_text(check_dict(c)); },
          "to_dict() as JSON text.")
      .def("__repr__", [](const PyCheck& c) {
        std::size_t failed = 0;
        for (const auto& r : c.report.rows) failed += r.ok ? 0 : 1;
        return c.report.passed
                   ? std::string("<CheckReport: passed>")
                   : "<CheckReport: FAILED, " + std::to_string(failed) + " of " +
                         std::to_string(c.report.rows.size()) + " rows out of tolerance>";
      });

  m.def(
      "check",
      [](const PyPlan& p, py::handle run, const py::kwargs& tolerances) {
        const sim::CheckTolerances tol =
            read_section(tolerances, "check()", sim::io::check_keys(),
                         [](const io::Fields& f) { return sim::io::check_tolerances_from(f); });
        std::string source;
        const sim::SimSummary& summary = summary_of(run, &source);
        sim::io::require_summary_for(p.plan, name_or(p.source, "the plan"), summary, source);
        return PyCheck{sim::check_run(p.plan, summary, tol)};
      },
      py::arg("plan"), py::arg("run"),
      "Compares a simulation (`run`: a SimLog or a Summary) with the plan's predictions, as "
      "`relayfleet check` does. Keywords tol_distance and tol_makespan are relative "
      "tolerances (both 0.01 unless given). A failed check is a report with passed False, "
      "not an exception; a run of another plan raises InputError naming both.");

  py::class_<RenderProgress>(m, "RenderProgress", "A frame drawn, for render()'s progress.")
      .def_readonly("frame", &RenderProgress::frame, "The frame just drawn, from 1.")
      .def_readonly("total", &RenderProgress::total, "Frames in the replay.")
      .def("__repr__", [](const RenderProgress& r) {
        return "<RenderProgress frame " + std::to_string(r.frame) + "/" + std::to_string(r.total) +
               ">";
      });

  m.def(
      "render",
      [](const PyScenario& s, const PyPlan& p, const PySimLog& l, const FilePath& path,
         std::optional<FilePath> still, std::optional<FilePath> frames_dir,
         py::object progress, const py::kwargs& options) {
        render::RenderOptions o = render_options(options, "render()");
        if (frames_dir) o.frames_dir = frames_dir->text;
        Callback callback(std::move(progress));
        {
          py::gil_scoped_release release;
          study::require_writable(path, "path");
          if (still) study::require_writable(*still, "still");
          require_renderable(s, p, l);
          render::ProgressFn frames;
          if (!callback.empty()) {
            frames = [&callback](int frame, int total) { callback(RenderProgress{frame, total}); };
          }
          render::render_replay(s.scenario, p.plan, l.log, o, path, frames);
          if (still) render::render_still(s.scenario, p.plan, l.log, o, *still);
        }
        callback.rethrow();
      },
      py::arg("scenario"), py::arg("plan"), py::arg("log"), py::arg("path"), py::kw_only(),
      py::arg("still") = py::none(), py::arg("frames_dir") = py::none(),
      py::arg("progress") = py::none(),
      "Renders a logged run as an H.264 MP4 at `path`, as `relayfleet render` does "
      "(docs/renderer.md), off-screen.\n\n"
      "still: also write the summary still there as PNG.\n"
      "frames_dir: also write every frame there as PNG.\n"
      "progress: called with a RenderProgress after every frame.\n"
      "**options: as a file's render: section names them: width and height (px, even), fps, "
      "playback_speed (sim s per video s, 0 = auto), trail_seconds (s), hold_seconds (s), "
      "msaa.\n\nThe GIL is released while frames are drawn and encoded.");

  m.def(
      "render_still",
      [](const PyScenario& s, const PyPlan& p, const PySimLog& l, const FilePath& path,
         const py::kwargs& options) {
        const render::RenderOptions o = render_options(options, "render_still()");
        py::gil_scoped_release release;
        study::require_writable(path, "path");
        require_renderable(s, p, l);
        render::render_still(s.scenario, p.plan, l.log, o, path);
      },
      py::arg("scenario"), py::arg("plan"), py::arg("log"), py::arg("path"),
      "Writes the summary still of a logged run (the final state and every robot's path) as "
      "PNG at `path`; options as render()'s.");
}

}  // namespace relayfleet::python
