#pragma once
// The GLFW desktop workbench: a window showing a HullFigure with the same drawing code as the
// off-screen renderer (render::drawHullFigure), an orbit camera on the mouse, and optional
// frame limit / screenshot for tests. GLFW loads the GL library itself; nothing here links it.

#include "render/figure.hpp"

#include <string>

namespace ssfsrvm::workbench {

struct WorkbenchOptions {
  int width = 1280;                 // window size in screen coordinates
  int height = 800;
  int frames = 0;                   // > 0: exit after this many frames; 0: until the window closes
  std::string screenshot_path;      // non-empty: save the last frame as PNG
  std::string window_title = "SSFSRVM workbench";
  bool vsync = true;                // ignored when frames > 0 (tests should not wait for vsync)
  int msaa_samples = 4;             // anti-aliasing of the 3-D view; 0 or 1: none
  render::ViewState view;           // initial view (auto-fit by default)
};

/// Opens the window and runs the event loop. Returns a process exit code: 0 on success,
/// 1 when GLFW, the GL context or the screenshot fails (the reason is printed on stderr).
int runWorkbench(render::HullFigure figure, const WorkbenchOptions& options);

}  // namespace ssfsrvm::workbench
