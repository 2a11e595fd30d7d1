// "Did you mean …?" for names a user mistyped — subcommands, options, labs, actions, parameters:
// the closest known name by edit distance, when it is close enough to be a typo.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace cglab {

// Levenshtein distance with adjacent transpositions counted as one edit ("teh" → "the").
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `typed`, if at most max(1, length/3) edits away (ties: the first).
std::optional<std::string> closest_name(std::string_view typed, std::span<const std::string> candidates);

// " (did you mean 'NAME'?)" or "" — ready to append to an error message.
std::string did_you_mean(std::string_view typed, std::span<const std::string> candidates);

}  // namespace cglab
