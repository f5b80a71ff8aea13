#pragma once
// Command-line front of the hull and condition parameters. The parameters themselves are
// declared once, in solver/cases/hull_input.cpp; here they become flags, a case file and --set.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "solver/cases/hull_input.hpp"
#include "solver/cases/hull_report.hpp"
#include "solver/geometry/bilge_keel.hpp"
#include "solver/geometry/mesh_io.hpp"

namespace ssfsrvm::app {

using HullOptions = cases::HullSource;
using ConditionOptions = cases::ConditionInput;

// Flags of the hull parameters (--hull, --unit, ...) plus the repeatable --bilge-keel.
void addHullOptions(CLI::App& cmd, HullOptions& o);
// Flags of the condition parameters (--draft, --mass, --kg, ...).
void addConditionOptions(CLI::App& cmd, ConditionOptions& o);
using StationOptions = cases::StationInput;
// --stations and --spacing.
void addStationOptions(CLI::App& cmd, StationOptions& o);
geometry::Spacing spacingOf(const StationOptions& o);
// --width and --height of a picture.
void addImageSizeOptions(CLI::App& cmd, int& width, int& height);

// An optional positional CASE.toml with [hull], [condition], [fluid]. Call before the other
// add*Options so that flags given on the command line override the file.
void addCaseFile(CLI::App& cmd, HullOptions& h, ConditionOptions& c, StationOptions* stations = nullptr);
// --set key=value (repeatable) over every parameter; call last, it overrides file and flags.
void addSetOption(CLI::App& cmd, HullOptions& h, ConditionOptions& c, StationOptions* stations = nullptr);

struct ResolvedHull {
  geometry::LoadedHull loaded;
  std::vector<geometry::BilgeKeelSpec> keels;
  cases::HullCondition condition;
  bool is_default = false;
};

// Loads the hull (or makes the default one), resolves keels and the floating condition; for the
// default hull, the draft and KG default to its design values. Prints mesh warnings to stderr.
ResolvedHull resolveHull(const HullOptions& hull, const ConditionOptions& condition);

// Parses "a:step:b" or "a,b,c" (degrees) into radians, within (-90, 90); `option` names it in errors.
std::vector<double> parseAngles(const std::string& spec, const std::string& option);
inline std::vector<double> parseHeels(const std::string& spec) { return parseAngles(spec, "--gz"); }

}  // namespace ssfsrvm::app
