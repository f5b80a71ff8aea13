// Placeholder: registers nothing until the ikeda command lands.
#include "app/cli/commands.hpp"

namespace ssfsrvm::app {

void addIkedaCommand(CLI::App&, Runner&) {}

}  // namespace ssfsrvm::app
