#include "sim/names.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace anticipate::sim {
namespace {

// Optimal string alignment distance (Levenshtein plus adjacent transpositions, the
// commonest typo), case-insensitive.
std::size_t Distance(const std::string& a, const std::string& b) {
  const auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

}  // namespace

std::vector<std::string> NearestNames(const std::string& word, const std::vector<std::string>& known) {
  if (word.empty() || word.size() > 200) return {};
  const std::size_t limit = std::max<std::size_t>(1, word.size() / 3);
  std::vector<std::pair<std::size_t, std::string>> near;
  for (const std::string& name : known) {
    if (name.size() > word.size() + limit + 1 || name.size() + limit + 1 < word.size()) continue;
    const std::size_t d = Distance(word, name);
    if (d <= limit && name != word) near.emplace_back(d, name);
  }
  std::stable_sort(near.begin(), near.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  // Only the nearest (ties kept): "paper_arm2fod" means paper_arm2dof, not also paper_arm1dof.
  std::vector<std::string> out;
  for (const auto& [d, name] : near)
    if (d == near.front().first && out.size() < 3 && std::find(out.begin(), out.end(), name) == out.end())
      out.push_back(name);
  return out;
}

std::string DidYouMean(const std::string& word, const std::vector<std::string>& known) {
  const std::vector<std::string> near = NearestNames(word, known);
  if (near.empty()) return "";
  std::string text = "; did you mean ";
  for (std::size_t k = 0; k < near.size(); ++k)
    text += (k == 0 ? "" : k + 1 == near.size() ? " or " : ", ") + ("'" + near[k] + "'");
  return text + "?";
}

}  // namespace anticipate::sim
