#pragma once
// Numbers in output files: the shortest text that reads back as the same double, so
// files compare bit for bit and a student's pandas sees exactly what the solver had.

#include <charconv>
#include <string>

namespace tether::sandbox {

inline std::string formatNumber(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace tether::sandbox
