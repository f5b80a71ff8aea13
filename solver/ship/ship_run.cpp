#include "solver/ship/ship_run.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <fmt/format.h>

#include "solver/common/checkpoint.hpp"
#include "solver/common/error.hpp"
#include "solver/geometry/slicing.hpp"
#include "solver/section/loads.hpp"
#include "solver/section/shapes2d.hpp"

namespace ssfsrvm::ship {

using geometry::Contour;
using geometry::Vec3;

namespace {


// Sideways acceleration of a plane at lever L from the prescribed yaw: d^2 (L psi) / dt^2 with
// dL/dt = -U, i.e. L r_dot - 2 U r.
double yawAcceleration(const DofState& yaw, double lever, double speed) { return lever * yaw.a - 2 * speed * yaw.v; }

struct Calm {
  geometry::TriMesh mesh;  // earth frame
  Vec3 centre;             // O^, earth frame
  double lo = 0, hi = 0;   // translating x extent of the hull
  double wl_lo = 0, wl_hi = 0;  // translating x extent of the calm waterline (zero-speed strips)
};

Calm calmOf(const ShipModel& m) {
  if (std::abs(m.calm.heel) > 1e-12)
    throw InputError("condition.heel", "a run starts from the upright calm pose; give the release heel as initial.heel");
  Calm c;
  c.mesh = geometry::toEarth(m.hull, m.calm);
  c.centre = m.calm.toEarth(m.centre);
  const geometry::Box3 box = c.mesh.bounds();
  c.lo = box.lo.x() - c.centre.x();
  c.hi = box.hi.x() - c.centre.x();
  // Waterline extent: where the calm mesh crosses z = 0 (edges of triangles straddling it).
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& tri : c.mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      const Vec3& a = c.mesh.vertices[tri[e]];
      const Vec3& b = c.mesh.vertices[tri[(e + 1) % 3]];
      if ((a.z() <= 0) == (b.z() <= 0)) continue;
      const double x = a.x() + (b.x() - a.x()) * (0 - a.z()) / (b.z() - a.z());
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
  // A hull whose keel plane is flat at z = 0 has no crossing: fall back to the hull's extent.
  if (!(hi > lo)) lo = box.lo.x(), hi = box.hi.x();
  // Include what lies wholly under water beyond the waterline ends (a bulb, a submerged transom).
  double wet_lo = lo, wet_hi = hi;
  for (const auto& v : c.mesh.vertices)
    if (v.z() < 0) wet_lo = std::min(wet_lo, v.x()), wet_hi = std::max(wet_hi, v.x());
  c.wl_lo = wet_lo - c.centre.x();
  c.wl_hi = wet_hi - c.centre.x();
  return c;
}

// Calm-pose sections with keels, without loops lying wholly above the surface.
std::vector<Contour> cut(const geometry::MeshSlicer& slicer, const ShipModel& m, double x_earth, bool piercing_only,
                         bool& dropped) {
  geometry::Station st;
  st.x = x_earth;
  st.loops = slicer.at(x_earth);
  geometry::addBilgeKeels(st, m.keels, m.calm);
  std::vector<Contour> out;
  for (auto& loop : st.loops) {
    double zmin = INFINITY;
    for (const auto& p : loop.points) zmin = std::min(zmin, p.y());
    if (!(zmin < 0 && loop.closed && loop.points.size() >= 3)) continue;
    double zmax = -INFINITY;
    for (const auto& p : loop.points) zmax = std::max(zmax, p.y());
    if (piercing_only && zmax <= 0) {
      dropped = true;
      continue;
    }
    if (piercing_only) {
      // Several wetted parts of one loop (a sonar dome and the forefoot near the stem): keep the
      // largest, closed by walls and a lid above the surface; the rest is listed as dropped.
      auto chains = geometry::wettedChains(loop, 0.0);
      if (chains.size() > 1) {
        dropped = true;
        auto area = [](const Contour& c) { return std::abs(geometry::areaBelow(c, 0.0)); };
        const Contour& big = *std::max_element(chains.begin(), chains.end(),
                                                [&](const Contour& a, const Contour& b) { return area(a) < area(b); });
        Contour closed;
        closed.points = big.points;
        const double h = std::max(zmax, 1e-3);
        closed.points.emplace_back(big.points.back().x(), h);
        closed.points.emplace_back(big.points.front().x(), h);
        out.push_back(std::move(closed));
        continue;
      }
    }
    out.push_back(std::move(loop));
  }
  return out;
}

// Sections equal to round-off (a prismatic hull cut at another x): the station keeps its geometry.
bool sameSections(const std::vector<Contour>& a, const std::vector<Contour>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].points.size() != b[i].points.size()) return false;
    for (std::size_t k = 0; k < a[i].points.size(); ++k)
      if ((a[i].points[k] - b[i].points[k]).lpNorm<Eigen::Infinity>() > 1e-12) return false;
  }
  return true;
}

