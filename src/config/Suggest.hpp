// Suggest: "did you mean ...?" for a mistyped key or value, by edit distance
// (Damerau–Levenshtein, so a swapped pair of letters costs one edit).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace te::plf {

/// Edits (insert, delete, substitute, swap adjacent) turning a into b;
/// letter case differences cost nothing.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` when it is a plausible typo (at most one
/// edit per three characters, at least one); nullopt otherwise.
std::optional<std::string> closest(std::string_view word,
                                   const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" or "".
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

} // namespace te::plf
