#pragma once
// The hull report: hydrostatics at the design condition, a hydrostatic table over drafts, the GZ
// curve and the stations with their bilge keels. It is the data behind `ssfsrvm report` and
// `ssfsrvm hydrostatics`; drawing it is the renderer's business.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "solver/geometry/bilge_keel.hpp"
#include "solver/geometry/hydrostatics.hpp"
#include "solver/geometry/mesh_check.hpp"
#include "solver/geometry/slicing.hpp"

namespace ssfsrvm::cases {

struct HullCondition {
  std::optional<double> draft;      // m; or from mass
  std::optional<double> mass;       // kg; with lcg (and tcg) gives the equilibrium draft and trim
  std::optional<double> lcg;        // m, hull-frame x of G (default: x of B at the draft found upright)
  double tcg = 0;                   // m, hull-frame y of G
  std::optional<double> kg;         // m, height of G above the baseline (needed for GM, GZ, --mass)
  double heel = 0;                  // rad
  double trim = 0;                  // rad (ignored when solved from mass)
  std::optional<double> x_ref;      // m, heel/trim reference (default: middle of the hull's length)
  double rho = 1000.0;              // kg/m^3
};

struct HullReportOptions {
  HullCondition condition;
  int stations = 21;                // 0: no stations
  geometry::Spacing spacing = geometry::Spacing::Uniform;
  std::vector<double> gz_heels;     // rad; empty: no GZ curve
  bool gz_free_trim = false;
  int table_drafts = 0;             // rows of the hydrostatic table over drafts (0: none)
};

struct HullReport {
  std::string hull_name;
  bool floating = true;  // false: no draft was given; stations cut the whole hull, no hydrostatics
  geometry::MeshReport mesh;
  geometry::FloatingPosition position;
  geometry::Hydrostatics hydrostatics;
  std::optional<double> kg, gm;  // absent when no KG was given
  double rho = 1000.0;
  std::vector<geometry::GzPoint> gz;
  std::vector<geometry::Hydrostatics> table;  // over drafts, upright
  std::vector<geometry::BilgeKeel> keels;
  std::vector<geometry::Station> stations;    // at the report's floating position, keels included
};

// Throws InputError for an unusable condition (a hull that does not float at it, bad values).
HullReport makeHullReport(const geometry::TriMesh& hull, const geometry::MeshReport& mesh_report,
                          const std::vector<geometry::BilgeKeelSpec>& keels, const HullReportOptions& options);

// Stations over the whole length of a hull with no floating condition (for drawing a hull whose
// draft is not known): the hull frame is the earth frame, nothing is immersed.
HullReport makeDryReport(const geometry::TriMesh& hull, const geometry::MeshReport& mesh_report, int stations,
                         geometry::Spacing spacing);

nlohmann::json hydrostaticsJson(const geometry::Hydrostatics& h, std::optional<double> kg, double rho);
nlohmann::json reportJson(const HullReport& report);

// CSV files, written whole and flushed: the hydrostatic table, the GZ curve, the station contours.
void writeHydrostaticTableCsv(const HullReport& report, const std::filesystem::path& file);
void writeGzCsv(const HullReport& report, const std::filesystem::path& file);
void writeStationsCsv(const std::vector<geometry::Station>& stations, const std::filesystem::path& file);

}  // namespace ssfsrvm::cases
