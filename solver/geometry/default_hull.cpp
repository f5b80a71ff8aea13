#include "solver/geometry/default_hull.hpp"

#include <algorithm>
#include <cmath>

#include "solver/geometry/shapes.hpp"

namespace ssfsrvm::geometry {

namespace {

// Half breadth as a fraction of B/2 along xi = x / L: a parallel stretch near 0.45-0.5, a fine
// entrance to the stem and a moderate run to a wide transom.
double breadthFraction(double xi, const DefaultHullParameters& p) {
  if (xi < 0.45) return 1.0 - (1.0 - p.transom_breadth) * std::pow((0.45 - xi) / 0.45, 2.2);
  if (xi <= 0.5) return 1.0;
  return std::max(0.0, 1.0 - std::pow((xi - 0.5) / 0.5, 1.6));
}

// Depth of the keel below the waterline as a fraction of the draft: a cut-up run aft and a
// rounded forefoot forward.
double keelDepthFraction(double xi, const DefaultHullParameters& p) {
  double d = 1.0;
  if (xi < 0.3) d = p.transom_immersion + (1.0 - p.transom_immersion) * std::pow(xi / 0.3, 0.7);
  if (xi > 0.85) d = std::sqrt(std::max(0.0, 1.0 - std::pow((xi - 0.85) / 0.17, 2.0)));
  return std::max(d, 0.05);
}

double exponentAt(double xi, const DefaultHullParameters& p) {
  return p.end_exponent + (p.bilge_exponent - p.end_exponent) * std::exp(-std::pow((xi - 0.48) / 0.25, 2.0));
}

}  // namespace

DefaultHull makeDefaultHull(const DefaultHullParameters& p) {
  DefaultHull h;
  h.parameters = p;
  h.design_draft = p.draft;
  const auto xs = cosineSpaced(0.0, p.length, p.sections);
  h.mesh = hullFromSections(
      xs,
      [&](double x) {
        const double xi = x / p.length;
        const double b = 0.5 * p.beam * breadthFraction(xi, p);
        const double d = p.draft * keelDepthFraction(xi, p);
        const double n = exponentAt(xi, p);
        std::vector<Vec2> pts;
        // Super-ellipse |y/b|^n + |(z - T)/d|^n = 1, parametrised by an angle from the keel.
        for (int k = 0; k < p.points_below; ++k) {
          const double th = 0.5 * M_PI * k / (p.points_below - 1);
          pts.emplace_back(b * std::pow(std::sin(th), 2.0 / n), p.draft - d * std::pow(std::cos(th), 2.0 / n));
        }
        pts.back() = Vec2(b, p.draft);
        for (int k = 1; k <= p.points_above; ++k) pts.emplace_back(b, p.draft + (p.depth - p.draft) * k / p.points_above);
        return pts;
      },
      "default frigate-like hull");
  // KG of the default loading: GM = KM - KG = 0.187 - 0.147 = 0.040 m, GM/B = 0.10 as for the
  // DTMB 5415 (GM 1.95 m on B 19.06 m, SIMMAN 2014).
  h.kg = 0.147;
  BilgeKeelSpec keel;
  keel.x_start = p.keel_start * p.length;
  keel.x_end = p.keel_end * p.length;
  keel.span = p.keel_span;
  keel.thickness = p.keel_thickness;
  keel.design_draft = p.draft;
  h.keels.push_back(keel);
  return h;
}

}  // namespace ssfsrvm::geometry