void checkSpec(const DriverSpec& s) {
  if (!(s.dt > 0) || !std::isfinite(s.dt)) throw InputError("numerics.dt", fmt::format("must be positive, got {} s", s.dt));
  if (s.stations < 1) throw InputError("stations.count", "needs at least one station");
  if (s.speed < 0 || !std::isfinite(s.speed)) throw InputError("motion.speed", "must not be negative");
}

}  // namespace

ShipDriver::ShipDriver(ShipModel model, DriverSpec spec, StationFactory factory)
    : model_(std::move(model)), spec_(spec), factory_(std::move(factory)) {
  checkSpec(spec_);
  if (!(model_.mass > 0)) throw InputError("condition.mass", "the ship needs a positive mass");
  Calm c = calmOf(model_);
  calm_mesh_ = std::move(c.mesh);
  slicer_ = std::make_unique<geometry::MeshSlicer>(calm_mesh_);
  centre_earth_ = c.centre;
  hull_lo_ = c.lo;
  hull_hi_ = c.hi;

  body_.mass = model_.mass;
  body_.roll_inertia = model_.roll_inertia;
  body_.pitch_inertia = model_.pitch_inertia;
  body_.gravity = spec_.gravity;
  body_.g = model_.calm.rotation() * (model_.gravity_centre - model_.centre);
  state_.position = spec_.initial_position;
  state_.velocity = spec_.initial_velocity;
  static const char* const kDofNames[4] = {"sway", "heave", "roll", "pitch"};
  for (std::size_t k = 0; k < 4; ++k) {
    if (spec_.prescribed[k] && spec_.free[k])
      throw InputError("motion", fmt::format("{} is both free and prescribed", kDofNames[k]));
    if (!spec_.free[k]) state_.velocity(static_cast<int>(k)) = 0;  // a held DOF does not move
  }
  applyPrescribed(0, state_.position, state_.velocity);

  if (spec_.speed > 0 && spec_.outer_flow_depth > 0) {
    // The calm-pose section area and waterline breadth on a fine grid over the hull (200 cells: the
    // outer flow's PV integral converges like the cell size; shallow_outer.hpp).
    constexpr int kCells = 200;
    std::vector<double> xs, area, breadth;
    for (int k = 0; k <= kCells; ++k) {
      const double x = hull_lo_ + (hull_hi_ - hull_lo_) * k / kCells;
      double a = 0, b = 0;
      for (const auto& loop : slicer_->at(x + centre_earth_.x())) {
        if (!loop.closed) continue;
        a += geometry::areaBelow(loop, 0);
        for (const auto& chain : geometry::wettedChains(loop, 0))
          if (chain.points.size() >= 2) b += std::abs(chain.points.back().x() - chain.points.front().x());
      }
      xs.push_back(x), area.push_back(a), breadth.push_back(b);
    }
    outer_ = shallowWaterOuter(xs, area, breadth, spec_.speed, spec_.outer_flow_depth, spec_.gravity, spec_.rho, true,
                               spec_.outer_flow_planes_radiate);
  }
  if (spec_.speed > 0) {
    PlaneSpec ps;
    ps.spacing = (c.wl_hi - c.wl_lo) / spec_.stations;
    ps.margin_ahead = spec_.margin_ahead;
    ps.margin_behind = spec_.margin_behind;
    track_ = std::make_unique<TrackPlanes>(ps, hull_lo_, hull_hi_, spec_.speed);
  } else {
    const geometry::StationLayout lay = geometry::layStations(spec_.stations, c.wl_lo, c.wl_hi, spec_.spacing);
    for (std::size_t i = 0; i < lay.x.size(); ++i) {
      ActiveStation s;
      s.id = static_cast<long>(i);
      s.x = lay.x[i];
      s.width = lay.width[i];
      stations_.push_back(std::move(s));
    }
  }
  syncPlanes();
  evaluate(state_.position, state_.velocity);
}

