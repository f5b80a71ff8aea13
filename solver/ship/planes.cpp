#include "solver/ship/planes.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <fmt/format.h>

#include "solver/common/checkpoint.hpp"
#include "solver/common/error.hpp"
#include "solver/section/station_model.hpp"

namespace ssfsrvm::ship {

using geometry::Vec3;

Vec3 BodyPose::toTranslating(const Vec3& p) const {
  // Rotations as in the hydrostatics (conventions.hpp): R_y(pitch) R_x(roll), about O^; O^ sits at
  // x = 0 of the translating frame, at its calm height centre.z - draft plus the heave.
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(motion(Pitch), Vec3::UnitY()) * Eigen::AngleAxisd(motion(Roll), Vec3::UnitX()))
          .toRotationMatrix();
  return r * (p - centre) + Vec3(0.0, motion(Sway), centre.z() - draft + motion(Heave));
}

geometry::TriMesh toTranslating(const geometry::TriMesh& hull, const BodyPose& pose) {
  geometry::TriMesh out = hull;
  for (auto& v : out.vertices) v = pose.toTranslating(v);
  return out;
}

TrackPlanes::TrackPlanes(PlaneSpec spec, double hull_x_min, double hull_x_max, double speed)
    : spec_(spec), lo_(hull_x_min - spec.margin_behind), hi_(hull_x_max + spec.margin_ahead), speed_(speed) {
  if (!(spec.spacing > 0)) throw InputError("stations.spacing", fmt::format("must be positive, got {} m", spec.spacing));
  if (!(hull_x_max > hull_x_min)) throw InputError("hull", "the hull has no length");
  if (spec.margin_ahead < 0 || spec.margin_behind < 0) throw InputError("stations", "margins must not be negative");
  if (speed < 0) throw InputError("speed", "the forward speed must not be negative (turn the hull round instead)");
  advance(0.0);
}

TrackPlanes::Change TrackPlanes::advance(double t) {
  t_ = t;
  Change c;
  const double shift = speed_ * t;  // chi_k - U t = x  <=>  k = (x + U t) / spacing
  const auto first = static_cast<long>(std::ceil((lo_ + shift) / spec_.spacing - 1e-9));
  const auto last = static_cast<long>(std::floor((hi_ + shift) / spec_.spacing + 1e-9));
  std::vector<Plane> next;
  for (auto& p : planes_) {
    if (p.id < first) {
      c.retired.push_back(p.id);
      continue;
    }
    p.x = static_cast<double>(p.id) * spec_.spacing - shift;
    next.push_back(std::move(p));
  }
  // With U >= 0 the window only moves to higher k: planes enter at the bow end; at the start the
  // whole window is born at once.
  const long have_max = next.empty() ? first - 1 : next.back().id;
  for (long k = std::max(first, have_max + 1); k <= last; ++k) {
    next.push_back({k, static_cast<double>(k) * spec_.spacing - shift, spec_.spacing, {}});
    c.born.push_back(k);
  }
  planes_ = std::move(next);
  return c;
}

void TrackPlanes::cut(const geometry::TriMesh& hull, const BodyPose& pose) {
  const geometry::TriMesh moved = toTranslating(hull, pose);
  const geometry::MeshSlicer slicer(moved);
  for (auto& p : planes_) p.loops = slicer.at(p.x);
}

void TrackPlanes::save(CheckpointWriter& w) const {
  w.tag("track-planes");
  w.f64(spec_.spacing), w.f64(lo_), w.f64(hi_), w.f64(speed_);
  w.f64(t_);
  w.u64(planes_.size());
  for (const auto& p : planes_) {
    w.i64(p.id), w.f64(p.x), w.f64(p.width);
    section::saveContours(w, p.loops);
  }
}

void TrackPlanes::restore(CheckpointReader& r) {
  r.expect("track-planes");
  const double spacing = r.f64(), lo = r.f64(), hi = r.f64(), speed = r.f64();
  if (spacing != spec_.spacing || lo != lo_ || hi != hi_ || speed != speed_)
    r.fail("planes of another spacing, hull extent or speed");
  t_ = r.f64();
  planes_.assign(r.count(28), {});
  for (auto& p : planes_) {
    p.id = r.i64();
    p.x = r.f64();
    p.width = r.f64();
    p.loops = section::restoreContours(r);
  }
}

}  // namespace ssfsrvm::ship
