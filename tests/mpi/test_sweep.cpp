// The sweep's pieces without running a ship: axes, the product's order and names, rows from summaries.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include "solver/cases/sweep.hpp"
#include "solver/common/error.hpp"

using namespace ssfsrvm::cases;

TEST(Sweep, AxisKeepsCommasInsideBracketsAndQuotes) {
  const SweepAxis a = parseSweepAxis("output.vorticity_stations = [0.25, 0.5], [0.75] ,[1]", "--vary");
  EXPECT_EQ(a.key, "output.vorticity_stations");
  ASSERT_EQ(a.values.size(), 3u);
  EXPECT_EQ(a.values[0], "[0.25, 0.5]");
  EXPECT_EQ(a.values[1], "[0.75]");
  EXPECT_EQ(a.values[2], "[1]");
  const SweepAxis s = parseSweepAxis("case.name=\"a,b\",'c'", "--vary");
  ASSERT_EQ(s.values.size(), 2u);
  EXPECT_EQ(s.values[0], "\"a,b\"");
  EXPECT_THROW(parseSweepAxis("numerics.dt", "--vary"), ssfsrvm::InputError);
  EXPECT_THROW(parseSweepAxis("=1,2", "--vary"), ssfsrvm::InputError);
  EXPECT_THROW(parseSweepAxis("numerics.dt=0.1,,0.2", "--vary"), ssfsrvm::InputError);
}

TEST(Sweep, ProductLastAxisFastestWithNamedDirectories) {
  const auto v = expandSweep({{"a.x", {"1", "2"}}, {"b.y", {"p", "q", "r"}}});
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[0].values, (std::vector<std::string>{"1", "p"}));
  EXPECT_EQ(v[1].values, (std::vector<std::string>{"1", "q"}));
  EXPECT_EQ(v[3].values, (std::vector<std::string>{"2", "p"}));
  EXPECT_EQ(v[5].name, "005_a.x=2_b.y=r");
  for (int i = 0; i < 6; ++i) EXPECT_EQ(v[static_cast<std::size_t>(i)].index, i);
  const auto one = expandSweep({});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].name, "000");
  EXPECT_EQ(expandSweep({{"k", {"[0.5, 1]"}}})[0].name, "000_k=_0.5__1_");  // no slashes or spaces in names
}

TEST(Sweep, FileOfAxesWithComments) {
  const auto dir = std::filesystem::temp_directory_path() / "ssfsrvm_test_sweep_file";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "axes.txt") << "# two axes\n\ninitial.heel = 5, 10   # degrees\ncondition.kxx=0.15,0.17\n";
  const auto axes = loadSweepFile(dir / "axes.txt");
  ASSERT_EQ(axes.size(), 2u);
  EXPECT_EQ(axes[0].key, "initial.heel");
  EXPECT_EQ(axes[0].values, (std::vector<std::string>{"5", "10"}));
  EXPECT_EQ(axes[1].values, (std::vector<std::string>{"0.15", "0.17"}));
  std::ofstream(dir / "bad.txt") << "initial.heel = 5\nnonsense\n";
  try {
    loadSweepFile(dir / "bad.txt");
    FAIL() << "no error for a line without '='";
  } catch (const ssfsrvm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:2"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(Sweep, RowsFromSummariesMissingAndQuoted) {
  SweepSpec spec;
  spec.out = std::filesystem::temp_directory_path() / "ssfsrvm_test_sweep_rows";
  std::filesystem::remove_all(spec.out);
  spec.axes = {{"initial.heel", {"5", "10"}}};
  const auto v = expandSweep(spec.axes);
  EXPECT_EQ(sweepHeader(spec).substr(0, 34), "index,variant,initial.heel,status,");
  EXPECT_EQ(sweepRow(spec, v[0]).substr(0, 30), "0,000_initial.heel=5,5,missing");
  std::filesystem::create_directories(spec.out / v[1].name);
  std::ofstream(spec.out / v[1].name / "summary.json")
      << R"({"status": "finished", "t_s": 4, "steps": 200, "decay": {"period_s": 1.5, "zeta_mean": 0.01, "B1_Nms": null},
            "error": "a, \"quoted\" text"})";
  const std::string row = sweepRow(spec, v[1]);
  EXPECT_EQ(row.substr(0, 33), "1,001_initial.heel=10,10,finished");
  EXPECT_NE(row.find(",1.5,"), std::string::npos) << row;
  EXPECT_NE(row.find(",0.01,"), std::string::npos) << row;
  EXPECT_NE(row.find(",\"a, \"\"quoted\"\" text\"\n"), std::string::npos) << row;
  // The header and the row have the same number of fields (outside quotes).
  auto fields = [](const std::string& line) {
    int n = 1;
    bool q = false;
    for (char c : line) q = c == '"' ? !q : q, n += (!q && c == ',');
    return n;
  };
  EXPECT_EQ(fields(row), fields(sweepHeader(spec)));
  const SweepOutcome m = mergeSweep(spec);
  EXPECT_EQ(m.variants, 2);
  EXPECT_EQ(m.failed, 1);  // variant 0 is missing
  EXPECT_TRUE(std::filesystem::exists(spec.out / "sweep.csv"));
  std::filesystem::remove_all(spec.out);
}