std::vector<Contour> ShipDriver::cutAt(double x, long id) {
  bool dropped = false;
  auto loops = cut(*slicer_, model_, x + centre_earth_.x(), spec_.piercing_only, dropped);
  if (dropped && std::find(dropped_.begin(), dropped_.end(), id) == dropped_.end()) dropped_.push_back(id);
  return loops;
}

void ShipDriver::syncPlanes() {
  const section::cplx ref(centre_earth_.y(), centre_earth_.z());
  if (track_) {
    const auto change = track_->advance(t_);
    std::vector<ActiveStation> next;
    std::size_t old = 0;
    for (const auto& p : track_->active()) {
      while (old < stations_.size() && stations_[old].id < p.id) ++old;  // retired
      if (old < stations_.size() && stations_[old].id == p.id) {
        next.push_back(std::move(stations_[old++]));
      } else {
        ActiveStation s;
        s.id = p.id;
        next.push_back(std::move(s));
      }
      next.back().x = p.x;
      next.back().width = p.width;
    }
    stations_ = std::move(next);
    (void)change;
  }
  for (auto& s : stations_) {
    if (!track_ && (s.model || !s.section.empty())) continue;  // zero speed: the planes and their sections stay
    std::vector<Contour> sec = cutAt(s.x, s.id);
    const bool mine = !spec_.share || spec_.share->owns(s.id);
    const bool changed = s.section.empty() != sec.empty() || !sameSections(sec, s.section) || (mine && !s.model);
    if (mine && !s.model) s.model = factory_(s.id);
    if (changed) {
      s.section = std::move(sec);
      if (!s.model) continue;
      try {
        s.model->setSection(s.section, ref);
      } catch (const InputError& e) {
        throw InputError(fmt::format("station plane {} at x = {:.4g} m ({:.4g} m from G)", s.id, s.x + centre_earth_.x(), s.x),
                         e.what());
      } catch (const NumericalFault& f) {
        throw f.located(s.id, steps_, t_);
      }
    }
  }
}

void ShipDriver::rethrowStationError(std::vector<std::exception_ptr>& errors, long step, double time) const {
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (!errors[i]) continue;
    const ActiveStation& s = stations_[i];
    try {
      std::rethrow_exception(errors[i]);
    } catch (const NumericalFault& f) {
      throw f.located(s.id, step, time);
    } catch (const InputError& e) {
      throw InputError(fmt::format("station plane {} at x = {:.4g} m from G", s.id, s.x), e.what());
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("station plane {}, step {}, t = {:.6g} s: {}", s.id, step, time, e.what()));
    }
  }
}

namespace {
bool finiteLoads(const section::SectionLoads& l) { return l.added_mass.allFinite() && l.rest.allFinite(); }
}  // namespace

