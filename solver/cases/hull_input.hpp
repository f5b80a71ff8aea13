#pragma once
// What a user says about a hull and its floating condition, declared once as parameters: the
// case file ([hull], [condition], [fluid]), the command-line flags and the GUI panel all come
// from declareHullInput.
#include <optional>
#include <string>
#include <vector>

#include "solver/cases/params.hpp"

namespace ssfsrvm::cases {

struct HullSource {
  std::string hull;  // mesh file; empty: the embedded default hull
  std::string unit = "m";
  double scale = 1.0;
  std::string forward = "+x", up = "+z";
  std::vector<double> offset;  // x, y, z (m)
  std::string mirror = "auto";
  std::vector<std::string> bilge_keels;  // "x_start,x_end,span,thickness[,girth]" (command line)
  bool no_bilge_keels = false;
};

struct ConditionInput {
  std::optional<double> draft, mass, lcg, kg, x_ref;
  double tcg = 0, heel_deg = 0, trim_deg = 0, rho = 1000.0;
};

struct StationInput {
  int count = 21;
  std::string spacing = "uniform";  // uniform | cosine
};

void declareHullSource(ParamTable& table, HullSource& hull);
void declareStations(ParamTable& table, StationInput& stations);
void declareCondition(ParamTable& table, ConditionInput& condition);
inline void declareHullInput(ParamTable& table, HullSource& hull, ConditionInput& condition) {
  declareHullSource(table, hull);
  declareCondition(table, condition);
}

}  // namespace ssfsrvm::cases
