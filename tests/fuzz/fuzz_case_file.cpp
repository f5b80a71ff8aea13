// libFuzzer target: the case-file parser with the whole schema of a ship run (ship_case.hpp). Any input
// must either load or raise InputError; nothing else may escape, and nothing may crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "solver/cases/ship_case.hpp"
#include "solver/common/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ssfsrvm;
  cases::ShipCase ship;
  cases::ParamTable table;
  cases::declareShipCase(table, ship);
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
