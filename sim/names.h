#pragma once
// "Did you mean" for messages about a name that is not known (a scene, a family, a
// setting, a command): plain text, shared by every layer that rejects names.
#include <string>
#include <vector>

namespace anticipate::sim {

// The known names nearest to `word` (edit distance with transpositions, ignoring
// case; at most a third of the word's length, at least 1): those at the smallest
// distance, at most three; empty when none is near.
std::vector<std::string> NearestNames(const std::string& word, const std::vector<std::string>& known);

// "; did you mean 'a'?" or "; did you mean 'a' or 'b'?", or "" when no name is near.
std::string DidYouMean(const std::string& word, const std::vector<std::string>& known);

}  // namespace anticipate::sim
