// Golden trace hashes (Box2D's EXPECTED_HASH, per run): every row of
// tests/golden/trace_hashes.tsv is solved again in-process, as `solve` runs it, and
// must give the committed trace hash, status and iteration count bit for bit. A change
// that alters a trace updates the table in the same commit, with the reason
// (scripts/golden.sh regenerates it through the CLI).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/execute.h"
#include "scenes/scene_ref.h"

namespace anticipate::experiment {
namespace {

struct GoldenRow {
  std::string ref, backend, config;
  std::uint64_t seed = 0;
  bool solved = false;
  int iterations = 0;
  std::string hash;
};

std::string TablePath() { return std::string(ANTICIPATE_SOURCE_DIR) + "/tests/golden/trace_hashes.tsv"; }

std::vector<GoldenRow> ReadTable() {
  std::ifstream in(TablePath());
  std::vector<GoldenRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    GoldenRow r;
    int solved = 0;
    fields >> r.ref >> r.backend >> r.config >> r.seed >> solved >> r.iterations >> r.hash;
    if (!fields) throw std::runtime_error(TablePath() + ": malformed row '" + line + "'");
    r.solved = solved != 0;
    rows.push_back(r);
  }
  return rows;
}

// A scene file of scenes/ by its file name, a family instance or chainN as it stands.
std::string Resolve(const std::string& ref) {
  if (ref.size() > 5 && ref.substr(ref.size() - 5) == ".yaml") return std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/" + ref;
  return ref;
}

// Test names and failure messages show the row, not its bytes.
void PrintTo(const GoldenRow& r, std::ostream* os) {
  *os << r.ref << " " << r.backend << " " << r.config << " seed " << r.seed;
}

class GoldenTrace : public ::testing::TestWithParam<GoldenRow> {};

TEST_P(GoldenTrace, SameTraceHashAsCommitted) {
  const GoldenRow& row = GetParam();
  RunSpec spec;
  spec.scene = Resolve(row.ref);
  spec.backend = row.backend;
  spec.config = row.config;
  spec.seed = row.seed;
  const RunOutput out = Execute(scenes::LoadSceneRef(spec.scene), spec);
  EXPECT_EQ(out.result().solved, row.solved);
  EXPECT_EQ(out.result().iterations, row.iterations);
  EXPECT_EQ(out.trace_hash, row.hash) << row.ref << " " << row.backend << " " << row.config << " seed " << row.seed
                                      << ": the trace changed; if that is intended, run scripts/golden.sh and say why";
}

TEST(GoldenTraceTable, CoversThePaperScenesBothBackendsAndBothPresets) {
  const std::vector<GoldenRow> rows = ReadTable();
  for (const std::string scene : {"paper_arm2dof.yaml", "paper_arm1dof.yaml"})
    for (const std::string backend : {"analytic", "bullet"})
      for (const std::string config : {"paper", "default"})
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
          bool found = false;
          for (const auto& r : rows)
            found |= r.ref == scene && r.backend == backend && r.config == config && r.seed == seed;
          EXPECT_TRUE(found) << scene << " " << backend << " " << config << " seed " << seed << " has no golden row";
        }
}

std::string RowName(const ::testing::TestParamInfo<GoldenRow>& info) {
  std::string name = info.param.ref + "_" + info.param.backend + "_" + info.param.config + "_" +
                     std::to_string(info.param.seed);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Table, GoldenTrace, ::testing::ValuesIn(ReadTable()), RowName);

}  // namespace
}  // namespace anticipate::experiment
