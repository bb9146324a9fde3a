#pragma once
// "Did you mean" for a misspelt name (a scenario key, a subcommand): the known name
// nearest by edit distance, when it is near enough to be a slip rather than another word.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace satsim {

// Levenshtein distance: insertions, deletions and substitutions of one character.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if at most max(1, |word| / 3) edits away (so "lerner"
// finds "learner", "x" finds nothing in a list of long names). Ties: the first candidate.
std::optional<std::string> nearest_name(std::string_view word, const std::vector<std::string>& candidates);

// " (did you mean 'learner'?)", or "" when nothing is near.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace satsim
