// libFuzzer target: the case-file parser with the whole hull/condition/station schema. Any input
// must either load or raise InputError; nothing else may escape, and nothing may crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "solver/cases/hull_input.hpp"
#include "solver/common/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ssfsrvm;
  cases::HullSource hull;
  cases::ConditionInput condition;
  cases::StationInput stations;
  cases::ParamTable table;
  cases::declareHullInput(table, hull, condition);
  cases::declareStations(table, stations);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    table.loadText(text, "fuzz.toml");
    (void)table.toToml();
  } catch (const InputError&) {
  }
  // The same bytes as a --set assignment.
  try {
    table.assign(text);
  } catch (const InputError&) {
  }
  return 0;
}
