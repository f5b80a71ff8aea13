// `ssfsrvm report`: the main job until the roll decay exists: the hull's hydrostatics, its
// hydrostatic table, GZ curve and stations, and a picture, written to a directory.
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>

#include "app/cli/commands.hpp"
#include "app/cli/hull_options.hpp"
#include "app/cli/hull_figure.hpp"
#include "render/offscreen_render.hpp"
#include "solver/common/error.hpp"

namespace ssfsrvm::app {

void addReportCommand(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("report", "Hull report: hydrostatics, hydrostatic table, GZ curve, stations and a "
                                           "picture (the main job on the embedded default hull)");
  static HullOptions hull;
  static ConditionOptions cond;
  static StationOptions stations;
  static std::string out = "out", gz = "0:5:60";
  static int width = 1600, height = 1000;
  addCaseFile(*cmd, hull, cond, &stations);
  addHullOptions(*cmd, hull);
  addConditionOptions(*cmd, cond);
  addStationOptions(*cmd, stations);
  cmd->add_option("--gz", gz, "Heels of the GZ curve (deg): a:step:b or a,b,c")->capture_default_str();
  cmd->add_option("--out", out, "Output directory")->capture_default_str();
  addImageSizeOptions(*cmd, width, height);
  addSetOption(*cmd, hull, cond, &stations);
  cmd->callback([&run] {
    run = [] {
      const ResolvedHull r = resolveHull(hull, cond);
      cases::HullReportOptions opt;
      opt.condition = r.condition;
      opt.stations = stations.count;
      opt.spacing = spacingOf(stations);
      if (r.condition.kg) opt.gz_heels = parseHeels(gz);  // GZ needs G
      opt.table_drafts = 20;
      const cases::HullReport rep = cases::makeHullReport(r.loaded.mesh, r.loaded.report, r.keels, opt);
      std::error_code ec;
      std::filesystem::create_directories(out, ec);
      if (ec) throw InputError(out, "cannot create the output directory: " + ec.message());
      const std::filesystem::path dir(out);
      cases::writeHydrostaticTableCsv(rep, dir / "hydrostatics.csv");
      cases::writeGzCsv(rep, dir / "gz.csv");
      cases::writeStationsCsv(rep.stations, dir / "stations.csv");
      {
        std::ofstream js(dir / "summary.json");
        js << cases::reportJson(rep).dump(2) << "\n";
      }
      const render::Image img =
          render::renderHullFigureOffscreen(hullFigure(r.loaded.mesh, rep), render::ViewState{}, width, height);
      render::writePng(img, (dir / "hull.png").string());
      fmt::print("{}: volume {:.6g} m^3, KB {:.4f} m, BM {:.4f} m, GM {} at draft {:.4f} m\n", rep.hull_name,
                 rep.hydrostatics.volume, rep.hydrostatics.kb, rep.hydrostatics.bm_transverse,
                 rep.gm ? fmt::format("{:.4f} m", *rep.gm) : std::string("unknown (no --kg)"),
                 rep.hydrostatics.position.draft);
      fmt::print("wrote {}\n      {}\n      {}\n      {}\n      {}\n", (dir / "hull.png").string(),
                 (dir / "hydrostatics.csv").string(), (dir / "gz.csv").string(), (dir / "stations.csv").string(),
                 (dir / "summary.json").string());
      return 0;
    };
  });
}

}  // namespace ssfsrvm::app
