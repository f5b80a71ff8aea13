// The parameter table behind case files, --set and the GUI panel.
#include <gtest/gtest.h>

#include "solver/cases/params.hpp"
#include "solver/common/error.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::cases;

namespace {
struct Demo {
  double draft = 0.13;
  int stations = 21;
  bool viscous = true;
  std::string spacing = "uniform";
  std::optional<double> mass;
  std::vector<double> heels{0, 10};
};

ParamTable table(Demo& d) {
  ParamTable t;
  t.add("condition.draft", &d.draft, "Draft above the baseline", "m").range(0.0, std::nullopt).cli("--draft");
  t.add("stations.count", &d.stations, "Number of stations").range(1, 400);
  t.add("flow.viscous", &d.viscous, "Run the vortex method");
  t.add("stations.spacing", &d.spacing, "Station spacing").oneOf({"uniform", "cosine"});
  t.add("condition.mass", &d.mass, "Mass instead of draft", "kg").range(0.0, std::nullopt);
  t.add("report.heels", &d.heels, "GZ heels", "deg").range(-89.0, 89.0);
  return t;
}

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(Params, LoadsEveryTypeFromToml) {
  Demo d;
  ParamTable t = table(d);
  t.loadText("[condition]\ndraft = 0.2\nmass = 95.5\n[stations]\ncount = 30\nspacing = \"cosine\"\n"
             "[flow]\nviscous = false\n[report]\nheels = [0, 5, 20.5]\n",
             "case.toml");
  EXPECT_DOUBLE_EQ(d.draft, 0.2);
  EXPECT_EQ(d.stations, 30);
  EXPECT_EQ(d.spacing, "cosine");
  EXPECT_FALSE(d.viscous);
  ASSERT_TRUE(d.mass);
  EXPECT_DOUBLE_EQ(*d.mass, 95.5);
  EXPECT_EQ(d.heels, (std::vector<double>{0, 5, 20.5}));
  EXPECT_EQ(t.find("stations.count")->origin, "case.toml:5");
}

TEST(Params, ErrorsNameFileLineAndKey) {
  Demo d;
  ParamTable t = table(d);
  EXPECT_EQ(message([&] { t.loadText("[condition]\ndraft = 0.2\ndraftt = 3\n", "c.toml"); }),
            "c.toml:3: unknown key 'condition.draftt' (did you mean 'condition.draft'?)");
  EXPECT_EQ(message([&] { t.loadText("[stations]\ncount = \"many\"\n", "c.toml"); }),
            "c.toml:2: stations.count: expected an integer, got a string");
  EXPECT_EQ(message([&] { t.loadText("[stations]\n\ncount = 0\n", "c.toml"); }),
            "c.toml:3: stations.count = 0 is out of range [1, 400]");
  EXPECT_EQ(message([&] { t.loadText("[stations]\nspacing = \"random\"\n", "c.toml"); }),
            "c.toml:2: stations.spacing = 'random' is not one of: uniform, cosine");
  EXPECT_NE(message([&] { t.loadText("[stations\ncount = 3\n", "c.toml"); }).find("c.toml:1"), std::string::npos);
}

TEST(Params, SetOverridesFromTheCommandLine) {
  Demo d;
  ParamTable t = table(d);
  t.assign("condition.draft=0.15");
  t.assign("report.heels=0,30,60");
  t.assign("condition.mass=none");
  t.setFromText("condition.draft", "0.16", "--draft");
  EXPECT_DOUBLE_EQ(d.draft, 0.16);
  EXPECT_EQ(t.find("condition.draft")->origin, "--draft");
  EXPECT_EQ(d.heels, (std::vector<double>{0, 30, 60}));
  EXPECT_FALSE(d.mass);
  EXPECT_EQ(message([&] { t.assign("condition.draft=deep"); }), "--set: condition.draft: expected a number, got 'deep'");
  EXPECT_EQ(message([&] { t.assign("draft"); }), "--set: 'draft' is not of the form key=value");
  EXPECT_EQ(message([&] { t.assign("flow.viscous=maybe"); }), "--set: flow.viscous: expected true or false, got 'maybe'");
}

TEST(Params, DocumentedTomlRoundTrips) {
  Demo d;
  ParamTable t = table(d);
  d.mass = 80.0;
  const std::string text = t.toToml();
  EXPECT_NE(text.find("# Draft above the baseline [m] range 0.. (number)"), std::string::npos) << text;
  Demo e;
  e.draft = 1;
  e.stations = 2;
  ParamTable u = table(e);
  u.loadText(text, "roundtrip.toml");
  EXPECT_DOUBLE_EQ(e.draft, d.draft);
  EXPECT_EQ(e.stations, d.stations);
  EXPECT_EQ(e.heels, d.heels);
  ASSERT_TRUE(e.mass);
  EXPECT_DOUBLE_EQ(*e.mass, 80.0);
}
