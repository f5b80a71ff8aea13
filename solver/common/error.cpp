#include "solver/common/error.hpp"

#include <fmt/format.h>

namespace ssfsrvm {

namespace {
std::string joined(const std::string& where, const std::string& problem) {
  return where.empty() ? problem : where + ": " + problem;
}
}  // namespace

InputError::InputError(std::string where, std::string problem)
    : std::runtime_error(joined(where, problem)), where_(std::move(where)), problem_(std::move(problem)) {}

namespace {
std::string faultText(const std::string& what, const std::string& suggestion, long plane, long step, double time) {
  std::string where;
  if (step >= 0) where = "step " + std::to_string(step) + ", t = " + fmt::format("{:.6g}", time) + " s";
  if (plane >= 0) where += (where.empty() ? "" : ", ") + std::string("station plane ") + std::to_string(plane);
  return "numerical fault" + (where.empty() ? std::string() : " at " + where) + ": " + what +
         (suggestion.empty() ? std::string() : "; try: " + suggestion);
}
}  // namespace

NumericalFault::NumericalFault(std::string what, std::string suggestion, long plane, long step, double time)
    : std::runtime_error(faultText(what, suggestion, plane, step, time)),
      what_(std::move(what)),
      suggestion_(std::move(suggestion)),
      plane_(plane),
      step_(step),
      time_(time) {}

}  // namespace ssfsrvm
