#include "app/workbench/run_case.hpp"

#include "app/workbench/synthetic_run.hpp"

#include "solver/cases/ship_case.hpp"

namespace ssfsrvm::workbench {

namespace {

// The table points into the case struct: both live here and never move.
class SyntheticRunCase final : public RunCase {
 public:
  SyntheticRunCase() { declareSyntheticCase(table_, case_); }
  std::string kind() const override { return "synthetic"; }
  cases::ParamTable& table() override { return table_; }
  std::unique_ptr<cases::Simulation<cases::RunSnapshot>> makeRun(const std::filesystem::path&) override {
    return makeSyntheticRun(case_);
  }

 private:
  SyntheticCase case_;
  cases::ParamTable table_;
};

class ShipRunCase final : public RunCase {
 public:
  ShipRunCase() { cases::declareShipCase(table_, case_); }
  std::string kind() const override { return "ship"; }
  cases::ParamTable& table() override { return table_; }
  std::unique_ptr<cases::Simulation<cases::RunSnapshot>> makeRun(const std::filesystem::path& out) override {
    return cases::makeShipRun(case_, out);
  }
  bool hullInput(cases::HullSource& hull, cases::ConditionInput& condition) const override {
    hull = case_.hull;
    if (!hull.hull.empty()) hull.hull = cases::resolveHullPath(case_).string();
    condition = case_.condition;
    return true;
  }

 private:
  cases::ShipCase case_;
  cases::ParamTable table_;
};

}  // namespace

std::unique_ptr<RunCase> makeSyntheticCase() { return std::make_unique<SyntheticRunCase>(); }

std::unique_ptr<RunCase> makeShipCase() { return std::make_unique<ShipRunCase>(); }

}  // namespace ssfsrvm::workbench
