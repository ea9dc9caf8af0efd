#pragma once
// The Python module's compiled part, `relayfleet._relayfleet` (docs/python.md): the objects it
// hands out, the conversions between Python values and the libraries' types, and one binding
// function per area. Like the command line, it is a thin layer: every file is read and written,
// every value checked and every error worded by the libraries.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "planner/core/param_value.hpp"
#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/io/doc.hpp"
#include "planner/world/world.hpp"
#include "sim/log.hpp"

namespace relayfleet::python {

namespace py = pybind11;

/// A file path as given from Python: a str or an os.PathLike such as pathlib.Path.
struct FilePath {
  std::string text;
  operator const std::string&() const { return text; }  // NOLINT: a path is its text
};

// The objects Python sees. Each is immutable from Python, so threads may share them. `source`
// names where it came from in error messages (a file as the user gave it, or "a Python dict").

/// A world and the document it was read from, which locates the errors found when sampling.
struct PyWorld {
  world::World world;
  std::shared_ptr<const io::Document> doc;
  std::string file;  // the world YAML ("" for a world made from a dict)
};

struct PyScenario {
  Scenario scenario;
  std::string source;      // the scenario JSON or world YAML, or what made it
  std::string world_file;  // the world YAML it was sampled from ("" = none), recorded by plans
  std::shared_ptr<const io::Document> doc;  // the document it was read or sampled from, if any
};

struct PyPlan {
  Plan plan;
  std::string source;
};

struct PySimLog {
  sim::SimLog log;
  std::string source;
};

struct PySummary {
  sim::SimSummary summary;
  std::string source;
};

// convert.cpp

/// A Python value as a document, read by the same readers as a file: a mapping (its keys must be
/// strings), a list or tuple, a bool, an int, a float, a str, None, or anything with `tolist()`
/// (NumPy arrays and scalars). `file` names it in error messages ("plan()", "a Python dict").
/// InputError at the key path of a value of another type.
io::Document to_document(py::handle value, const std::string& file);

/// The Python value of a JSON text (json.loads), for to_dict().
py::object json_value(const std::string& json);
/// Python values as JSON text (json.dumps, indented, ending in a newline), for the to_json() of
/// reports that have no file format of their own.
std::string json_text(py::handle value);

/// Points as an (n, 2) float array, m.
py::array_t<double> points_array(const std::vector<Vec2>& points);
py::array_t<double> numbers_array(const std::vector<double>& values);
py::array_t<long long> integers_array(const std::vector<int>& values);
/// (x, y) or None.
py::object optional_point(const std::optional<Vec2>& point);

/// How an object is named in error messages: its source, else `fallback` ("the plan").
std::string name_or(const std::string& source, const char* fallback);

/// A method parameter as a Python bool, int, float or str.
py::object param_object(const ParamValue& value);
/// Parameters as a dict, in declaration order.
py::dict params_dict(const ParamList& params);

// errors.cpp

/// The module's exception classes and the translation of the libraries' exceptions to them
/// (docs/python.md, "Errors").
void bind_errors(py::module_& m);

/// A Python callable that C++ code running without the GIL reports to. Each call takes the GIL;
/// the first exception the callable raises is kept, later reports are dropped, and rethrow()
/// raises it once the C++ call is over (with the GIL held). None: every report is dropped.
class Callback {
 public:
  explicit Callback(py::object fn);
  bool empty() const { return fn_.is_none(); }
  /// Calls the callable with `report` converted to Python.
  template <class Report>
  void operator()(const Report& report) {
    if (empty()) return;
    py::gil_scoped_acquire gil;
    if (error_) return;
    try {
      fn_(py::cast(report));
    } catch (py::error_already_set&) {
      error_ = std::current_exception();
    }
  }
  void rethrow();

 private:
  py::object fn_;
  std::exception_ptr error_;
};

// One binding function per area.
void bind_scenarios(py::module_& m);  // worlds, sampling, scenarios
void bind_plans(py::module_& m);      // methods, plan, validate, bound
void bind_runs(py::module_& m);       // simulate, logs, summaries, check, render
void bind_studies(py::module_& m);    // batch files and results tables

}  // namespace relayfleet::python

namespace pybind11::detail {

/// str and os.PathLike (not bytes) to FilePath, through os.fspath.
template <>
struct type_caster<relayfleet::python::FilePath> {
  PYBIND11_TYPE_CASTER(relayfleet::python::FilePath, const_name("str | os.PathLike"));
  bool load(handle src, bool /*convert*/) {
    PyObject* fs = PyOS_FSPath(src.ptr());
    if (fs == nullptr) {
      PyErr_Clear();
      return false;
    }
    const object text = reinterpret_steal<object>(fs);
    if (!PyUnicode_Check(text.ptr())) return false;
    value.text = text.cast<std::string>();
    return true;
  }
  static handle cast(const relayfleet::python::FilePath& path, return_value_policy, handle) {
    return pybind11::str(path.text).release();
  }
};

}  // namespace pybind11::detail
