#include "solver/geometry/hydrostatics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "solver/common/error.hpp"

namespace ssfsrvm::geometry {

namespace {

// Running sums of the surface integrals over the wetted part (earth frame, outward normals).
struct Sums {
  double v = 0, mx = 0, my = 0, mz = 0;                 // volume and its first moments
  double awp = 0, sx = 0, sy = 0, sxx = 0, syy = 0;     // waterplane area and moments
  double wetted = 0;
  double wl_xmin = INFINITY, wl_xmax = -INFINITY, wl_ymin = INFINITY, wl_ymax = -INFINITY;
  double zmin = INFINITY;

  void waterlinePoint(const Vec3& p) {
    wl_xmin = std::min(wl_xmin, p.x()); wl_xmax = std::max(wl_xmax, p.x());
    wl_ymin = std::min(wl_ymin, p.y()); wl_ymax = std::max(wl_ymax, p.y());
  }

  // Adds one planar triangle; the edge-midpoint rule is exact for the quadratic integrands.
  void add(const Vec3& a, const Vec3& b, const Vec3& c, bool moments) {
    const Vec3 cr = (b - a).cross(c - a);
    const double nz_area = 0.5 * cr.z();
    const Vec3 m[3] = {0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)};
    double fz = 0, fxz = 0, fyz = 0, fzz = 0, fx = 0, fy = 0, fxx = 0, fyy = 0;
    for (const auto& p : m) {
      fz += p.z();
      if (!moments) continue;
      fxz += p.x() * p.z(); fyz += p.y() * p.z(); fzz += 0.5 * p.z() * p.z();
      fx += p.x(); fy += p.y(); fxx += p.x() * p.x(); fyy += p.y() * p.y();
    }
    const double w = nz_area / 3.0;
    v += w * fz;
    if (!moments) return;
    mx += w * fxz; my += w * fyz; mz += w * fzz;
    awp -= nz_area; sx -= w * fx; sy -= w * fy; sxx -= w * fxx; syy -= w * fyy;
    wetted += 0.5 * cr.norm();
  }
};

// Clips a triangle to z <= 0 and feeds the pieces to the sums. A face lying in the waterplane
// (within `flat`: a lid closing an underwater hull at its waterline) is dry, not wetted.
void addClipped(Sums& s, const Vec3& a, const Vec3& b, const Vec3& c, bool moments, double flat) {
  if (std::abs(a.z()) <= flat && std::abs(b.z()) <= flat && std::abs(c.z()) <= flat) return;
  const Vec3 p[3] = {a, b, c};
  Vec3 poly[4];
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const Vec3& cur = p[k];
    const Vec3& nxt = p[(k + 1) % 3];
    const bool in_cur = cur.z() <= 0, in_nxt = nxt.z() <= 0;
    if (in_cur) {
      poly[n++] = cur;
      if (moments) s.zmin = std::min(s.zmin, cur.z());
      if (moments && cur.z() >= -flat) s.waterlinePoint(cur);
    }
    if (in_cur != in_nxt) {
      const double t = cur.z() / (cur.z() - nxt.z());
      Vec3 x = cur + t * (nxt - cur);
      x.z() = 0;
      if (n < 4) poly[n++] = x;
      if (moments) s.waterlinePoint(x);
    }
  }
  for (int k = 1; k + 1 < n; ++k) s.add(poly[0], poly[k], poly[k + 1], moments);
}


}  // namespace

HydrostaticModel::HydrostaticModel(const TriMesh& mesh) : mesh_(mesh) {
  // Single-precision STL coordinates are good to ~1e-7 relative; a lid that far from z = 0 is in it.
  flat_ = 1e-7 * mesh.bounds().diagonal();
  open_edges_ = openEdges(mesh);
}

double HydrostaticModel::volumeAt(const FloatingPosition& pos) const {
  const Eigen::Matrix3d r = pos.rotation();
  const Vec3 c(pos.x_ref, 0, pos.draft), shift(pos.x_ref, 0, 0);
  Sums s;
  for (const auto& t : mesh_.triangles)
    addClipped(s, r * (mesh_.vertices[t[0]] - c) + shift, r * (mesh_.vertices[t[1]] - c) + shift,
               r * (mesh_.vertices[t[2]] - c) + shift, false, flat_);
  return s.v;
}