void ShipDriver::evaluate(const Eigen::Vector4d& q, const Eigen::Vector4d& v) {
  const long n = static_cast<long>(stations_.size());
  std::vector<std::exception_ptr> errors(stations_.size());
  // Stations are independent: parallel, each with its own state (thread-count independent). An
  // exception must not leave the parallel region: kept per station and rethrown after it.
#pragma omp parallel for schedule(dynamic, 1)
  for (long i = 0; i < n; ++i) {
    auto& s = stations_[static_cast<std::size_t>(i)];
    try {
      s.loads = s.model ? s.model->loads(t_, planeKinematics(q, v, s.x, t_)) : section::SectionLoads{};
      if (!finiteLoads(s.loads))
        throw NumericalFault("non-finite section loads (added mass or rest force)",
                             "reduce numerics.dt, or check the section of this plane");
    } catch (...) {
      errors[static_cast<std::size_t>(i)] = std::current_exception();
    }
  }
  rethrowStationError(errors, steps_, t_);
  if (spec_.share) {
    std::vector<long> ids;
    std::vector<section::SectionLoads> all;
    for (const auto& s : stations_) ids.push_back(s.id), all.push_back(s.loads);
    spec_.share->exchange(ids, all);
    for (std::size_t i = 0; i < stations_.size(); ++i) stations_[i].loads = all[i];
  }
  // The prescribed yaw's plane accelerations are known: their added-mass reaction joins the rest.
  const DofState yaw = spec_.yaw ? spec_.yaw(t_) : DofState{};
  std::vector<StationLoads> sl;
  sl.reserve(stations_.size());
  for (const auto& s : stations_) {
    Eigen::Vector3d rest = s.loads.rest - s.loads.added_mass.col(Sway) * yawAcceleration(yaw, s.x, spec_.speed);
    rest(Heave) += outer_.at(s.x);
    sl.push_back({s.x, s.width, s.loads.added_mass, rest});
  }
  MotionState ms{q, v};
  RigidBody body = body_;
  body.g = centreToG();
  const EquationOfMotion e = assemble(body, ms, sl);
  // Free DOFs only: held ones have zero acceleration, prescribed ones their given one.
  std::vector<int> fr;
  acc_.setZero();
  for (std::size_t k = 0; k < 4; ++k) {
    if (spec_.free[k]) fr.push_back(static_cast<int>(k));
    if (spec_.prescribed[k]) acc_(static_cast<int>(k)) = spec_.prescribed[k](t_).a;
  }
  if (!fr.empty()) {
    const int m = static_cast<int>(fr.size());
    Eigen::MatrixXd a(m, m);
    Eigen::VectorXd b(m);
    const Eigen::Vector4d known = e.rhs - e.matrix * acc_;  // acc_ holds only the prescribed part here
    for (int i = 0; i < m; ++i) {
      b(i) = known(fr[i]);
      for (int j = 0; j < m; ++j) a(i, j) = e.matrix(fr[i], fr[j]);
    }
    const Eigen::VectorXd x = a.partialPivLu().solve(b);
    for (int i = 0; i < m; ++i) acc_(fr[i]) = x(i);
  }
  if (spec_.share)  // loads from other processes are checked here too
    for (const auto& st : stations_)
      if (!finiteLoads(st.loads))
        throw NumericalFault("non-finite section loads received from the plane's owner", "reduce numerics.dt", st.id,
                             steps_, t_);
  if (!acc_.allFinite())
    throw NumericalFault("non-finite body acceleration (the mass matrix of eq. (4) is singular or the loads overflow)",
                         "check condition.mass, condition.kxx and condition.kyy, or reduce numerics.dt", -1, steps_, t_);
  load_ = e.hydrodynamic_rest - e.hydrodynamic_mass * acc_;
  yaw_moment_ = yawMomentNow();
}

double ShipDriver::yawMomentNow() const {
  const DofState yaw = spec_.yaw ? spec_.yaw(t_) : DofState{};
  double n = 0;
  for (const auto& s : stations_) {
    Eigen::Vector3d plane_acc = stationMotion(acc_, s.x);
    plane_acc(Sway) += yawAcceleration(yaw, s.x, spec_.speed);
    const double sway_force = s.loads.rest(Sway) - s.loads.added_mass.row(Sway).dot(plane_acc);
    n += s.x * sway_force * s.width;
  }
  return n;
}

section::Kinematics ShipDriver::planeKinematics(const Eigen::Vector4d& q, const Eigen::Vector4d& v, double lever,
                                                double t) const {
  section::Kinematics k;
  k.x = stationMotion(q, lever);
  k.v = stationMotion(v, lever);
  const double lever_rate = -spec_.speed;
  k.v(Heave) -= lever_rate * q(Pitch);
  if (spec_.yaw) {
    const DofState yaw = spec_.yaw(t);
    k.x(Sway) += lever * yaw.x;
    k.v(Sway) += lever * yaw.v + lever_rate * yaw.x;
  }
  return k;
}

void ShipDriver::applyPrescribed(double t, Eigen::Vector4d& q, Eigen::Vector4d& v) const {
  for (std::size_t k = 0; k < 4; ++k)
    if (spec_.prescribed[k]) {
      const DofState p = spec_.prescribed[k](t);
      q(static_cast<int>(k)) = p.x, v(static_cast<int>(k)) = p.v;
    }
}

Eigen::Vector3d ShipDriver::centreToG() const {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(state_.position(Pitch), Vec3::UnitY()) *
                             Eigen::AngleAxisd(state_.position(Roll), Vec3::UnitX()))
                                .toRotationMatrix();
  return r * body_.g;
}

