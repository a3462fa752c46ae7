#pragma once
// A table of named columns, filled line by line in C++ and handed to Python as numpy
// arrays: a dict of name -> array (shape (n,), or (n, width) for a column of vectors),
// or a pandas DataFrame when pandas is installed and every column is one number wide.
//
// Each line appends the same columns in the same order; the first line makes them.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <pybind11/pybind11.h>

namespace tether::python {

class ColumnTable {
 public:
  void beginLine() { cursor_ = 0; }
  void append(std::string_view name, long value);
  void append(std::string_view name, int value) { append(name, long(value)); }
  void append(std::string_view name, double value);
  void append(std::string_view name, bool value);
  void append(std::string_view name, std::string_view text);
  // One line of a column of vectors: width numbers (a position in 3D: 3).
  void appendVector(std::string_view name, std::span<const double> values);
  // Keeps the columns, drops their values: a table of zero lines that still has its names.
  void dropLines();

  long lineCount() const;
  // name -> numpy array.
  pybind11::dict toArrays() const;
  // asFrame true: a pandas DataFrame (ImportError without pandas); false: toArrays();
  // empty: a DataFrame when pandas can be imported, else toArrays().
  pybind11::object toFrameOrArrays(std::optional<bool> asFrame) const;

 private:
  struct Column {
    std::string name;
    int width = 1;
    std::variant<std::vector<long>, std::vector<double>, std::vector<bool>, std::vector<std::string>> values;
  };
  template <typename T>
  std::vector<T>& values(std::string_view name, int width = 1);

  std::vector<Column> columns_;  // in the order of a line
  size_t cursor_ = 0;            // the next column of the line being appended
};

}  // namespace tether::python
