#include "sandbox/commands/Spelling.h"

#include <algorithm>

namespace tether::sandbox {

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> previous(b.size() + 1), current(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& names) {
  std::string suggestion;
  size_t closest = 3;  // within two edits
  for (const std::string& name : names) {
    const size_t distance = editDistance(word, name);
    if (distance < closest) {
      closest = distance;
      suggestion = "; did you mean '" + name + "'?";
    }
  }
  return suggestion;
}

}  // namespace tether::sandbox
