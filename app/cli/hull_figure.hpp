#pragma once
// Turns a hull report (solver data) into the renderer's plain figure: the hull and its bilge
// keels at the report's floating position, the water plane, the stations and a few contours.
#include "render/figure.hpp"
#include "solver/cases/hull_report.hpp"

namespace ssfsrvm::app {

// `panels`: how many station contours the Sections window shows (spread along the hull).
render::HullFigure hullFigure(const geometry::TriMesh& hull, const cases::HullReport& report, int panels = 6);

}  // namespace ssfsrvm::app
