#pragma once
// Reading a JSON object field by field, with an error that names the file and the field
// for anything that is missing, of the wrong type or out of range, and for any field
// the reader did not ask for (a typo such as "inverse_mas" is an error, not a silent
// default).

#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>

#include "physics/math/Space.h"
#include "physics/scene/SceneError.h"

namespace tether {

class JsonFields {
 public:
  // Throws unless value is a JSON object.
  JsonFields(const nlohmann::json& value, std::string file, std::string path);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::string fieldPath(const std::string& key) const;  // "bodies[2]" + "mass"

  bool has(const std::string& key) const;
  // The raw value (marked as read), or nullptr when absent.
  const nlohmann::json* find(const std::string& key);
  const nlohmann::json& require(const std::string& key, const std::string& expected);

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  [[noreturn]] void failValue(const std::string& key, const std::string& expected,
                              const nlohmann::json& got) const;
  // "missing; expected ..." when the field is absent, else "expected ..., got ...".
  [[noreturn]] void failExpected(const std::string& key, const std::string& expected);

  std::optional<double> number(const std::string& key);            // any finite number
  std::optional<double> positive(const std::string& key);          // > 0
  std::optional<double> nonNegative(const std::string& key);       // >= 0
  std::optional<double> inRange(const std::string& key, double lo, double hi);
  std::optional<int> integer(const std::string& key, int minimum, int maximum = 1'000'000'000);
  std::optional<bool> boolean(const std::string& key);
  std::optional<std::string> string(const std::string& key);      // non-empty

  // A vector of exactly D finite numbers.
  template <int D>
  std::optional<typename Space<D>::Vec> vector(const std::string& key);
  // Like vector(), and every component > 0.
  template <int D>
  std::optional<typename Space<D>::Vec> positiveVector(const std::string& key);

  JsonFields object(const std::string& key);  // required nested object

  // Throws for the first field nobody read.
  void rejectUnknownFields() const;

 private:
  const nlohmann::json& value_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

// A short rendering of a JSON value for error messages.
std::string describeJson(const nlohmann::json& value);

}  // namespace tether
