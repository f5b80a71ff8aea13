#pragma once
// Options shared by the commands that take a hull: declared once here, registered on each
// subcommand that needs them.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "solver/cases/hull_report.hpp"
#include "solver/geometry/bilge_keel.hpp"
#include "solver/geometry/mesh_io.hpp"

namespace ssfsrvm::app {

struct HullOptions {
  std::string hull;  // file path; empty: the embedded default hull
  std::string unit = "m";
  double scale = 1.0;
  std::string forward = "+x", up = "+z";
  std::vector<double> offset;  // x,y,z
  std::string mirror = "auto";
  std::vector<std::string> bilge_keels;  // "x_start,x_end,span,thickness[,girth]"
  bool no_bilge_keels = false;
};

struct ConditionOptions {
  std::optional<double> draft, mass, lcg, kg, x_ref;
  double tcg = 0, heel_deg = 0, trim_deg = 0, rho = 1000.0;
};

void addHullOptions(CLI::App& cmd, HullOptions& o);
void addConditionOptions(CLI::App& cmd, ConditionOptions& o);

struct ResolvedHull {
  geometry::LoadedHull loaded;
  std::vector<geometry::BilgeKeelSpec> keels;
  cases::HullCondition condition;
  bool is_default = false;
};

// Loads the hull (or makes the default one), resolves keels and the floating condition; for the
// default hull, the draft and KG default to its design values. Prints mesh warnings to stderr.
ResolvedHull resolveHull(const HullOptions& hull, const ConditionOptions& condition);

// Parses "a:step:b" or "a,b,c" (degrees) into radians.
std::vector<double> parseHeels(const std::string& spec);

}  // namespace ssfsrvm::app
