#include "python/ColumnTable.h"

#include <pybind11/numpy.h>

#include <algorithm>
#include <stdexcept>

namespace py = pybind11;

namespace tether::python {

template <typename T>
std::vector<T>& ColumnTable::values(std::string_view name, int width) {
  if (cursor_ == columns_.size()) columns_.push_back(Column{std::string(name), width, std::vector<T>{}});
  Column& column = columns_[cursor_++];
  if (column.name != name || column.width != width || !std::holds_alternative<std::vector<T>>(column.values)) {
    throw std::logic_error("ColumnTable: column '" + std::string(name) + "' appended out of order");
  }
  return std::get<std::vector<T>>(column.values);
}

void ColumnTable::append(std::string_view name, long value) { values<long>(name).push_back(value); }
void ColumnTable::append(std::string_view name, double value) { values<double>(name).push_back(value); }
void ColumnTable::append(std::string_view name, bool value) { values<bool>(name).push_back(value); }
void ColumnTable::append(std::string_view name, std::string_view text) {
  values<std::string>(name).emplace_back(text);
}
void ColumnTable::appendVector(std::string_view name, std::span<const double> numbers) {
  auto& column = values<double>(name, int(numbers.size()));
  column.insert(column.end(), numbers.begin(), numbers.end());
}

void ColumnTable::dropLines() {
  for (Column& column : columns_) std::visit([](auto& v) { v.clear(); }, column.values);
  cursor_ = 0;
}

long ColumnTable::lineCount() const {
  if (columns_.empty()) return 0;
  const Column& first = columns_.front();
  return std::visit([&](const auto& v) { return long(v.size()) / first.width; }, first.values);
}

namespace {

// A numpy array of shape (n,) or (n, width) holding a copy of the values.
template <typename T>
py::array numbers(const std::vector<T>& values, int width) {
  const py::ssize_t lines = py::ssize_t(values.size()) / width;
  py::array_t<T> array = width == 1 ? py::array_t<T>({lines}) : py::array_t<T>({lines, py::ssize_t(width)});
  std::copy(values.begin(), values.end(), array.mutable_data());
  return array;
}

py::array booleans(const std::vector<bool>& values) {
  py::array_t<bool> array({py::ssize_t(values.size())});
  std::copy(values.begin(), values.end(), array.mutable_data());
  return array;
}

// Text as numpy's fixed-width unicode (dtype '<U...'), as numpy.array(list_of_str) gives.
py::array texts(const std::vector<std::string>& values) {
  py::list list(values.size());
  for (size_t i = 0; i < values.size(); ++i) list[i] = py::str(values[i]);
  return py::module_::import("numpy").attr("array")(list, py::arg("dtype") = "str");
}

}  // namespace

py::dict ColumnTable::toArrays() const {
  py::dict arrays;
  for (const Column& column : columns_) {
    py::array array = std::visit(
        [&](const auto& v) -> py::array {
          using Values = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<Values, std::vector<bool>>) return booleans(v);
          else if constexpr (std::is_same_v<Values, std::vector<std::string>>) return texts(v);
          else return numbers(v, column.width);
        },
        column.values);
    arrays[py::str(column.name)] = array;
  }
  return arrays;
}

py::object ColumnTable::toFrameOrArrays(std::optional<bool> asFrame) const {
  const bool flat = std::all_of(columns_.begin(), columns_.end(), [](const Column& c) { return c.width == 1; });
  if (asFrame == false) return toArrays();
  if (!flat) throw std::logic_error("ColumnTable: a table with vector columns has no DataFrame form");
  py::object pandas;
  if (asFrame == true) {
    pandas = py::module_::import("pandas");  // ImportError, with pandas' own message, when missing
  } else {
    try {
      pandas = py::module_::import("pandas");
    } catch (const py::error_already_set& e) {
      if (!e.matches(PyExc_ImportError)) throw;
      return toArrays();
    }
  }
  return pandas.attr("DataFrame")(toArrays());
}

}  // namespace tether::python
