// Placeholder: registers nothing until the section command lands.
#include "app/cli/commands.hpp"

namespace ssfsrvm::app {

void addSectionCommand(CLI::App&, Runner&) {}

}  // namespace ssfsrvm::app
