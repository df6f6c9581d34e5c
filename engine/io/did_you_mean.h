// Suggestions for misspelt keys and names.
#pragma once

#include <string>
#include <vector>

namespace squama {

// Edit distance (insertions, deletions, substitutions, adjacent transpositions).
int edit_distance(const std::string& a, const std::string& b);

// The closest candidate within a small edit distance, or "" when none is close.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

// "'a', 'b' or 'c'".
std::string quoted_list(const std::vector<std::string>& items);

}  // namespace squama
