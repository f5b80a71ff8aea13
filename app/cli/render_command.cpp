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
  static int stations = 21, width = 1600, height = 1000, panels = 6;
  static std::string out = "hull.png", spacing = "uniform";
  static float azimuth = -50.f, elevation = 22.f;
  addCaseFile(*cmd, hull, cond);
  addHullOptions(*cmd, hull);
  addConditionOptions(*cmd, cond);
  cmd->add_option("--stations", stations, "Number of stations")->check(CLI::Range(1, 2000))->capture_default_str();
  cmd->add_option("--spacing", spacing, "Station spacing: uniform or cosine")
      ->check(CLI::IsMember({"uniform", "cosine"}))
      ->capture_default_str();
  cmd->add_option("--panels", panels, "Station contours shown in the Sections panel")
      ->check(CLI::Range(1, 12))
      ->capture_default_str();
  cmd->add_option("--out", out, "PNG file to write")->capture_default_str();
  cmd->add_option("--width", width, "Width (px)")->check(CLI::Range(64, 8192))->capture_default_str();
  cmd->add_option("--height", height, "Height (px)")->check(CLI::Range(64, 8192))->capture_default_str();
  cmd->add_option("--azimuth", azimuth, "Camera azimuth (deg; 0 from ahead, -90 from starboard)")
      ->capture_default_str();
  cmd->add_option("--elevation", elevation, "Camera elevation (deg)")->capture_default_str();
  addSetOption(*cmd, hull, cond);
  cmd->callback([&run] {
    run = [] {
      ResolvedHull r = resolveHull(hull, cond);
      if (!r.condition.draft && !r.condition.mass)
        throw InputError("--draft", "give the draft (or --mass) at which to draw the hull");
      cases::HullReportOptions opt;
      opt.condition = r.condition;
      opt.stations = stations;
      opt.spacing = spacing == "cosine" ? geometry::Spacing::Cosine : geometry::Spacing::Uniform;
      const cases::HullReport rep = cases::makeHullReport(r.loaded.mesh, r.loaded.report, r.keels, opt);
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
