#pragma once
// What the JSON parser would accept silently or fail on without saying where, found
// before it parses, with the line, column and path of the field:
//   - containers nested deeper than maxJsonDepth (a value nested tens of thousands of
//     levels deep would exhaust the stack of any code that walks it);
//   - numbers too large for a double (1e999);
//   - a key given twice in one object (JSON keeps only the last: a hidden mistake).
// Anything else that is not JSON is left for the parser to report.

#include <string>
#include <string_view>

namespace tether {

constexpr int maxJsonDepth = 64;

// Throws SceneError naming fileLabel, the field's path and its line and column.
void prescanJson(std::string_view text, const std::string& fileLabel);

// "line L, column C" of a byte offset in text.
std::string lineAndColumn(std::string_view text, size_t byteOffset);

}  // namespace tether
