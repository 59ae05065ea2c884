// `anticipate settings` prints the table docs/deviations.md shows, so the two cannot diverge.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

TEST(SettingsCommand, DeviationsDocHasTheTableVerbatim) {
  FILE* pipe = popen((std::string(ANTICIPATE_BINARY) + " settings").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string table;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) table += buffer.data();
  const int status = pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << table;
  ASSERT_NE(table.find("| setting | flat name | paper | paper_literal | default | learning | what |"), std::string::npos) << table;
  ASSERT_NE(table.find("| `td.eta` | `eta` |"), std::string::npos) << table;

  std::ifstream in(std::string(ANTICIPATE_SOURCE_DIR) + "/docs/deviations.md");
  ASSERT_TRUE(in);
  std::stringstream doc;
  doc << in.rdbuf();
  EXPECT_NE(doc.str().find(table), std::string::npos)
      << "docs/deviations.md's \"Learner settings\" table differs from `anticipate settings`; paste its output:\n" << table;
}

}  // namespace