void ShipDriver::step() {
  const double dt = spec_.dt;
  const Eigen::Vector4d q0 = state_.position, v0 = state_.velocity, a0 = acc_;
  Eigen::Vector4d q1 = q0 + dt * v0 + 0.5 * dt * dt * a0;
  Eigen::Vector4d vp = v0 + dt * a0;
  for (int k = 0; k < 4; ++k)
    if (!spec_.free[static_cast<std::size_t>(k)]) q1(k) = q0(k), vp(k) = v0(k);
  applyPrescribed(t_ + dt, q1, vp);
  // Past 90 deg of roll or pitch the planes' sections are not a floating ship's: a diverged (or
  // capsized) run, stopped here rather than carried on to overflow.
  constexpr double kRightAngle = 0.5 * std::numbers::pi;
  if (std::abs(q1(Roll)) > kRightAngle || std::abs(q1(Pitch)) > kRightAngle)
    throw NumericalFault(fmt::format("roll {:.1f} deg, pitch {:.1f} deg: beyond 90 deg the run has diverged or capsized",
                                     q1(Roll) * 180 / std::numbers::pi, q1(Pitch) * 180 / std::numbers::pi),
                         "reduce numerics.dt, or check the initial state and the mass properties", -1,
                         steps_ + 1, t_ + dt);
  const double lever_step = -spec_.speed * dt;  // a plane's lever at the end of the step
  const long n = static_cast<long>(stations_.size());
  std::vector<std::exception_ptr> errors(stations_.size());
  const std::size_t max_blobs = spec_.max_blobs;
#pragma omp parallel for schedule(dynamic, 1)
  for (long i = 0; i < n; ++i) {
    auto& s = stations_[static_cast<std::size_t>(i)];
    if (!s.model) continue;
    try {
      section::StepMotion m;
      m.start = planeKinematics(q0, v0, s.x, t_);
      m.end = planeKinematics(q1, vp, s.x + lever_step, t_ + dt);
      m.dt = dt;
      s.model->advance(t_, dt, m);
      if (max_blobs > 0) {
        const std::size_t nb = s.model->blobCount();
        if (nb > max_blobs)
          throw NumericalFault(fmt::format("{} vortex blobs, above numerics.max_blobs = {} (a runaway blob creation)",
                                           nb, max_blobs),
                               "reduce numerics.dt or raise numerics.core; raise numerics.max_blobs if the count is real");
      }
    } catch (...) {
      errors[static_cast<std::size_t>(i)] = std::current_exception();
    }
  }
  rethrowStationError(errors, steps_ + 1, t_ + dt);
  if (!q1.allFinite() || !vp.allFinite())
    throw NumericalFault("non-finite body displacement or velocity", "reduce numerics.dt", -1, steps_ + 1, t_ + dt);
  t_ += dt;
  ++steps_;
  syncPlanes();
  state_.position = q1;
  state_.velocity = vp;  // the rotation used for G in evaluate()
  evaluate(q1, vp);
  state_.velocity = v0 + 0.5 * dt * (a0 + acc_);
  applyPrescribed(t_, state_.position, state_.velocity);
  if (!state_.velocity.allFinite() || !load_.allFinite())
    throw NumericalFault("non-finite body velocity or fluid loads", "reduce numerics.dt", -1, steps_, t_);
}

void ShipDriver::save(CheckpointWriter& w) const {
  w.tag("ship-driver");
  w.f64(spec_.dt), w.f64(spec_.speed), w.i64(spec_.stations);
  w.f64(t_);
  w.i64(steps_);
  w.matrix(state_.position);
  w.matrix(state_.velocity);
  w.matrix(acc_);
  w.matrix(load_);
  w.u64(dropped_.size());
  for (long id : dropped_) w.i64(id);
  w.boolean(track_ != nullptr);
  if (track_) track_->save(w);
  w.u64(stations_.size());
  for (const auto& s : stations_) {
    w.i64(s.id), w.f64(s.x), w.f64(s.width);
    section::saveContours(w, s.section);
    section::saveLoads(w, s.loads);
    w.boolean(s.model != nullptr);  // only the planes this process owns have their state here
    if (s.model) s.model->save(w);
  }
  w.tag("ship-driver-end");
}

