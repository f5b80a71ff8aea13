#include "app/cli/placement.hpp"

namespace ssfsrvm::app {

cases::RunPlacement runPlacement() { return {}; }

}  // namespace ssfsrvm::app
