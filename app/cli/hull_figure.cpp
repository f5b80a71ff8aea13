#include "app/cli/hull_figure.hpp"

#include <cmath>
#include <fmt/format.h>

#include "solver/geometry/slicing.hpp"

namespace ssfsrvm::app {

using namespace geometry;

namespace {

render::TriangleMesh soup(const TriMesh& m, const FloatingPosition& pos, render::Rgba colour, std::string name) {
  render::TriangleMesh out;
  out.name = std::move(name);
  out.colour = colour;
  out.xyz.reserve(m.triangles.size() * 9);
  for (const auto& t : m.triangles)
    for (auto i : t) {
      const Vec3 p = pos.toEarth(m.vertices[i]);
      out.xyz.insert(out.xyz.end(), {float(p.x()), float(p.y()), float(p.z())});
    }
  return out;
}

// The waterline: the cut of the earth-frame hull with z = 0, found by slicing with x and z swapped.
std::vector<Contour> waterlines(const TriMesh& earth) {
  TriMesh swapped = earth;
  for (auto& v : swapped.vertices) v = Vec3(v.z(), v.y(), v.x());
  return sliceMesh(swapped, 0.0);  // points are (y, x)
}

}  // namespace

render::HullFigure hullFigure(const TriMesh& hull, const cases::HullReport& r, int panels) {
  render::HullFigure f;
  const auto& h = r.hydrostatics;
  const FloatingPosition& pos = r.position;
  f.title = r.floating ? fmt::format("{}  -  draft {:.3f} m, heel {:.1f} deg, trim {:.2f} deg", r.hull_name,
                                     pos.draft, pos.heel * 180 / M_PI, pos.trim * 180 / M_PI)
                       : fmt::format("{}  -  no draft given: hull frame, dry", r.hull_name);
  f.meshes.push_back(soup(hull, pos, {0.74f, 0.75f, 0.78f, 1.f}, "hull"));
  for (const auto& k : r.keels) f.meshes.push_back(soup(bilgeKeelMesh(k), pos, {0.85f, 0.33f, 0.10f, 1.f}, "bilge keel"));

  const TriMesh earth = toEarth(hull, pos);
  const Box3 box = earth.bounds();
  if (r.floating) {  // translucent water plane around the hull
    const float x0 = float(box.lo.x() - 0.08 * box.size().x()), x1 = float(box.hi.x() + 0.08 * box.size().x());
    const float y = float(0.9 * std::max(box.size().y(), 0.2 * box.size().x()));
    render::TriangleMesh water;
    water.name = "water";
    water.colour = {0.25f, 0.55f, 0.85f, 0.22f};
    water.lit = false;
    water.xyz = {x0, -y, 0, x1, -y, 0, x1, y, 0, x0, -y, 0, x1, y, 0, x0, y, 0};
    f.meshes.push_back(water);
  }
  for (const auto& wl : r.floating ? waterlines(earth) : std::vector<Contour>{}) {
    render::Polyline3 line;
    line.name = "waterline";
    line.colour = {0.05f, 0.35f, 0.75f, 1.f};
    line.width = 2.5f;
    line.closed = wl.closed;
    for (const auto& p : wl.points) line.xyz.insert(line.xyz.end(), {float(p.y()), float(p.x()), 0.f});
    f.lines.push_back(line);
  }
  for (std::size_t i = 0; i < r.stations.size(); ++i) {
    const auto& st = r.stations[i];
    render::StationPlane plane;
    plane.x = float(st.x);
    plane.y_min = float(box.lo.y() - 0.1 * box.size().y());
    plane.y_max = float(box.hi.y() + 0.1 * box.size().y());
    plane.z_min = float(box.lo.z() - 0.05 * box.size().z());
    plane.z_max = float(box.hi.z() + 0.05 * box.size().z());
    if (i % std::max<std::size_t>(1, r.stations.size() / 6) == 0) plane.label = fmt::format("{}", i);
    f.stations.push_back(plane);
    for (const auto& loop : st.loops) {
      render::Polyline3 line;
      line.name = "station";
      line.colour = {0.08f, 0.30f, 0.35f, 1.f};
      line.width = 1.5f;
      line.closed = loop.closed;
      for (const auto& p : loop.points) line.xyz.insert(line.xyz.end(), {float(st.x), float(p.x()), float(p.y())});
      f.lines.push_back(line);
    }
  }
  // A few contours spread over the hull, midships among them.
  const int n = static_cast<int>(r.stations.size());
  std::vector<int> picks;
  for (int k = 0; k < std::min(panels, n); ++k) {
    const int i = panels > 1 ? static_cast<int>(std::lround((n - 1) * (0.08 + 0.84 * k / double(panels - 1)))) : n / 2;
    if (picks.empty() || picks.back() != i) picks.push_back(i);
  }
  for (int i : picks) {
    const auto& st = r.stations[i];
    render::SectionPanel panel;
    panel.title = fmt::format("St {}  x = {:.3f} m", i, st.x);
    for (const auto& loop : st.loops) {
      render::Polyline2 c;
      c.colour = {0.10f, 0.12f, 0.16f, 1.f};
      c.closed = loop.closed;
      for (const auto& p : loop.points) c.xy.insert(c.xy.end(), {float(p.x()), float(p.y())});
      panel.curves.push_back(std::move(c));
    }
    panel.waterline_z = 0.f;
    panel.show_waterline = r.floating;
    f.sections.push_back(std::move(panel));
  }
  if (!r.floating) {
    const Box3 hb = hull.bounds();
    f.info_lines = {
        fmt::format("Length\t{:.4g} m", hb.size().x()),
        fmt::format("Breadth\t{:.4g} m", hb.size().y()),
        fmt::format("Depth\t{:.4g} m", hb.size().z()),
        fmt::format("Triangles\t{}", r.mesh.triangles),
        fmt::format("Open edges\t{}", r.mesh.boundary_edges),
        "",
        fmt::format("Stations\t{}", r.stations.size()),
        "Give --draft for the waterline and the hydrostatics",
        "Axes: x forward, y port, z up; sections seen from ahead",
    };
    return f;
  }
  const double length = h.waterline_length, beam = h.waterline_beam;
  f.info_lines = {
      fmt::format("Volume\t{:.5g} m^3", h.volume),
      fmt::format("Displacement\t{:.5g} kg", r.rho * h.volume),
      fmt::format("Lwl x Bwl\t{:.4g} x {:.4g} m", length, beam),
      fmt::format("Draft\t{:.4g} m", pos.draft),
      fmt::format("Cb\t{:.3f}", h.volume / (length * beam * (pos.draft - hull.bounds().lo.z()))),
      fmt::format("LCB\t{:.4g} m", h.centre_of_buoyancy.x()),
      fmt::format("KB\t{:.4g} m", h.kb),
      fmt::format("BM\t{:.4g} m", h.bm_transverse),
      r.kg ? fmt::format("KG\t{:.4g} m", *r.kg) : std::string("KG\tnot given"),
      r.gm ? fmt::format("GM\t{:.4g} m", *r.gm) : std::string("GM\t(give KG)"),
      fmt::format("Waterplane\t{:.4g} m^2", h.waterplane_area),
      fmt::format("Wetted area\t{:.4g} m^2", h.wetted_area),
      "",
      fmt::format("Stations\t{}", r.stations.size()),
      fmt::format("Bilge keels\t{}", r.keels.empty() ? std::string("none")
                                                     : fmt::format("{} x 2, span {:.3g} m", r.keels.size(),
                                                                   r.keels[0].spec.span)),
      "Axes: x forward, y port, z up; sections seen from ahead",
  };
  return f;
}

render::SectionFlowFigure sectionFlowFigure(const section::StationView& v, const section::VorticityGrid& g,
                                            bool with_blobs) {
  render::SectionFlowFigure f;
  f.omega.x0 = g.y0, f.omega.y0 = g.z0, f.omega.dx = g.dy, f.omega.dy = g.dz;
  f.omega.nx = g.ny, f.omega.ny = g.nz;
  f.omega.v = g.omega;
  f.y0 = static_cast<float>(g.y0), f.y1 = static_cast<float>(g.y0 + g.ny * g.dy);
  f.z0 = static_cast<float>(g.z0), f.z1 = static_cast<float>(g.z0 + g.nz * g.dz);
  for (const auto& loop : v.body) {
    std::vector<std::array<float, 2>> l;
    for (const auto& q : loop) l.push_back({static_cast<float>(q[0]), static_cast<float>(q[1])});
    f.body.push_back(std::move(l));
  }
  for (const auto& q : v.surface) f.surface.push_back({static_cast<float>(q[0]), static_cast<float>(q[1])});
  f.show_blobs = with_blobs;
  if (with_blobs)
    for (const auto& q : v.blobs)
      f.blobs.push_back({static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2])});
  return f;
}

}  // namespace ssfsrvm::app