void ShipDriver::restore(CheckpointReader& r) {
  r.expect("ship-driver");
  const double dt = r.f64(), speed = r.f64();
  const long stations = r.i64();
  if (dt != spec_.dt || speed != spec_.speed || stations != spec_.stations)
    r.fail(fmt::format("a run with dt = {} s, speed {} m/s and {} stations (this one: {} s, {} m/s, {})", dt, speed,
                       stations, spec_.dt, spec_.speed, spec_.stations));
  t_ = r.f64();
  steps_ = r.i64();
  r.matrix(state_.position);
  r.matrix(state_.velocity);
  r.matrix(acc_);
  r.matrix(load_);
  dropped_.assign(r.count(9), 0);
  for (long& id : dropped_) id = r.i64();
  if (r.boolean() != (track_ != nullptr)) r.fail("planes of a run at another speed");
  if (track_) track_->restore(r);
  std::vector<ActiveStation> next(r.count(28));
  for (auto& s : next) {
    s.id = r.i64();
    s.x = r.f64();
    s.width = r.f64();
    s.section = section::restoreContours(r);
    s.loads = section::restoreLoads(r);
    const bool has = r.boolean();
    const bool mine = !spec_.share || spec_.share->owns(s.id);
    if (has != mine) r.fail(fmt::format("plane {} saved by {} process", s.id, has ? "its owner, not this" : "another"));
    if (has) {
      s.model = factory_(s.id);  // fresh, then its saved state
      s.model->restore(r);
    }
  }
  r.expect("ship-driver-end");
  stations_ = std::move(next);
  yaw_moment_ = yawMomentNow();
}

std::vector<section::StationView> ShipDriver::views() const {
  std::vector<section::StationView> out;
  for (auto it = stations_.rbegin(); it != stations_.rend(); ++it) {  // fore to aft
    if (!it->model) continue;
    section::StationView v = it->model->view();
    v.id = it->id;
    v.x = it->x;
    out.push_back(std::move(v));
  }
  return out;
}

Eigen::Vector2d stripEquilibrium(const ShipModel& model, const DriverSpec& spec, double rho, int iterations) {
  // The driver's own sections (same layout, same cut) with hydrostatic stations, all DOFs held; at
  // rest, so without the shallow-water outer flow of a speed (a PMM's sinkage is measured from here).
  DriverSpec s = spec;
  s.free = {false, false, false, false};
  s.outer_flow_depth = 0;
  const double g = spec.gravity;
  auto loadsAt = [&](double heave, double pitch) {
    s.initial_position = Eigen::Vector4d(0, heave, 0, pitch);
    s.initial_velocity.setZero();
    ShipDriver d(model, s, [&](long) -> std::unique_ptr<section::StationModel> {
      struct Hydro : section::StationModel {
        std::vector<section::Contour> loops;
        section::cplx ref = 0;
        double rho = 0, g = 0;
        void setSection(const std::vector<section::Contour>& l, section::cplx r) override { loops = l, ref = r; }
        section::SectionLoads loads(double, const section::Kinematics& k) override {
          section::SectionLoads out;
          const section::Vec2 c(ref.real(), ref.imag());
          for (const auto& loop : loops)
            out.rest += section::hydrostaticLoads(section::moved(loop, c, k.x(2), k.x(0), k.x(1)),
                                                  ref + section::cplx(k.x(0), k.x(1)), rho, g);
          return out;
        }
        void advance(double, double, const section::StepMotion&) override {}
        section::StationView view() const override { return {}; }
      };
      auto h = std::make_unique<Hydro>();
      h->rho = rho, h->g = g;
      return h;
    });
    // Residual: heave force minus weight, pitch moment minus the weight's moment about O^.
    const Eigen::Vector3d og = d.centreToG();
    return Eigen::Vector2d(d.fluidLoads()(Heave) - model.mass * g, d.fluidLoads()(Pitch) + model.mass * g * og.x());
  };
  Eigen::Vector2d x(0, 0);
  const bool pitch_free = spec.free[Pitch];
  const double dz = 1e-4 * std::max(1e-3, std::abs(model.calm.draft)), dp = 1e-5;
  for (int it = 0; it < iterations; ++it) {
    const Eigen::Vector2d r = loadsAt(x(0), x(1));
    Eigen::Matrix2d j;
    j.col(0) = (loadsAt(x(0) + dz, x(1)) - r) / dz;
    j.col(1) = (loadsAt(x(0), x(1) + dp) - r) / dp;
    Eigen::Vector2d dx;
    if (pitch_free) {
      dx = -j.partialPivLu().solve(r);
    } else {
      dx = Eigen::Vector2d(-r(0) / j(0, 0), 0);
    }
    x += dx;
    if (std::abs(dx(0)) < 1e-9 * std::max(1e-3, std::abs(model.calm.draft)) && std::abs(dx(1)) < 1e-10) break;
  }
  return x;
}

}  // namespace ssfsrvm::ship
