// The hull report: the default hull's design condition, its files, and the condition errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "solver/cases/hull_report.hpp"
#include "solver/common/error.hpp"
#include "solver/geometry/default_hull.hpp"
#include "solver/geometry/mesh_check.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::geometry;

TEST(HullReport, DefaultHullAtItsDesignDraft) {
  const DefaultHull h = makeDefaultHull();
  cases::HullReportOptions o;
  o.condition.draft = h.design_draft;
  o.condition.kg = h.kg;
  o.stations = 15;
  o.gz_heels = {0.0, 0.1, 0.2};
  o.table_drafts = 5;
  const cases::HullReport r = cases::makeHullReport(h.mesh, checkMesh(h.mesh), h.keels, o);
  ASSERT_EQ(r.stations.size(), 15u);
  // Strip sum of the immersed section areas approximates the volume (midpoint rule, 15 strips).
  double v = 0;
  for (const auto& s : r.stations) v += s.areaBelowSurface() * s.width;
  EXPECT_NEAR(v, r.hydrostatics.volume, 0.02 * r.hydrostatics.volume);
  ASSERT_TRUE(r.gm);
  EXPECT_NEAR(*r.gm, r.hydrostatics.km_transverse - h.kg, 1e-12);
  ASSERT_EQ(r.gz.size(), 3u);
  EXPECT_NEAR(r.gz[0].gz, 0.0, 1e-9);
  EXPECT_NEAR(r.gz[1].gz, *r.gm * std::sin(0.1), 0.1 * *r.gm * std::sin(0.1));  // small heel: GM sin(phi)
  ASSERT_EQ(r.table.size(), 5u);
  for (std::size_t k = 1; k < r.table.size(); ++k) EXPECT_GT(r.table[k].volume, r.table[k - 1].volume);
  const auto j = cases::reportJson(r);
  for (const char* key : {"volume_m3", "lcb_m", "kb_m", "gm_m"}) EXPECT_TRUE(j.contains(key)) << key;

  const auto dir = std::filesystem::temp_directory_path() / ("ssfsrvm_report_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  cases::writeHydrostaticTableCsv(r, dir / "h.csv");
  cases::writeStationsCsv(r.stations, dir / "s.csv");
  std::ifstream in(dir / "h.csv");
  std::string header, line;
  std::getline(in, header);
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 5);
  EXPECT_EQ(header.rfind("draft_m,volume_m3", 0), 0u);
  std::filesystem::remove_all(dir);
}

TEST(HullReport, MassGivesTheEquilibriumDraft) {
  const DefaultHull h = makeDefaultHull();
  cases::HullReportOptions o;
  o.condition.draft = h.design_draft;
  o.condition.kg = h.kg;
  const auto at_draft = cases::makeHullReport(h.mesh, checkMesh(h.mesh), {}, o);
  o.condition.draft.reset();
  o.condition.mass = at_draft.hydrostatics.volume * 1000.0;
  o.condition.lcg = at_draft.hydrostatics.centre_of_buoyancy.x();
  const auto at_mass = cases::makeHullReport(h.mesh, checkMesh(h.mesh), {}, o);
  EXPECT_NEAR(at_mass.position.draft, h.design_draft, 1e-6);
  EXPECT_NEAR(at_mass.position.trim, 0.0, 1e-6);
}

TEST(HullReport, BadConditionsAreInputErrors) {
  const DefaultHull h = makeDefaultHull();
  cases::HullReportOptions o;
  EXPECT_THROW(cases::makeHullReport(h.mesh, checkMesh(h.mesh), {}, o), InputError);  // neither draft nor mass
  o.condition.draft = -0.5;  // below the keel
  EXPECT_THROW(cases::makeHullReport(h.mesh, checkMesh(h.mesh), {}, o), InputError);
  o.condition.draft.reset();
  o.condition.mass = 50.0;  // without KG
  EXPECT_THROW(cases::makeHullReport(h.mesh, checkMesh(h.mesh), {}, o), InputError);
  o.condition.kg = h.kg;
  o.condition.mass = 1e6;  // more than the hull can carry
  EXPECT_THROW(cases::makeHullReport(h.mesh, checkMesh(h.mesh), {}, o), InputError);
}
