#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace ssfsrvm::app {

// Each command registers its subcommand and sets `run` to what it does once parsing succeeded.
using Runner = std::function<int()>;

void addHydrostaticsCommand(CLI::App& app, Runner& run);
void addSliceCommand(CLI::App& app, Runner& run);
void addReportCommand(CLI::App& app, Runner& run);
void addRenderCommand(CLI::App& app, Runner& run);  // render_command.cpp

}  // namespace ssfsrvm::app
