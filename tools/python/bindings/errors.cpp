// The module's exceptions (docs/python.md, "Errors"): the command line's exit-code classes as
// exception classes, with the command line's messages. Bad input (exit 2) is InputError, which
// carries the file, line, column and key; an output that cannot be written (a full disk, a
// batch folder in use) is OutputError, a replay that cannot be encoded RenderError, anything
// else InternalError (exit 1). Expected outcomes are values, never exceptions.

#include "planner/core/error.hpp"
#include "render/video.hpp"
#include "tools/python/bindings/bindings.hpp"
#include "tools/study/batch.hpp"
#include "tools/study/results.hpp"

namespace relayfleet::python {

namespace {

// The classes, created once by bind_errors and alive as long as the module.
PyObject* g_error = nullptr;
PyObject* g_input_error = nullptr;
PyObject* g_output_error = nullptr;
PyObject* g_folder_busy_error = nullptr;
PyObject* g_render_error = nullptr;
PyObject* g_internal_error = nullptr;

PyObject* new_class(py::module_& m, const char* name, py::handle bases, int exit_code,
                    const char* doc) {
  const std::string qualified = std::string("relayfleet.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (cls == nullptr) throw py::error_already_set();
  py::handle h(cls);
  h.attr("exit_code") = exit_code;
  m.add_object(name, h);  // the module takes its own reference; ours lives as long
  return cls;
}

void raise(PyObject* cls, const char* message) { PyErr_SetString(cls, message); }

void raise_input_error(const InputError& e) {
  py::object instance = py::reinterpret_borrow<py::object>(g_input_error)(e.what());
  const InputLocation& w = e.where();
  instance.attr("file") = w.file;
  instance.attr("line") = w.line;
  instance.attr("column") = w.column;
  instance.attr("key") = w.key;
  instance.attr("detail") = e.detail();
  PyErr_SetObject(g_input_error, instance.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  g_error = new_class(m, "Error", PyExc_Exception, 1,
                      "Base of every relayfleet error. `exit_code` is the command line's exit "
                      "code for the same failure: 2 for bad input, 1 otherwise.");
  g_input_error = new_class(
      m, "InputError", py::make_tuple(py::handle(g_error), py::handle(PyExc_ValueError)), 2,
      "Bad input: a file, argument or scenario that cannot be used as given (the command "
      "line's exit code 2). The message is the command line's; `file`, `line`, `column` "
      "(1-based, 0 = unknown), `key` (the key path, e.g. 'robots.count') and `detail` (what "
      "was expected) say where and why.");
  g_output_error = new_class(
      m, "OutputError", py::make_tuple(py::handle(g_error), py::handle(PyExc_OSError)), 1,
      "An output that cannot be written (disk full, file too large, a read-only folder). The "
      "same call succeeds once the cause is gone; a batch then resumes where it stopped.");
  g_folder_busy_error =
      new_class(m, "FolderBusyError", py::make_tuple(py::handle(g_output_error)), 1,
                "Another batch holds the output folder; the message names its process and host.");
  g_render_error = new_class(
      m, "RenderError", py::make_tuple(py::handle(g_error), py::handle(PyExc_RuntimeError)), 1,
      "A replay that could not be drawn or encoded (ffmpeg missing or failing, OSMesa).");
  g_internal_error = new_class(
      m, "InternalError", py::make_tuple(py::handle(g_error), py::handle(PyExc_RuntimeError)), 1,
      "An unexpected failure inside relayfleet (the command line's 'internal error', exit 1).");

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::error_already_set&) {
      throw;  // a Python exception (from a progress callback) goes on as it is
    } catch (const py::builtin_exception&) {
      throw;  // pybind11's own (a wrong argument type, ...): TypeError and friends
    } catch (const std::bad_alloc&) {
      throw;  // MemoryError
    } catch (const InputError& e) {
      raise_input_error(e);
    } catch (const study::FolderBusyError& e) {
      raise(g_folder_busy_error, e.what());
    } catch (const study::OutputError& e) {
      raise(g_output_error, e.what());
    } catch (const render::RenderError& e) {
      raise(g_render_error, e.what());
    } catch (const std::exception& e) {
      raise(g_internal_error, e.what());
    }
  });
}

}  // namespace relayfleet::python
