#pragma once

#include "render/figure.hpp"

namespace ssfsrvm::render {

/// A built-in demonstration figure: a 20 m box barge with rounded bilges and tapered ends,
/// made of triangles, with bilge keels, a translucent water plane, three station planes with
/// their section outlines, the waterline, two (or `panels`, 1..3) section panels and a few
/// hydrostatic particulars computed from the analytic shape. Deterministic.
HullFigure makeDemoHullFigure(int panels = 2);

}  // namespace ssfsrvm::render
