// The README and docs/ stay navigable: every relative link in README.md,
// ARCHITECTURE.md and docs/*.md names a file of the repository (and, for
// `file.md#anchor` or `#anchor`, a heading of that file by GitHub's slug rules);
// no link leaves the repository; the README fits in 250 lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kRoot = fs::weakly_canonical(fs::path(ANTICIPATE_SOURCE_DIR));

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool IsFence(const std::string& line) {
  const auto first = line.find_first_not_of(' ');
  return first != std::string::npos && (line.compare(first, 3, "```") == 0 || line.compare(first, 3, "~~~") == 0);
}

// GitHub's heading anchor: lowercase, drop everything but letters, digits, spaces,
// '-' and '_', then spaces to '-'.
std::string Slug(const std::string& heading) {
  std::string slug;
  for (const unsigned char c : heading) {
    if (std::isalnum(c)) {
      slug += static_cast<char>(std::tolower(c));
    } else if (c == ' ') {
      slug += '-';
    } else if (c == '-' || c == '_' || c >= 0x80) {  // non-ASCII letters stay
      slug += static_cast<char>(c);
    }
  }
  return slug;
}

// Every anchor of a Markdown file: its headings (outside code fences), repeated
// slugs numbered -1, -2, ... as GitHub does.
std::set<std::string> Anchors(const fs::path& file) {
  std::set<std::string> anchors;
  std::map<std::string, int> seen;
  bool in_fence = false;
  for (const std::string& line : Lines(ReadFile(file))) {
    if (IsFence(line)) in_fence = !in_fence;
    if (in_fence || line.empty() || line[0] != '#') continue;
    const auto text_start = line.find_first_not_of('#');
    if (text_start == std::string::npos || text_start > 6 || line[text_start] != ' ') continue;
    std::string text = line.substr(text_start + 1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '#')) text.pop_back();
    const std::string slug = Slug(text);
    const int n = seen[slug]++;
    anchors.insert(n == 0 ? slug : slug + "-" + std::to_string(n));
  }
  return anchors;
}

// The link targets of a Markdown file, with their line numbers: inline links and
// images `[text](target)` and reference definitions `[name]: target`, outside code
// fences and code spans.
std::vector<std::pair<int, std::string>> Links(const fs::path& file) {
  static const std::regex inline_link(R"(\]\(\s*<?([^)\s>]*)>?(?:\s+"[^"]*")?\s*\))");
  static const std::regex reference(R"(^\s{0,3}\[[^\]]+\]:\s*<?([^\s>]+)>?)");
  static const std::regex code_span("`+[^`]*`+");
  std::vector<std::pair<int, std::string>> links;
  bool in_fence = false;
  int number = 0;
  for (const std::string& raw : Lines(ReadFile(file))) {
    ++number;
    if (IsFence(raw)) {
      in_fence = !in_fence;
      continue;
    }
    if (in_fence) continue;
    const std::string line = std::regex_replace(raw, code_span, "``");
    for (std::sregex_iterator it(line.begin(), line.end(), inline_link), end; it != end; ++it) {
      links.emplace_back(number, (*it)[1].str());
    }
    std::smatch match;
    if (std::regex_search(line, match, reference)) links.emplace_back(number, match[1].str());
  }
  return links;
}

std::vector<fs::path> DocumentedFiles() {
  std::vector<fs::path> files = {kRoot / "README.md", kRoot / "ARCHITECTURE.md"};
  for (const auto& entry : fs::directory_iterator(kRoot / "docs")) {
    if (entry.is_regular_file() && entry.path().extension() == ".md") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool InsideRepository(const fs::path& path) {
  const fs::path relative = path.lexically_relative(kRoot);
  return !relative.empty() && *relative.begin() != "..";
}

TEST(DocsLinks, SlugsFollowGitHubsRules) {
  EXPECT_EQ(Slug("Results (seeds 1..20, one run at a time on this 2-core machine)"),
            "results-seeds-120-one-run-at-a-time-on-this-2-core-machine");
  EXPECT_EQ(Slug("`model_prior`"), "model_prior");
  EXPECT_EQ(Slug("Run folders, locks and signals"), "run-folders-locks-and-signals");
}

TEST(DocsLinks, EveryRelativeLinkInReadmeArchitectureAndDocsResolves) {
  const std::vector<fs::path> files = DocumentedFiles();
  ASSERT_GE(files.size(), 3u);
  int checked = 0;
  for (const fs::path& file : files) {
    ASSERT_TRUE(fs::is_regular_file(file)) << file;
    const std::string name = file.lexically_relative(kRoot).string();
    for (const auto& [line, target] : Links(file)) {
      const std::string where = name + ":" + std::to_string(line) + ": link '" + target + "'";
      ++checked;
      if (target.empty()) {
        ADD_FAILURE() << where << " is empty";
        continue;
      }
      if (target.find("://") != std::string::npos || target.rfind("mailto:", 0) == 0) {
        ADD_FAILURE() << where << " leaves the repository (only relative links)";
        continue;
      }
      if (target[0] == '/') {
        ADD_FAILURE() << where << " is absolute (only relative links)";
        continue;
      }
      const auto hash = target.find('#');
      const std::string path_part = target.substr(0, hash);
      const std::string anchor = hash == std::string::npos ? "" : target.substr(hash + 1);
      const fs::path resolved =
          path_part.empty() ? file : (file.parent_path() / path_part).lexically_normal();
      if (!InsideRepository(resolved)) {
        ADD_FAILURE() << where << " points outside the repository";
        continue;
      }
      if (!fs::exists(resolved)) {
        ADD_FAILURE() << where << " names " << resolved.lexically_relative(kRoot) << ", which does not exist";
        continue;
      }
      if (!anchor.empty() && resolved.extension() == ".md") {
        const std::set<std::string> anchors = Anchors(resolved);
        EXPECT_TRUE(anchors.count(anchor) == 1)
            << where << ": " << resolved.lexically_relative(kRoot) << " has no heading with the anchor '#" << anchor
            << "'";
      }
    }
  }
  EXPECT_GT(checked, 20) << "the link scanner found suspiciously few links";
}

TEST(Readme, FitsIn250Lines) {
  const std::vector<std::string> lines = Lines(ReadFile(kRoot / "README.md"));
  EXPECT_LE(lines.size(), 250u) << "README.md has " << lines.size()
                                << " lines; move detail into docs/ (see the table of contents there)";
}

}  // namespace
