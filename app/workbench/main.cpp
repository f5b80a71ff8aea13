// ssfsrvm-workbench: the desktop program. It shows the same hull view as `ssfsrvm render`, drawn by
// the same code, for the embedded default hull or a hull of one's own.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "app/cli/hull_figure.hpp"
#include "app/cli/hull_options.hpp"
#include "app/workbench/workbench.hpp"
#include "render/demo_figure.hpp"
#include "solver/common/error.hpp"

int main(int argc, char** argv) {
  using namespace ssfsrvm;
  CLI::App cli{"SSFSRVM workbench: the hull, its stations and bilge keels in a window.\n"
               "Mouse: left drag orbits, right or middle drag pans, wheel zooms, double click resets; Esc quits."};
  app::HullOptions hull;
  app::ConditionOptions cond;
  app::StationOptions stations;
  workbench::WorkbenchOptions options;
  std::string size;
  bool demo = false, no_vsync = false;
  app::addCaseFile(cli, hull, cond, &stations);
  app::addHullOptions(cli, hull);
  app::addConditionOptions(cli, cond);
  app::addStationOptions(cli, stations);
  cli.add_option("--frames", options.frames, "Quit after this many frames (0: run until closed)");
  cli.add_option("--screenshot", options.screenshot_path, "Save the last frame to this PNG");
  cli.add_option("--size", size, "Window size WxH (default 1280x800)");
  cli.add_flag("--no-vsync", no_vsync, "Do not wait for the display's refresh");
  cli.add_flag("--demo", demo, "Show the renderer's built-in demo figure instead of a hull");
  app::addSetOption(cli, hull, cond, &stations);
  try {
    cli.parse(argc, argv);
    if (!size.empty()) {
      int w = 0, h = 0;
      if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2 || w < 64 || h < 64)
        throw InputError("--size", "'" + size + "' is not WxH with both at least 64");
      options.width = w;
      options.height = h;
    }
    options.vsync = !no_vsync;
    if (demo) return workbench::runWorkbench(render::makeDemoHullFigure(2), options);
    const app::ResolvedHull r = app::resolveHull(hull, cond);
    cases::HullReportOptions opt;
    opt.condition = r.condition;
    opt.stations = stations.count;
    opt.spacing = app::spacingOf(stations);
    const cases::HullReport rep = cases::makeHullReport(r.loaded.mesh, r.loaded.report, r.keels, opt);
    return workbench::runWorkbench(app::hullFigure(r.loaded.mesh, rep), options);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  } catch (const InputError& e) {
    std::cerr << "ssfsrvm-workbench: " << e.what() << "\n";
    return 2;
  }
}