Hydrostatics HydrostaticModel::at(const FloatingPosition& pos) const {
  const Eigen::Matrix3d r = pos.rotation();
  const Vec3 c(pos.x_ref, 0, pos.draft), shift(pos.x_ref, 0, 0);
  auto earth = [&](std::uint32_t i) { return Vec3(r * (mesh_.vertices[i] - c) + shift); };
  Sums s;
  for (const auto& t : mesh_.triangles) addClipped(s, earth(t[0]), earth(t[1]), earth(t[2]), true, flat_);
  if (!(s.v > 0) || !(s.awp > 0))
    throw InputError(mesh_.name, fmt::format("the hull does not reach below the waterline at draft {:.4g} m "
                                             "(heel {:.3g} deg, trim {:.3g} deg)",
                                             pos.draft, pos.heel * 180 / M_PI, pos.trim * 180 / M_PI));
  Hydrostatics h;
  h.position = pos;
  h.volume = s.v;
  h.centre_of_buoyancy_earth = Vec3(s.mx, s.my, s.mz) / s.v;
  h.centre_of_buoyancy = pos.toHull(h.centre_of_buoyancy_earth);
  h.waterplane_area = s.awp;
  h.centre_of_flotation_earth = Vec3(s.sx / s.awp, s.sy / s.awp, 0);
  h.centre_of_flotation = pos.toHull(h.centre_of_flotation_earth);
  h.waterplane_i_transverse = s.syy - s.awp * std::pow(h.centre_of_flotation_earth.y(), 2);
  h.waterplane_i_longitudinal = s.sxx - s.awp * std::pow(h.centre_of_flotation_earth.x(), 2);
  h.bm_transverse = h.waterplane_i_transverse / s.v;
  h.bm_longitudinal = h.waterplane_i_longitudinal / s.v;
  h.kb = h.centre_of_buoyancy.z();
  // The metacentre lies on the vertical through B, BM above it; its height above the baseline is
  // measured in the hull frame, which for small heel and trim is KB + BM.
  h.km_transverse = h.kb + h.bm_transverse;
  h.km_longitudinal = h.kb + h.bm_longitudinal;
  h.wetted_area = s.wetted;
  h.waterline_length = s.wl_xmax - s.wl_xmin;
  h.waterline_beam = s.wl_ymax - s.wl_ymin;
  h.lowest_z_earth = s.zmin;
  for (const auto& e : open_edges_)
    if (earth(e[0]).z() < 0 || earth(e[1]).z() < 0) ++h.open_edges_under_water;
  return h;
}

double draftForVolume(const HydrostaticModel& model, double volume, FloatingPosition pos) {
  if (!(volume > 0)) throw InputError("volume", fmt::format("must be positive, got {}", volume));
  // Earth height of a vertex is zr - draft * r_zz (see FloatingPosition::toEarth), so the
  // drafts at which the hull just touches and is just covered bound the root.
  const Eigen::Matrix3d r = pos.rotation();
  const double rzz = r(2, 2);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& v : model.mesh().vertices) {
    const double zr = (r * (v - Vec3(pos.x_ref, 0, 0))).z();
    lo = std::min(lo, zr / rzz);
    hi = std::max(hi, zr / rzz);
  }
  pos.draft = hi;
  if (model.volumeAt(pos) < volume)
    throw InputError(model.mesh().name, fmt::format("the hull cannot displace {:.6g} m^3: fully immersed it "
                                                    "displaces {:.6g} m^3",
                                                    volume, model.volumeAt(pos)));
  // Bisection on a monotone function, with secant steps inside the bracket.
  double vlo = 0, vhi = model.volumeAt(pos);
  for (int it = 0; it < 200 && hi - lo > 1e-13 * (std::abs(hi) + std::abs(lo) + 1e-300); ++it) {
    double t = lo + (volume - vlo) / (vhi - vlo) * (hi - lo);
    if (!(t > lo + 0.01 * (hi - lo) && t < hi - 0.01 * (hi - lo))) t = 0.5 * (lo + hi);
    pos.draft = t;
    const double v = model.volumeAt(pos);
    if (v < volume) { lo = t; vlo = v; } else { hi = t; vhi = v; }
    if (std::abs(v - volume) <= 1e-12 * volume) return t;
  }
  return 0.5 * (lo + hi);
}

