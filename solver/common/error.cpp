#include "solver/common/error.hpp"

namespace ssfsrvm {

namespace {
std::string joined(const std::string& where, const std::string& problem) {
  return where.empty() ? problem : where + ": " + problem;
}
}  // namespace

InputError::InputError(std::string where, std::string problem)
    : std::runtime_error(joined(where, problem)), where_(std::move(where)), problem_(std::move(problem)) {}

}  // namespace ssfsrvm
