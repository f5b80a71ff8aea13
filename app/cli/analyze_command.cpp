// Placeholder: registers nothing until the analyze command lands.
#include "app/cli/commands.hpp"

namespace ssfsrvm::app {

void addAnalyzeCommand(CLI::App&, Runner&) {}

}  // namespace ssfsrvm::app
