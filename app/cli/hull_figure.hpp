#pragma once
// Turns a hull report (solver data) into the renderer's plain figure: the hull and its bilge
// keels at the report's floating position, the water plane, the stations and a few contours.
#include "render/contour.hpp"
#include "render/figure.hpp"
#include "solver/cases/hull_report.hpp"
#include "solver/section/station_model.hpp"

namespace ssfsrvm::app {

// `panels`: how many station contours the Sections window shows (spread along the hull).
render::HullFigure hullFigure(const geometry::TriMesh& hull, const cases::HullReport& report, int panels = 6);

// A station's section-flow figure: the vorticity grid `g` (its window is the figure's), the body
// outlines and free surface of `v`, and its blobs when `with_blobs`. Title and colour levels are the
// caller's. The workbench's section view and `run`'s vorticity pictures both draw this.
render::SectionFlowFigure sectionFlowFigure(const section::StationView& v, const section::VorticityGrid& g,
                                            bool with_blobs);

}  // namespace ssfsrvm::app
