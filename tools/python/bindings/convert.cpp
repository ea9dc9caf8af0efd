// Python values to documents and the libraries' values to Python (bindings.hpp).

#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <utility>
#include <variant>

#include "planner/core/error.hpp"
#include "tools/python/bindings/bindings.hpp"

namespace relayfleet::python {

namespace {

std::string type_name(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

io::DocNode to_node(py::handle value, const std::string& file, const std::string& path) {
  io::DocNode node;
  if (value.is_none()) return node;  // kNull
  if (py::isinstance<py::bool_>(value)) {
    node.kind = io::DocKind::kBool;
    node.boolean = value.cast<bool>();
    node.text = node.boolean ? "true" : "false";
    return node;
  }
  if (py::isinstance<py::int_>(value)) {
    // The digits as written, so that seeds and hashes up to 2^64 - 1 stay exact (Value::uint64).
    node.kind = io::DocKind::kNumber;
    node.text = py::str(value).cast<std::string>();
    node.number = value.cast<double>();
    return node;
  }
  if (py::isinstance<py::float_>(value)) {
    node.kind = io::DocKind::kNumber;
    node.number = value.cast<double>();
    node.text = py::repr(value).cast<std::string>();
    return node;
  }
  if (py::isinstance<py::str>(value)) {
    node.kind = io::DocKind::kString;
    node.quoted = true;  // never read as a number or a boolean, as a quoted string in a file
    node.text = value.cast<std::string>();
    return node;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    node.kind = io::DocKind::kArray;
    std::size_t i = 0;
    for (const auto item : value)
      node.items.push_back(to_node(item, file, io::index_key(path, i++)));
    return node;
  }
  if (py::isinstance<py::dict>(value) ||
      py::isinstance(value, py::module_::import("collections.abc").attr("Mapping"))) {
    node.kind = io::DocKind::kObject;
    for (const auto item : value.attr("items")()) {
      const auto pair = item.cast<py::tuple>();
      if (!py::isinstance<py::str>(pair[0])) {
        throw InputError({file, 0, 0, path}, "expected string keys, got the key " +
                                                 py::repr(pair[0]).cast<std::string>());
      }
      const std::string key = pair[0].cast<std::string>();
      node.members.emplace_back(key, to_node(pair[1], file, io::join_key(path, key)));
      node.key_marks.emplace_back(0, 0);
    }
    return node;
  }
  if (py::hasattr(value, "tolist")) return to_node(value.attr("tolist")(), file, path);
  throw InputError(
      {file, 0, 0, path},
      "expected a number, a string, a boolean, a list or a mapping, got a " + type_name(value));
}

}  // namespace

io::Document to_document(py::handle value, const std::string& file) {
  io::Document doc;
  doc.file = file;
  doc.root = to_node(value, file, "");
  return doc;
}

py::object json_value(const std::string& json) {
  return py::module_::import("json").attr("loads")(json);
}

std::string json_text(py::handle value) {
  return py::module_::import("json")
             .attr("dumps")(value, py::arg("indent") = 2)
             .cast<std::string>() +
         "\n";
}

py::array_t<double> points_array(const std::vector<Vec2>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = points[i].x;
    w(static_cast<py::ssize_t>(i), 1) = points[i].y;
  }
  return a;
}

py::array_t<double> numbers_array(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  auto w = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < values.size(); ++i) w(static_cast<py::ssize_t>(i)) = values[i];
  return a;
}

py::array_t<long long> integers_array(const std::vector<int>& values) {
  py::array_t<long long> a(static_cast<py::ssize_t>(values.size()));
  auto w = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < values.size(); ++i) w(static_cast<py::ssize_t>(i)) = values[i];
  return a;
}

py::object optional_point(const std::optional<Vec2>& point) {
  if (!point) return py::none();
  return py::make_tuple(point->x, point->y);
}

std::string name_or(const std::string& source, const char* fallback) {
  return source.empty() ? fallback : source;
}

py::object param_object(const ParamValue& value) {
  return std::visit([](const auto& v) -> py::object { return py::cast(v); }, value);
}

py::dict params_dict(const ParamList& params) {
  py::dict d;
  for (const auto& [key, value] : params) d[py::str(key)] = param_object(value);
  return d;
}

Callback::Callback(py::object fn) : fn_(std::move(fn)) {
  if (!fn_.is_none() && !PyCallable_Check(fn_.ptr())) {
    throw py::type_error("progress must be a callable or None, got a " + type_name(fn_));
  }
}

void Callback::rethrow() {
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace relayfleet::python
