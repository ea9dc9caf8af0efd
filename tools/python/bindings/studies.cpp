// Batch studies (docs/python.md, docs/batch.md): run_batch and read_results, the results table
// as records with the columns of results.csv.

#include <pybind11/stl.h>

#include <chrono>
#include <filesystem>
#include <future>
#include <thread>

#include "tools/python/bindings/bindings.hpp"
#include "tools/study/batch.hpp"
#include "tools/study/config.hpp"
#include "tools/study/results.hpp"
#include "tools/study/text.hpp"

namespace relayfleet::python {

namespace {

// Each row as a dict with the columns of results.csv, through the journal's own writer.
py::list row_records(const std::vector<study::ResultRow>& rows) {
  py::list out;
  for (const auto& row : rows) out.append(json_value(study::row_to_jsonl(row)));
  return out;
}

py::list batch(const std::string& path, const std::string& out, int threads,
               const std::string& shard_text, py::object progress) {
  const study::Shard shard = study::parse_shard(shard_text, "shard");
  const study::BatchConfig config = study::load_batch_config(path);
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  Callback callback(std::move(progress));
  study::BatchControl control;
  study::BatchHooks hooks;
  hooks.control = &control;
  if (!callback.empty())
    hooks.progress = [&callback](const study::BatchProgress& p) { callback(p); };
  hooks.replay = study::run_files_hook(config);

  // The batch runs on a thread of its own while this one, the caller's, wakes every 0.1 s to
  // look for a signal: a KeyboardInterrupt (Ctrl-C, or a notebook's stop button) asks the batch
  // to stop after the runs in progress, as the first SIGINT does on the command line, and is
  // raised once they are journalled. A rerun resumes.
  study::BatchSummary summary;
  std::exception_ptr failure;
  std::promise<void> finished;
  std::future<void> done = finished.get_future();
  std::thread worker;
  {
    py::gil_scoped_release release;
    worker = std::thread([&] {
      try {
        summary = study::run_batch(config, out, threads, shard, hooks);
      } catch (...) {
        failure = std::current_exception();
      }
      finished.set_value();
    });
  }
  std::optional<py::error_already_set> interrupt;
  for (;;) {
    {
      py::gil_scoped_release release;
      if (done.wait_for(std::chrono::milliseconds(100)) == std::future_status::ready) break;
    }
    if (!interrupt && PyErr_CheckSignals() != 0) {
      interrupt.emplace();  // takes the pending exception
      control.request_stop();
    }
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  if (interrupt) throw std::move(*interrupt);
  if (failure) std::rethrow_exception(failure);
  callback.rethrow();
  return row_records(summary.rows);
}

}  // namespace

void bind_studies(py::module_& m) {
  py::class_<study::BatchProgress>(m, "BatchProgress",
                                   "A batch's progress, handed to run_batch()'s progress after "
                                   "every run.")
      .def_readonly("done", &study::BatchProgress::done, "Runs finished in this call.")
      .def_readonly("todo", &study::BatchProgress::todo, "Runs this call has to do.")
      .def_readonly("skipped", &study::BatchProgress::skipped,
                    "Runs found finished in the journal (a resumed batch).")
      .def_readonly("elapsed", &study::BatchProgress::elapsed, "s since the start.")
      .def("__repr__", [](const study::BatchProgress& p) {
        return "<BatchProgress " + std::to_string(p.done) + "/" + std::to_string(p.todo) +
               " runs, " + study::fixed(p.elapsed, 1) + " s>";
      });

  m.def("_run_batch", &batch, py::arg("path"), py::arg("out"), py::arg("threads") = 0,
        py::arg("shard") = "1/1", py::arg("progress") = py::none());
  m.def(
      "_read_results",
      [](const std::vector<std::string>& folders) {
        std::vector<std::vector<study::ResultRow>> parts;
        std::vector<std::string> sources;
        for (const std::string& folder : folders) {
          sources.push_back((std::filesystem::path(folder) / "results.jsonl").string());
          parts.push_back(study::read_journal(sources.back()));
        }
        return row_records(study::merge_rows(parts, sources));
      },
      py::arg("folders"));
  m.def("_result_columns", [] { return study::result_columns(); });
}

}  // namespace relayfleet::python
