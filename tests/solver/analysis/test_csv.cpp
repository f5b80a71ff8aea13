// The CSV reader of solver/analysis/csv.hpp and the decay-record loader: what it accepts and the
// messages it gives for bad input.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include "solver/analysis/csv.hpp"
#include "solver/analysis/decay.hpp"
#include "solver/common/error.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::analysis;

namespace {

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("ssfsrvm_test_" + name);
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(Csv, CommaWhitespaceAndSemicolon) {
  const Table a = parseTable("t,roll\n0,1\n0.5, 2\n", "a.csv");
  EXPECT_EQ(a.rows(), 2u);
  EXPECT_EQ(a.numbers("roll")[1], 2.0);
  const Table b = parseTable("# comment\n t   roll\n 0 1\n\n 0.5\t2e-1\n", "b.txt");
  EXPECT_EQ(b.numbers("roll")[1], 0.2);
  EXPECT_EQ(b.line(1), 5u);
  const Table c = parseTable("No;L;R\nA;0.8;\r\nB;0.8;0.01\r\n", "c.csv");
  EXPECT_EQ(c.text(0, "No"), "A");
  EXPECT_EQ(c.numbers("L")[1], 0.8);
  // The leading unnamed column of the Ikeda file.
  const Table d = parseTable(",phi_a,model\n0,0.23,A\n", "d.csv");
  EXPECT_TRUE(d.has(""));
  EXPECT_EQ(d.numbers("phi_a")[0], 0.23);
}

TEST(Csv, Errors) {
  EXPECT_EQ(messageOf([] { parseTable("t,roll\n0,1\n", "f.csv").numbers("phi"); }),
            "f.csv: no column 'phi' (the header has: t, roll)");
  EXPECT_EQ(messageOf([] { parseTable("t,roll\n0,1\n1,abc\n", "f.csv").numbers("roll"); }),
            "f.csv:3: column 'roll': 'abc' is not a number");
  EXPECT_EQ(messageOf([] { parseTable("t,roll\n0,1\n1,\n", "f.csv").numbers("roll"); }),
            "f.csv:3: column 'roll': empty cell");
  EXPECT_EQ(messageOf([] { parseTable("t,roll\n0,1\n1,nan\n", "f.csv").numbers("roll"); }),
            "f.csv:3: column 'roll': 'nan' is not a finite number");
  EXPECT_EQ(messageOf([] { parseTable("t,roll\n0,1,2\n", "f.csv"); }), "f.csv:2: 3 cells, the header has 2");
  EXPECT_EQ(messageOf([] { parseTable("\n\n", "f.csv"); }), "f.csv: empty file (no header row)");
  EXPECT_EQ(messageOf([] { readTable("/nonexistent/x.csv"); }), "/nonexistent/x.csv: cannot open the file");
}

TEST(Csv, DecayRecordErrors) {
  const auto p = writeTemp("nonmono.csv", "time,phi\n0,0.1\n0.01,0.09\n0.01,0.08\n");
  EXPECT_EQ(messageOf([&] { readDecayRecord(p.string(), "time", "phi"); }),
            p.string() + ":4: column 'time': time 0.01 does not increase (previous 0.01)");
  EXPECT_EQ(messageOf([&] { readDecayRecord(p.string(), "t", "phi"); }),
            p.string() + ": no column 't' (the header has: time, phi)");
  const auto q = writeTemp("bad.csv", "time phi\n0 0.1\n0.01 x\n");
  EXPECT_EQ(messageOf([&] { readDecayRecord(q.string(), "time", "phi"); }),
            q.string() + ":3: column 'phi': 'x' is not a number");
  // Too few cycles: a record that barely oscillates.
  const auto r = writeTemp("short.csv", [] {
    std::string s = "t,phi\n";
    for (int i = 0; i < 300; ++i) s += std::to_string(0.01 * i) + "," + std::to_string(0.1 * std::cos(0.01 * i * 1.5)) + "\n";
    return s;
  }());
  const DecayRecord rec = readDecayRecord(r.string(), "t", "phi");
  const std::string msg = messageOf([&] { analyseDecay(rec); });
  EXPECT_EQ(msg.rfind(r.string() + ": too few cycles: ", 0), 0u) << msg;
  std::filesystem::remove(p);
  std::filesystem::remove(q);
  std::filesystem::remove(r);
}
