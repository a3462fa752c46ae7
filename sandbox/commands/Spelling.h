#pragma once
// "Did you mean ...?": the closest of a list of names to a misspelt one.

#include <string>
#include <vector>

namespace tether::sandbox {

// Levenshtein distance: insertions, deletions and substitutions from a to b.
size_t editDistance(const std::string& a, const std::string& b);

// "; did you mean 'NAME'?" for the closest name within two edits of word, else "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& names);

}  // namespace tether::sandbox
