// ssfsrvm: the command-line front of the SSFSRVM workbench.
// Exit codes: 0 success, 2 bad input (one line on stderr saying what and where), 1 internal error.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/cli/commands.hpp"
#include "solver/common/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"SSFSRVM workbench: ship roll and manoeuvring by the slender-ship free-surface random vortex "
               "method.\nUnits SI; hull frame x forward, y port, z up, baseline z = 0."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every command");
  ssfsrvm::app::Runner run;
  ssfsrvm::app::addRunCommand(app, run);
  ssfsrvm::app::addRenderRunCommand(app, run);
  ssfsrvm::app::addReportCommand(app, run);
  ssfsrvm::app::addHydrostaticsCommand(app, run);
  ssfsrvm::app::addSliceCommand(app, run);
  ssfsrvm::app::addCaseTemplateCommand(app, run);
  ssfsrvm::app::addRenderCommand(app, run);
  ssfsrvm::app::addSectionCommand(app, run);
  ssfsrvm::app::addAnalyzeCommand(app, run);
  ssfsrvm::app::addIkedaCommand(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "ssfsrvm: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const ssfsrvm::InputError& e) {  // a flag or case file rejected while parsing
    std::cerr << "ssfsrvm: " << e.what() << "\n";
    return 2;
  }
  try {
    return run ? run() : 2;
  } catch (const ssfsrvm::InputError& e) {
    std::cerr << "ssfsrvm: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ssfsrvm: internal error: " << e.what() << "\n";
    return 1;
  }
}