namespace {

// Newton's method with a forward-difference Jacobian over the chosen unknowns of a position.
template <class Residual>
FloatingPosition newtonPosition(const HydrostaticModel& model, FloatingPosition pos, bool solve_trim,
                                bool solve_heel, double volume, Residual residual) {
  const double length = model.mesh().bounds().size().x();
  auto set = [&](FloatingPosition p, const Eigen::VectorXd& u) {
    int k = 0;
    p.draft = u[k++];
    if (solve_trim) p.trim = u[k++];
    if (solve_heel) p.heel = u[k++];
    return p;
  };
  const int n = 1 + int(solve_trim) + int(solve_heel);
  Eigen::VectorXd u(n);
  {
    int k = 0;
    u[k++] = pos.draft;
    if (solve_trim) u[k++] = pos.trim;
    if (solve_heel) u[k++] = pos.heel;
  }
  auto eval = [&](const Eigen::VectorXd& uu) {
    const FloatingPosition p = set(pos, uu);
    const Hydrostatics h = model.at(p);
    Eigen::VectorXd r(n);
    r[0] = (h.volume - volume) / h.waterplane_area;  // metres of draft
    residual(h, p, r.tail(n - 1));
    return r;
  };
  for (int it = 0; it < 50; ++it) {
    const Eigen::VectorXd r = eval(u);
    if (r.norm() < 1e-10 * length) break;
    Eigen::MatrixXd jac(n, n);
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd up = u;
      const double h = j == 0 ? 1e-6 * length : 1e-6;
      up[j] += h;
      jac.col(j) = (eval(up) - r) / h;
    }
    Eigen::VectorXd du = jac.fullPivLu().solve(-r);
    // Keep steps modest so that the waterline does not jump off the hull.
    const double scale = std::max({1.0, std::abs(du[0]) / (0.05 * length),
                                   n > 1 ? du.tail(n - 1).cwiseAbs().maxCoeff() / 0.1 : 0.0});
    u += du / scale;
  }
  return set(pos, u);
}

}  // namespace

FloatingPosition equilibrium(const HydrostaticModel& model, const MassProperties& mass, double rho,
                             FloatingPosition start) {
  if (!(mass.mass > 0)) throw InputError("mass", fmt::format("must be positive, got {} kg", mass.mass));
  if (!(rho > 0)) throw InputError("rho", fmt::format("must be positive, got {} kg/m^3", rho));
  const double volume = mass.mass / rho;
  start.draft = draftForVolume(model, volume, start);
  const bool solve_heel = std::abs(mass.centre_of_gravity.y()) > 1e-12 * model.mesh().bounds().diagonal();
  return newtonPosition(model, start, true, solve_heel, volume,
                        [&](const Hydrostatics& h, const FloatingPosition& p, auto r) {
                          const Vec3 g = p.toEarth(mass.centre_of_gravity);
                          r[0] = h.centre_of_buoyancy_earth.x() - g.x();
                          if (solve_heel) r[1] = h.centre_of_buoyancy_earth.y() - g.y();
                        });
}

std::vector<GzPoint> gzCurve(const HydrostaticModel& model, double volume, const Vec3& cog,
                             const std::vector<double>& heels, FloatingPosition upright, bool free_trim) {
  std::vector<GzPoint> out;
  FloatingPosition pos = upright;
  for (double heel : heels) {
    pos.heel = heel;
    pos.draft = draftForVolume(model, volume, pos);
    if (free_trim)
      pos = newtonPosition(model, pos, true, false, volume,
                           [&](const Hydrostatics& h, const FloatingPosition& p, auto r) {
                             r[0] = h.centre_of_buoyancy_earth.x() - p.toEarth(cog).x();
                           });
    const Hydrostatics h = model.at(pos);
    out.push_back({heel, pos.toEarth(cog).y() - h.centre_of_buoyancy_earth.y(), pos});
  }
  return out;
}

}  // namespace ssfsrvm::geometry
