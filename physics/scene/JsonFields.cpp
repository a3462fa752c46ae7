#include "physics/scene/JsonFields.h"

#include <cmath>
#include <cstdio>

namespace tether {

std::string describeJson(const nlohmann::json& value) {
  // Never the whole of a large value: a message is one short line.
  if (value.is_array() && value.size() > 8) return "an array of " + std::to_string(value.size()) + " values";
  if (value.is_object() && value.size() > 8) return "an object of " + std::to_string(value.size()) + " fields";
  if (value.is_null()) return "null";
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

JsonFields::JsonFields(const nlohmann::json& value, std::string file, std::string path)
    : value_(value), file_(std::move(file)), path_(std::move(path)) {
  if (!value_.is_object()) {
    throw SceneError(file_, path_.empty() ? "(top level)" : path_,
                     "expected a JSON object {...}, got " + describeJson(value_));
  }
}

std::string JsonFields::fieldPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool JsonFields::has(const std::string& key) const { return value_.contains(key); }

const nlohmann::json* JsonFields::find(const std::string& key) {
  auto it = value_.find(key);
  if (it == value_.end()) return nullptr;
  read_.insert(key);
  return &*it;
}

const nlohmann::json& JsonFields::require(const std::string& key, const std::string& expected) {
  const nlohmann::json* value = find(key);
  if (!value) fail(key, "missing; expected " + expected);
  return *value;
}

void JsonFields::fail(const std::string& key, const std::string& problem) const {
  throw SceneError(file_, key.empty() ? path_ : fieldPath(key), problem);
}

void JsonFields::failValue(const std::string& key, const std::string& expected,
                           const nlohmann::json& got) const {
  fail(key, "expected " + expected + ", got " + describeJson(got));
}

void JsonFields::failExpected(const std::string& key, const std::string& expected) {
  const nlohmann::json* value = find(key);
  if (!value) fail(key, "missing; expected " + expected);
  failValue(key, expected, *value);
}

std::optional<double> JsonFields::number(const std::string& key) {
  const nlohmann::json* value = find(key);
  if (!value) return std::nullopt;
  if (!value->is_number()) failValue(key, "a number", *value);
  const double x = value->get<double>();
  if (!std::isfinite(x)) failValue(key, "a finite number", *value);
  return x;
}

std::optional<double> JsonFields::positive(const std::string& key) {
  auto x = number(key);
  if (x && !(*x > 0.0)) failValue(key, "a positive number", *find(key));
  return x;
}

std::optional<double> JsonFields::nonNegative(const std::string& key) {
  auto x = number(key);
  if (x && !(*x >= 0.0)) failValue(key, "a number >= 0", *find(key));
  return x;
}

std::optional<double> JsonFields::inRange(const std::string& key, double lo, double hi) {
  auto x = number(key);
  if (x && !(*x >= lo && *x <= hi)) {
    auto text = [](double bound) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%g", bound);
      return std::string(buffer);
    };
    failValue(key, "a number from " + text(lo) + " to " + text(hi), *find(key));
  }
  return x;
}

std::optional<int> JsonFields::integer(const std::string& key, int minimum, int maximum) {
  const nlohmann::json* value = find(key);
  if (!value) return std::nullopt;
  const std::string expected = maximum >= 1'000'000'000
                                   ? "a whole number >= " + std::to_string(minimum)
                                   : "a whole number from " + std::to_string(minimum) + " to " + std::to_string(maximum);
  if (!value->is_number()) failValue(key, expected, *value);
  const double x = value->get<double>();
  if (!std::isfinite(x) || std::floor(x) != x || x < minimum || x > maximum) {
    failValue(key, expected, *value);
  }
  return int(x);
}

std::optional<bool> JsonFields::boolean(const std::string& key) {
  const nlohmann::json* value = find(key);
  if (!value) return std::nullopt;
  if (!value->is_boolean()) failValue(key, "true or false", *value);
  return value->get<bool>();
}

std::optional<std::string> JsonFields::string(const std::string& key) {
  const nlohmann::json* value = find(key);
  if (!value) return std::nullopt;
  if (!value->is_string() || value->get<std::string>().empty()) {
    failValue(key, "a non-empty string", *value);
  }
  return value->get<std::string>();
}

template <int D>
std::optional<typename Space<D>::Vec> JsonFields::vector(const std::string& key) {
  const nlohmann::json* value = find(key);
  if (!value) return std::nullopt;
  const std::string expected = "an array of " + std::to_string(D) + " numbers (dimension is " +
                               std::to_string(D) + ")";
  if (!value->is_array() || value->size() != size_t(D)) failValue(key, expected, *value);
  typename Space<D>::Vec v;
  for (int k = 0; k < D; ++k) {
    const nlohmann::json& component = (*value)[size_t(k)];
    if (!component.is_number()) failValue(key, expected, *value);
    v[k] = component.get<double>();
    if (!std::isfinite(v[k])) failValue(key, "finite numbers", *value);
  }
  return v;
}

template <int D>
std::optional<typename Space<D>::Vec> JsonFields::positiveVector(const std::string& key) {
  auto v = vector<D>(key);
  if (v && !(v->array() > 0.0).all()) {
    failValue(key, std::to_string(D) + " positive numbers", *find(key));
  }
  return v;
}

template std::optional<Space<2>::Vec> JsonFields::vector<2>(const std::string&);
template std::optional<Space<3>::Vec> JsonFields::vector<3>(const std::string&);
template std::optional<Space<2>::Vec> JsonFields::positiveVector<2>(const std::string&);
template std::optional<Space<3>::Vec> JsonFields::positiveVector<3>(const std::string&);

JsonFields JsonFields::object(const std::string& key) {
  return JsonFields(require(key, "an object {...}"), file_, fieldPath(key));
}

void JsonFields::rejectUnknownFields() const {
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (!read_.count(it.key())) fail(it.key(), "unknown field (check the spelling)");
  }
}

}  // namespace tether
