// `ssfsrvm render`: a shaded 3-D view of a hull with its stations, waterline and bilge keels and
// a panel of station contours, drawn off-screen (no display needed) to a PNG.
#include <filesystem>
#include <fmt/format.h>

#include "app/cli/commands.hpp"
#include "app/cli/hull_figure.hpp"
#include "app/cli/hull_options.hpp"
#include "render/offscreen_render.hpp"
#include "solver/common/error.hpp"

namespace ssfsrvm::app {

void addRenderCommand(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("render", "Draw a hull, its stations, waterline and bilge keels to a PNG (headless)");
  static HullOptions hull;
  static ConditionOptions cond;
  static StationOptions stations;
  static int width = 1600, height = 1000, panels = 6;
  static std::string out = "hull.png";
  static float azimuth = -50.f, elevation = 22.f;
  addCaseFile(*cmd, hull, cond, &stations);
  addHullOptions(*cmd, hull);
  addConditionOptions(*cmd, cond);
  addStationOptions(*cmd, stations);
  cmd->add_option("--panels", panels, "Station contours shown in the Sections panel")
      ->check(CLI::Range(1, 12))
      ->capture_default_str();
  cmd->add_option("--out", out, "PNG file to write")->capture_default_str();
  addImageSizeOptions(*cmd, width, height);
  cmd->add_option("--azimuth", azimuth, "Camera azimuth (deg; 0 from ahead, -90 from starboard)")
      ->capture_default_str();
  cmd->add_option("--elevation", elevation, "Camera elevation (deg)")->capture_default_str();
  addSetOption(*cmd, hull, cond, &stations);
  cmd->callback([&run] {
    run = [] {
      ResolvedHull r = resolveHull(hull, cond);
      cases::HullReportOptions opt;
      opt.condition = r.condition;
      opt.stations = stations.count;
      opt.spacing = spacingOf(stations);
      // Without a draft (or mass) the hull is drawn dry: stations over its length, no waterline.
      const bool afloat = r.condition.draft || r.condition.mass;
      if (!afloat && !r.keels.empty())
        throw InputError("--bilge-keel", "bilge keels are laid out from the waterline: give --draft as well");
      const cases::HullReport rep = afloat ? cases::makeHullReport(r.loaded.mesh, r.loaded.report, r.keels, opt)
                                           : cases::makeDryReport(r.loaded.mesh, r.loaded.report, stations.count, opt.spacing);
      render::ViewState view;
      view.camera.azimuth_deg = azimuth;
      view.camera.elevation_deg = elevation;
      const render::Image img = render::renderHullFigureOffscreen(hullFigure(r.loaded.mesh, rep, panels), view, width,
                                                                  height);
      const std::filesystem::path path(out);
      if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
      render::writePng(img, path.string());
      fmt::print("wrote {}\n", out);
      return 0;
    };
  });
}

}  // namespace ssfsrvm::app
