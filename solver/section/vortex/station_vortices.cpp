#include "solver/section/vortex/station_vortices.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "solver/common/error.hpp"
#include "solver/section/loads.hpp"
#include "solver/section/vortex/population.hpp"

namespace ssfsrvm::section::vortex {

namespace {
constexpr double kPi = std::numbers::pi;
// Blobs within kFrameNear body reaches (the largest distance of a wall node from ref) move with the
// body frame, beyond kFrameFar with the earth frame, blended linearly in between.
constexpr double kFrameNear = 1.5, kFrameFar = 3.0;
const std::complex<double> I(0, 1);

// Mirror of p about the line through a, b.
std::complex<double> mirror(std::complex<double> p, std::complex<double> a, std::complex<double> b) {
  const std::complex<double> t = (b - a) / std::abs(b - a);
  return a + t * t * std::conj(p - a);
}

// Whether segments p0-p1 and a-b cross.
bool crosses(std::complex<double> p0, std::complex<double> p1, std::complex<double> a, std::complex<double> b) {
  auto cross = [](std::complex<double> u, std::complex<double> v) { return u.real() * v.imag() - u.imag() * v.real(); };
  const double d1 = cross(b - a, p0 - a), d2 = cross(b - a, p1 - a);
  const double d3 = cross(p1 - p0, a - p0), d4 = cross(p1 - p0, b - p0);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Does the ray from p toward +x cross segment i (points i - 1 to i)?
bool rayCrosses(const Contour& loop, std::size_t i, std::complex<double> p) {
  const auto& q = loop.points;
  const std::size_t j = i == 0 ? q.size() - 1 : i - 1;
  if ((q[i].y() > p.imag()) == (q[j].y() > p.imag())) return false;
  return p.real() < q[j].x() + (p.imag() - q[j].y()) / (q[i].y() - q[j].y()) * (q[i].x() - q[j].x());
}

bool inside(const Contour& loop, std::complex<double> p) {
  bool in = false;
  for (std::size_t i = 0; i < loop.points.size(); ++i) in ^= rayCrosses(loop, i, p);
  return in;
}
}  // namespace

namespace {
int default_levels = StationVortices::kDefaultMergeLevels;
double default_near_cell = StationVortices::kDefaultMergeNearCell;
}  // namespace

StationVortices::StationVortices(double nu, double core, double rho, std::uint64_t seed)
    : nu_(nu), core_(core), rho_(rho), walk_(seed), merge_levels_(default_levels), merge_near_cell_(default_near_cell) {}

void StationVortices::setMergeMaxReynolds(double reynolds) {
  if (!(reynolds > 0)) throw InputError("station vortices", fmt::format("merge_max_re must be > 0 (got {})", reynolds));
  merge_max_re_ = reynolds;
}

void StationVortices::setPopulationDefaults(int levels, double near_cell_cores) {
  if (levels < 0 || !(near_cell_cores >= 0))
    throw InputError("station vortices", "population defaults: levels must be >= 0 and the wall-layer cell >= 0 cores");
  default_levels = levels, default_near_cell = near_cell_cores;
}

std::vector<double> StationVortices::slip(const SectionFlow& flow, const std::vector<cplx>& f, const Vec3d& vel) const {
  const Domain& d = flow.domain();
  const cplx ref = flow.spec().ref;
  std::vector<cplx> mids;
  for (std::size_t k = 0; k + 1 < d.body.size(); ++k) mids.push_back(0.5 * (d.z[d.body[k]] + d.z[d.body[k + 1]]));
  std::vector<cplx> w;
  velocity(mids, w);
  std::vector<double> s(mids.size());
  for (std::size_t k = 0; k < mids.size(); ++k) {
    const cplx dz = d.z[d.body[k + 1]] - d.z[d.body[k]];
    const double ds = std::abs(dz);
    const cplx t = dz / ds;
    const double up = (f[d.body[k + 1]].real() - f[d.body[k]].real()) / ds;  // d phi_p / ds
    const double ue = (w[k] * t).real();
    const cplx vb = cplx(vel(0), vel(1)) + I * vel(2) * (mids[k] - ref);  // rigid velocity, u + i v
    s[k] = up + ue - (vb * std::conj(t)).real();
  }
  return s;
}

double StationVortices::distanceToContour(const Contour& body, cplx p) {
  const auto& q = body.points;
  double best = 1e300;
  for (std::size_t i = 0, j = q.size() - 1; i < q.size(); j = i++) {
    const cplx a(q[j].x(), q[j].y()), ab = cplx(q[i].x(), q[i].y()) - a;
    const double u = std::clamp(((p - a) * std::conj(ab)).real() / std::norm(ab), 0.0, 1.0);
    best = std::min(best, std::norm(p - (a + u * ab)));
  }
  return std::sqrt(best);
}

double StationVortices::distanceToBody(const Contour& body, cplx p) const {
  const auto& q = body.points;
  if (segment_bins_.empty() || bin_points_ != q.size()) return distanceToContour(body, p);
  // The bins from p's height outward (distanceToContour's terms, so the same minimum): a segment in no
  // bin of the band y_lo..y_hi seen so far lies wholly above or below it, at least the band's gap away.
  auto term = [&](std::uint32_t i) {
    const std::size_t j = i == 0 ? q.size() - 1 : i - 1;
    const cplx a(q[j].x(), q[j].y()), ab = cplx(q[i].x(), q[i].y()) - a;
    const double u = std::clamp(((p - a) * std::conj(ab)).real() / std::norm(ab), 0.0, 1.0);
    return std::norm(p - (a + u * ab));
  };
  const long nb = static_cast<long>(segment_bins_.size());
  const long b0 = static_cast<long>(std::clamp((p.imag() - bin_y0_) / bin_h_, 0.0, static_cast<double>(nb - 1)));
  double best = 1e300;
  for (std::uint32_t i : segment_bins_[static_cast<std::size_t>(b0)]) best = std::min(best, term(i));
  for (long lo = b0, hi = b0;;) {
    // The band's gap below and above p (bins lo..hi cover y0 + lo h .. y0 + (hi + 1) h); none past the end bins.
    const double below = lo > 0 ? p.imag() - (bin_y0_ + static_cast<double>(lo) * bin_h_) : 1e300;
    const double above = hi < nb - 1 ? bin_y0_ + static_cast<double>(hi + 1) * bin_h_ - p.imag() : 1e300;
    const double gap = std::min(below, above);
    if (gap >= 1e300 || gap * gap > best * (1 + 1e-9)) break;
    const long b = below <= above ? --lo : ++hi;
    for (std::uint32_t i : segment_bins_[static_cast<std::size_t>(b)]) best = std::min(best, term(i));
  }
  return std::sqrt(best);
}

void StationVortices::setBodyBox(const Contour* body) {
  if (!body || body->points.empty()) return;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& p : body->points) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  box_lo_ = {x0, y0}, box_hi_ = {x1, y1};
  const auto& q = body->points;
  const std::size_t nb = std::clamp<std::size_t>(q.size() / 3, 1, 256);
  bin_pad_ = 1e-9 * std::max(x1 - x0, y1 - y0);
  bin_y0_ = y0 - bin_pad_;
  bin_h_ = std::max((y1 - y0 + 2 * bin_pad_) / static_cast<double>(nb), 1e-300);
  segment_bins_.assign(nb, {});
  bin_points_ = q.size();
  for (std::size_t i = 0, j = q.size() - 1; i < q.size(); j = i++) {
    const double lo = std::min(q[i].y(), q[j].y()) - bin_pad_, hi = std::max(q[i].y(), q[j].y()) + bin_pad_;
    const auto b0 = static_cast<std::size_t>(std::clamp((lo - bin_y0_) / bin_h_, 0.0, static_cast<double>(nb - 1)));
    const auto b1 = static_cast<std::size_t>(std::clamp((hi - bin_y0_) / bin_h_, 0.0, static_cast<double>(nb - 1)));
    for (std::size_t b = b0; b <= b1; ++b) segment_bins_[b].push_back(static_cast<std::uint32_t>(i));
  }
}

void StationVortices::segmentsAt(double y0, double y1, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (segment_bins_.empty()) return;
  const double nb = static_cast<double>(segment_bins_.size() - 1);
  const auto b0 = static_cast<std::size_t>(std::clamp((std::min(y0, y1) - bin_pad_ - bin_y0_) / bin_h_, 0.0, nb));
  const auto b1 = static_cast<std::size_t>(std::clamp((std::max(y0, y1) + bin_pad_ - bin_y0_) / bin_h_, 0.0, nb));
  for (std::size_t b = b0; b <= b1; ++b) out.insert(out.end(), segment_bins_[b].begin(), segment_bins_[b].end());
  if (b1 > b0) {
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
}

void StationVortices::reflect(const SectionFlow& flow, const Contour* body, cplx from, cplx& to) const {
  const Domain& d = flow.domain();
  // A move whose box misses the body's box crosses no segment of it, and a point outside the box
  // is not inside: the tests below would find nothing (the same result, without the O(segments) loops).
  auto boxMisses = [&](cplx a, cplx b) {
    return std::max(a.real(), b.real()) < box_lo_.real() || std::min(a.real(), b.real()) > box_hi_.real() ||
           std::max(a.imag(), b.imag()) < box_lo_.imag() || std::min(a.imag(), b.imag()) > box_hi_.imag();
  };
  if (body && !boxMisses(from, to)) {
    const auto& q = body->points;
    // Only the segments of the move's heights, in the full loop's order: the same first crossing and
    // the same inside parity as loops over all segments (bins from setBodyBox; all when they are stale).
    thread_local std::vector<std::uint32_t> cand;
    const bool binned = !segment_bins_.empty() && bin_points_ == q.size();
    auto candidates = [&](double y0, double y1) {
      if (binned) return segmentsAt(y0, y1, cand);
      cand.resize(q.size());
      for (std::uint32_t i = 0; i < cand.size(); ++i) cand[i] = i;
    };
    for (int pass = 0; pass < 2; ++pass) {  // twice: a mirror can land across another segment
      if (boxMisses(from, to)) break;
      candidates(from.imag(), to.imag());
      for (std::uint32_t i : cand) {
        const std::size_t j = i == 0 ? q.size() - 1 : i - 1;
        const cplx a(q[j].x(), q[j].y()), b(q[i].x(), q[i].y());
        if (crosses(from, to, a, b)) {
          to = mirror(to, a, b);
          break;
        }
      }
    }
    bool in = false;
    if (!boxMisses(to, to)) {
      candidates(to.imag(), to.imag());
      for (std::uint32_t i : cand) in ^= rayCrosses(*body, i, to);
    }
    if (in) {
      // The nearest segment's mirror.
      double best = 1e300;
      cplx m = to;
      for (std::size_t i = 0, j = q.size() - 1; i < q.size(); j = i++) {
        const cplx a(q[j].x(), q[j].y()), b(q[i].x(), q[i].y()), ab = b - a;
        const double s = std::clamp(((to - a) * std::conj(ab)).real() / std::norm(ab), 0.0, 1.0);
        const double e = std::abs(to - (a + s * ab));
        if (e < best) best = e, m = mirror(to, a, b);
      }
      to = m;
    }
  }
  // Shear-free surface: stay a core below z = 0. Walls and bottom: mirror.
  if (to.imag() > -core_) to = {to.real(), -2 * core_ - to.imag()};
  if (to.real() > d.half_length) to = {2 * d.half_length - to.real(), to.imag()};
  if (to.real() < -d.half_length) to = {-2 * d.half_length - to.real(), to.imag()};
  if (to.imag() < -d.depth) to = {to.real(), -2 * d.depth - to.imag()};
}

void StationVortices::step(const SectionFlow& flow, const Eigen::VectorXd& phi, const Vec3d& vel, const Contour* body,
                           double dt) {
  const Domain& d = flow.domain();
  setBodyBox(body);
  // 0. The wall load over the interval since the last creation (before this one's flux). Its boundary
  // solution is the creation's (the same blobs, phi and vel).
  // The wall vorticity of these blobs is also the first part of the vortex-force load's, whose sum
  // over the blobs then goes on over the created ones (addWallVorticity: the same sums, in the same order).
  std::vector<cplx> f_before;
  std::vector<double> om;
  const std::size_t blobs_before = z_.size();
  if (flow.hasBody()) {
    const auto wb = wallPotential(flow, phi, vel, &mismatch_, &f_before);
    addWallVorticity(flow, 0, om);
    if (w_after_.size() == wb.size()) {
      std::vector<double> val(d.size(), 0.0);
      for (std::size_t k = 0; k < d.body.size(); ++k) val[d.body[k]] = (wb[k] - w_after_[k]) / dt;
      wall_load_ = rho_ * bodyIntegral(d, val, flow.spec().ref) + friction(flow, om);
      has_wall_load_ = true;
    }
  }
  // 1. Creation.
  const bool sheets = layer_ == WallLayer::Sheets && flow.hasBody();
  std::vector<double> sheet_u, sheet_v;
  if (sheets) {
    WallChain next = WallChain::of(d, surface_band_ * core_, corner_angle_);
    // A deforming section (forward speed): the wall moves along its normal, and so does the fluid on
    // it, so each sheet goes to the nearest point of the new wall (kept at its arclength from the
    // starboard waterline, a growing girth slides the layer toward starboard; on a box growing by 8 %/s
    // the mean roll moment did not show it beyond the walk's noise: not measured to matter).
    if (remap_sheets_ && chain_.panels() > 0 && sheets_.size() > 0 && next.node != chain_.node) remapSheets(chain_, next);
    chain_ = std::move(next);
    ref_ = flow.spec().ref, reach_ = 0;  // for the released blobs' frame weight (as in step 2)
    for (int k : d.body) reach_ = std::max(reach_, std::abs(d.z[k] - ref_));
    const auto& f = f_before;
    const auto U = slip(flow, f, vel);  // the outer flow's slip: the sheets are not in it
    auto defect = sheets_.wallDefect(chain_);
    double s2 = 0;
    std::size_t n2 = 0;
    for (std::size_t k = 0; k < U.size(); ++k)
      if (chain_.creates[k]) s2 += (U[k] - defect[k]) * (U[k] - defect[k]), ++n2;
    slip_rms_[0] = std::sqrt(s2 / static_cast<double>(std::max<std::size_t>(n2, 1))), slip_rms_[1] = 0;
    const std::size_t first = sheets_.size();
    // Largest sheet strength: the largest creation-panel slip met so far over sheet_split_ (a running
    // maximum, so that the resolution does not fall as the slip passes through zero at reversal).
    for (std::size_t k = 0; k < U.size(); ++k)
      if (chain_.creates[k]) sheet_cap_ = std::max(sheet_cap_, std::abs(U[k]) / sheet_split_);
    if (sheet_cap_ > 0) budget_.created += sheets_.create(chain_, U, sheet_cap_);
    for (std::size_t j = first; j < sheets_.size(); ++j) budget_.created_abs += std::abs(sheets_.strengths()[j] * sheets_.lengths()[j]);
    sheet_defect_ = sheets_.wallDefect(chain_);
    sheet_omega_ = sheets_.wallVorticity(chain_, dt);
    sheets_.velocities(chain_, U, sheet_u, sheet_v);
    sheet_force_ = sheetForce(flow, sheet_u, sheet_v);
  }
  if (flow.hasBody() && !sheets) {
    // The row's strength is corrected on the slip it leaves (creation_passes_ times in all): one
    // pass leaves about a third of the slip (the wall response of a row one core off is not the
    // flat-sheet erf(1) everywhere, least at the corners).
    const std::size_t first = z_.size();
    std::vector<std::size_t> row(d.body.size(), static_cast<std::size_t>(-1));
    for (int pass = 0; pass < creation_passes_; ++pass) {
      const auto f = pass == 0 ? std::move(f_before) : flow.solveBoundary(phi, vel);
      const auto s = slip(flow, f, vel);
      double s2 = 0;
      std::size_t n2 = 0;
      for (std::size_t k = 0; k < s.size(); ++k) {
        const cplx dz = d.z[d.body[k + 1]] - d.z[d.body[k]];
        const cplx p = 0.5 * (d.z[d.body[k]] + d.z[d.body[k + 1]]) - I * dz / std::abs(dz) * core_;
        if (p.imag() <= -surface_band_ * core_) s2 += s[k] * s[k], ++n2;  // the creation panels only
      }
      slip_rms_[std::min(pass, 1)] = std::sqrt(s2 / static_cast<double>(std::max<std::size_t>(n2, 1)));
      for (std::size_t k = 0; k + 1 < d.body.size(); ++k) {
        const cplx dz = d.z[d.body[k + 1]] - d.z[d.body[k]];
        const double ds = std::abs(dz);
        const double g = s[k] * ds / std::erf(creation_offset_);
        if (pass == 0) {
          const cplx N = -I * dz / ds;
          cplx p = 0.5 * (d.z[d.body[k]] + d.z[d.body[k + 1]]) + creation_offset_ * core_ * N;
          if (p.imag() > -surface_band_ * core_) continue;  // next to the waterline: not created (see the header)
          reflect(flow, body, p, p);
          row[k] = z_.size();
          z_.push_back(p);
          g_.push_back(g);
          u_.push_back(0);
        } else {
          if (row[k] == static_cast<std::size_t>(-1)) continue;
          g_[row[k]] += g;
        }
        budget_.created += g;
      }
      touch();
    }
    for (std::size_t j = first; j < z_.size(); ++j) budget_.created_abs += std::abs(g_[j]);
  }
  // The boundary solution after the creation: the vortex-force load's and the predictor's.
  std::vector<cplx> f_after;
  if (flow.hasBody()) w_after_ = wallPotential(flow, phi, vel, nullptr, &f_after);
  if (z_.empty() && sheets) {
    // Only sheets so far: their load, then their move.
    addWallVorticity(flow, blobs_before, om);
    recordVortexLoad(flow, f_after, {}, vel, {}, {}, std::move(om));
    moveSheets(flow, vel, sheet_u, sheet_v, dt);
    budget_.total = sheets_.circulation();
    for (double g : g_) budget_.total += g;
    return;
  }
  if (z_.empty()) {
    vortex_load_ = Vec3d::Zero();
    for (auto& p : vortex_parts_) p = Vec3d::Zero();
    has_vortex_load_ = flow.hasBody();
    return;
  }
  // 2. Convection (Heun), relative to the body near it: the flow is solved on the section at rest
  // (the linear model), so positions near the body are body-frame positions. Moving them with the
  // earth-frame velocity would carry them through the resting wall with the body's normal velocity
  // (the transpiration of the linear body condition) by up to the motion amplitude.
  const std::vector<cplx> z0 = z_;
  const cplx ref = flow.spec().ref;
  ref_ = ref, reach_ = 0;
  if (flow.hasBody())
    for (int k : d.body) reach_ = std::max(reach_, std::abs(d.z[k] - ref));
  auto frame = [&](cplx p) {  // u + i v of the body frame at p, blended to zero away from the body
    return bodyFrameWeight(p) * (cplx(vel(0), vel(1)) + I * vel(2) * (p - ref));
  };
  const auto f1 = flow.hasBody() ? std::move(f_after) : flow.solveBoundary(phi, vel);
  std::array<std::vector<cplx>, 3> mode_velocity;
  const auto w1 = blobVelocity(flow, f1, flow.hasBody() ? &mode_velocity : nullptr);
  std::vector<cplx> u1(z_.size()), fr(z_.size());
  for (std::size_t j = 0; j < z_.size(); ++j) fr[j] = frame(z0[j]), u1[j] = std::conj(w1[j]) - fr[j];
  if (flow.hasBody()) {
    addWallVorticity(flow, blobs_before, om);
    recordVortexLoad(flow, f1, u1, vel, mode_velocity, fr, std::move(om));
  }
  for (std::size_t j = 0; j < z_.size(); ++j) {
    cplx p = z0[j] + dt * u1[j];
    reflect(flow, body, z0[j], p);
    z_[j] = p;
  }
  touch();
  const auto w2 = blobVelocity(flow, flow.solveBoundary(phi, vel));
  // 3-4. Convection's corrector, random walk, reflection.
  const double sig = std::sqrt(2 * nu_ * dt);
  for (std::size_t j = 0; j < z_.size(); ++j) {
    u_[j] = 0.5 * std::conj(w1[j] + w2[j]);  // earth frame: the rate of the blobs' potential
    cplx p = z0[j] + dt * 0.5 * (u1[j] + std::conj(w2[j]) - frame(z_[j]));
    reflect(flow, body, z0[j], p);
    double a, b;
    walk_.normal2(a, b);
    cplx q = p + sig * cplx(a, b);
    reflect(flow, body, p, q);
    z_[j] = q;
  }
  touch();
  if (sheets) moveSheets(flow, vel, sheet_u, sheet_v, dt);  // after the blobs' draws: their sequence is the blob layer's
  // 5. Removal in the beaches.
  const double keep = d.half_length - flow.spec().beach.length;
  bool any = false;
  for (cplx p : z_) any = any || std::abs(p.real()) > keep || p.imag() > -surface_band_ * core_;
  std::vector<double> w_kept;
  removal_load_ = Vec3d::Zero();
  if (any && flow.hasBody() && removal_diagnostic_) w_kept = wallPotential(flow, phi, vel);
  std::size_t n = 0;
  for (std::size_t j = 0; j < z_.size(); ++j) {
    if (std::abs(z_[j].real()) > keep || z_[j].imag() > -surface_band_ * core_) {
      budget_.removed += g_[j];
      continue;
    }
    z_[n] = z_[j], g_[n] = g_[j], u_[n] = u_[j], ++n;
  }
  if (n != z_.size()) touch();
  z_.resize(n), g_.resize(n), u_.resize(n);
  if (!w_kept.empty()) {
    // Diagnostic: the load of the removal's jump of W if it were spread over this step.
    const auto w_gone = wallPotential(flow, phi, vel);
    std::vector<double> val(d.size(), 0.0);
    for (std::size_t k = 0; k < d.body.size(); ++k) val[d.body[k]] = (w_gone[k] - w_kept[k]) / dt;
    removal_load_ = rho_ * bodyIntegral(d, val, flow.spec().ref);
  }
  // 6. Merging away from the body (the boundary layer and the shed sheets near it stay as they are),
  // in cells that grow with the distance (population.hpp).
  ++steps_;
  if (merge_every_ > 0 && body && steps_ % merge_every_ == 0) {
    const MergeCells cells{merge_from_ * core_, merge_cell_ * core_, merge_near_cell_ * core_, merge_levels_};
    std::vector<double> side(z_.size());
    for (std::size_t k = 0; k < z_.size(); ++k) side[k] = mergeCellSide(distanceToBody(*body, z_[k]), cells);
    // A centroid of a cell across a corner could fall inside the body: that cell is left as it is.
    const MergeStats st = mergeSameSignCells(z_, g_, [&](std::size_t k) { return side[k]; }, &u_,
                                             [&](cplx c) { return !inside(*body, c); }, merge_max_re_ * nu_);
    last_merged_ = st.before - st.after, merged_away_ += last_merged_;
    touch();
  }
  budget_.total = sheets_.circulation();
  for (double g : g_) budget_.total += g;
}

void StationVortices::moveSheets(const SectionFlow& flow, const Vec3d& vel, const std::vector<double>& u,
                                 const std::vector<double>& v, double dt) {
  std::vector<SheetRelease> out;
  budget_.removed += sheets_.move(chain_, u, v, dt, walk_, out);
  const cplx ref = flow.spec().ref;
  for (const auto& r : out) {
    cplx p = r.position;
    reflect(flow, nullptr, p, p);  // the surface, walls and bottom only: the point is on the fluid side of its panel
    z_.push_back(p), g_.push_back(r.circulation);
    // Earth frame, as u_ of the blobs: the wall's rigid velocity plus the sheet's own.
    u_.push_back(r.velocity + bodyFrameWeight(p) * (cplx(vel(0), vel(1)) + I * vel(2) * (p - ref)));
  }
  touch();
}

void StationVortices::remapSheets(const WallChain& from, const WallChain& to) {
  std::vector<double> s = sheets_.arcs();
  for (double& sj : s) {
    const cplx p = from.point(sj, 0);
    double best = 1e300;
    for (std::size_t k = 0; k < to.panels(); ++k) {
      const cplx a = to.node[k], ab = to.node[k + 1] - a;
      const double u = std::clamp(((p - a) * std::conj(ab)).real() / std::norm(ab), 0.0, 1.0);
      const double e = std::norm(p - (a + u * ab));
      if (e < best) best = e, sj = to.arc[k] + u * to.length(k);
    }
  }
  sheets_.set(std::move(s), sheets_.heights(), sheets_.strengths(), sheets_.lengths());
}

Vec3d StationVortices::sheetForce(const SectionFlow& flow, const std::vector<double>& u, const std::vector<double>& v) const {
  // -rho sum Gamma (e_z x u) . grad X_k with grad X_k at the wall point (the sheets are a fraction of a
  // panel off it): dX_k/ds along t from the mode potential, n_k along n (dX_k/dn = n_k on the body).
  // u is relative to the body frame: the Prandtl velocity (relative to the wall) plus the wall's own
  // deformation velocity V_def n (forward speed; the body stream function's rate d psi_def / ds), which
  // gives the layer's -rho int U V_def dX_k/ds ds (solver/section/README.md, "Vortex-force load").
  const Domain& d = flow.domain();
  const cplx ref = flow.spec().ref;
  const auto& psi_def = flow.bodyStreamFunction();
  const bool deforming = deformation_velocity_ && psi_def.size() == d.size();
  Vec3d F = Vec3d::Zero();
  const auto& s = sheets_.arcs();
  for (std::size_t j = 0; j < s.size(); ++j) {
    const std::size_t k = chain_.panelAt(s[j]);
    const cplx t = chain_.tangent[k], N = chain_.normal(k);
    const cplx r = chain_.point(s[j], sheets_.heights()[j]) - ref;
    const double nk[3] = {N.real(), N.imag(), r.real() * N.imag() - r.imag() * N.real()};
    const double v_def = deforming ? (psi_def[d.body[k + 1]] - psi_def[d.body[k]]) / chain_.length(k) : 0.0;
    const cplx uj = u[j] * t + (v[j] + v_def) * N;
    const double gamma = sheets_.strengths()[j] * sheets_.lengths()[j];
    for (int m = 0; m < 3; ++m) {
      const auto& fm = flow.modePotential(m);
      const double dxds = (fm[d.body[k + 1]].real() - fm[d.body[k]].real()) / chain_.length(k);
      const cplx grad = dxds * t + nk[m] * N;
      F(m) -= rho_ * gamma * (I * uj * std::conj(grad)).real();
    }
  }
  return F;
}

void StationVortices::setWallLayer(WallLayer layer, double thickness, double corner_angle, int split) {
  if (split < 1) throw InputError("station vortices", fmt::format("sheets per creation at the largest slip {} (must be >= 1)", split));
  sheet_split_ = split;
  if (layer == WallLayer::Sheets && !(thickness > 0))
    throw InputError("station vortices", fmt::format("wall layer of sheets: thickness {} m (must be > 0)", thickness));
  if (!(corner_angle > 0)) throw InputError("station vortices", fmt::format("corner angle {} rad (must be > 0)", corner_angle));
  layer_ = layer, corner_angle_ = corner_angle;
  sheets_ = WallSheets(nu_, layer == WallLayer::Sheets ? thickness : 0.0);
}

std::vector<std::complex<double>> StationVortices::sheetPositions() const {
  std::vector<cplx> p;
  if (chain_.panels() == 0) return p;
  for (std::size_t j = 0; j < sheets_.size(); ++j) p.push_back(chain_.point(sheets_.arcs()[j], sheets_.heights()[j]));
  return p;
}

WallLayer parseWallLayer(const std::string& name, const std::string& where) {
  if (name == "blobs") return WallLayer::Blobs;
  if (name == "sheets") return WallLayer::Sheets;
  throw InputError(where, fmt::format("wall layer \"{}\": must be \"blobs\" or \"sheets\"", name));
}

}  // namespace ssfsrvm::section::vortex

namespace ssfsrvm::section::vortex {

std::vector<double> StationVortices::wallPotential(const SectionFlow& flow, const Eigen::VectorXd& phi, const Vec3d& vel,
                                                   double* mismatch, std::vector<cplx>* f_out) const {
  const Domain& d = flow.domain();
  auto f = flow.solveBoundary(phi, vel);
  std::vector<cplx> mids;
  for (std::size_t k = 0; k + 1 < d.body.size(); ++k) mids.push_back(0.5 * (d.z[d.body[k]] + d.z[d.body[k + 1]]));
  std::vector<cplx> w;
  velocity(mids, w);
  auto surfaceIndex = [&](int node) -> Eigen::Index {
    const auto& s = flow.surfaceNodes();
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s[i] == node) return static_cast<Eigen::Index>(i);
    return -1;
  };
  const Eigen::Index i0 = surfaceIndex(d.body.front()), i1 = surfaceIndex(d.body.back());
  std::vector<double> W(d.body.size());
  W[0] = i0 >= 0 ? phi(i0) : 0.0;
  for (std::size_t k = 0; k + 1 < d.body.size(); ++k) {
    const cplx dz = d.z[d.body[k + 1]] - d.z[d.body[k]];
    // d phi_p along the panel + the blobs' tangential velocity at its midpoint times its length.
    W[k + 1] = W[k] + (f[d.body[k + 1]].real() - f[d.body[k]].real()) + (w[k] * dz).real();
  }
  if (mismatch) *mismatch = i1 >= 0 ? W.back() - phi(i1) : 0.0;
  if (f_out) *f_out = std::move(f);
  return W;
}

namespace {
// exp(-x) underflows to exactly 0 in double beyond x = 745.13.
constexpr double kUnderflow = 750;
}  // namespace

std::vector<double> StationVortices::wallVorticity(const SectionFlow& flow) const {
  std::vector<double> om;
  addWallVorticity(flow, 0, om);
  return om;
}

void StationVortices::addWallVorticity(const SectionFlow& flow, std::size_t first, std::vector<double>& om) const {
  const Domain& d = flow.domain();
  const std::size_t np = d.body.size() > 0 ? d.body.size() - 1 : 0;
  if (first == 0 || om.size() != np) om.assign(np, 0.0);
  if (np == 0 || first >= z_.size()) return;
  const double d2 = core_ * core_;
  std::vector<cplx> mid(np), nrm(np);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (std::size_t k = 0; k < np; ++k) {
    const cplx a = d.z[d.body[k]], b = d.z[d.body[k + 1]];
    mid[k] = 0.5 * (a + b), nrm[k] = -I * (b - a);  // n into the fluid
    x0 = std::min(x0, mid[k].real()), x1 = std::max(x1, mid[k].real());
    y0 = std::min(y0, mid[k].imag()), y1 = std::max(y1, mid[k].imag());
  }
  // Pairs beyond kUnderflow cores^2 add exp(-x) = 0 exactly, so only the panels within that radius R of
  // a blob are visited: the midpoints in cells of side h >= R / 4, a blob's within `reach` cells of its own.
  // The blobs are the outer loop, in increasing index: every panel's sum has the order of the full loop.
  const double R = core_ * std::sqrt(kUnderflow);
  const double h = std::max({0.25 * R, (x1 - x0) / 200, (y1 - y0) / 200, 1e-300});
  const auto nx = static_cast<long>((x1 - x0) / h) + 1, ny = static_cast<long>((y1 - y0) / h) + 1;
  const long reach = static_cast<long>(std::ceil(R / h));
  std::vector<std::uint32_t> start(static_cast<std::size_t>(nx * ny) + 1, 0), list(np);
  auto cellOf = [&](std::size_t k) {
    return static_cast<std::size_t>(static_cast<long>((mid[k].imag() - y0) / h) * nx + static_cast<long>((mid[k].real() - x0) / h));
  };
  for (std::size_t k = 0; k < np; ++k) ++start[cellOf(k) + 1];
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < np; ++k) list[fill[cellOf(k)]++] = static_cast<std::uint32_t>(k);
  }
  for (std::size_t j = first; j < z_.size(); ++j) {
    const cplx p = z_[j];
    const double fx = std::floor((p.real() - x0) / h), fy = std::floor((p.imag() - y0) / h);
    const auto r = static_cast<double>(reach);
    if (!(fx >= -r && fx < static_cast<double>(nx) + r && fy >= -r && fy < static_cast<double>(ny) + r)) continue;
    const long cx = static_cast<long>(fx), cy = static_cast<long>(fy);
    const double gk = g_[j];
    for (long iy = std::max(cy - reach, 0L); iy <= std::min(cy + reach, ny - 1); ++iy)
      for (long ix = std::max(cx - reach, 0L); ix <= std::min(cx + reach, nx - 1); ++ix) {
        const auto c = static_cast<std::size_t>(iy * nx + ix);
        for (std::uint32_t e = start[c]; e < start[c + 1]; ++e) {
          const std::uint32_t k = list[e];
          // Each blob on the fluid side of the panel's line with its mirror image across that line, of the
          // SAME sign (the even extension of the vorticity, as MappedRvm::vortexForce): a one-sided kernel
          // sum sees only the half of a core inside the fluid and reads half the wall vorticity as the core
          // shrinks. The image is as far from m as the blob (m is on the line): its kernel doubles the
          // blob's. Blobs behind the line (round a corner) get none.
          const double x = std::norm(mid[k] - p) / d2;
          if (x > kUnderflow) continue;
          const double kernel = gk * std::exp(-x) / (kPi * d2);
          om[k] += ((p - mid[k]) * std::conj(nrm[k])).real() > 0 ? 2 * kernel : kernel;
        }
      }
  }
}

void StationVortices::setBlobs(std::vector<cplx> z, std::vector<double> g) {
  if (z.size() != g.size()) throw InputError("station blobs", fmt::format("{} positions and {} circulations", z.size(), g.size()));
  z_ = std::move(z), g_ = std::move(g);
  touch();
  u_.assign(z_.size(), cplx(0));
  budget_.total = 0;
  for (double x : g_) budget_.total += x;
}

void StationVortices::recordVortexLoad(const SectionFlow& flow, const std::vector<cplx>& f, const std::vector<cplx>& u,
                                       const Vec3d& vel, const std::array<std::vector<cplx>, 3>& wx,
                                       const std::vector<cplx>& frame, std::vector<double> om) {
  const Domain& d = flow.domain();
  const cplx ref = flow.spec().ref;
  // Vortex force: (omega x u) . grad X = Re(i omega (u + i v) dX/dz) per blob (wx = grad X_k at the blobs).
  Vec3d fv = Vec3d::Zero(), ff = Vec3d::Zero();
  for (std::size_t j = 0; j < z_.size(); ++j)
    for (int k = 0; k < 3; ++k) {
      fv(k) -= rho_ * g_[j] * (I * u[j] * wx[k][j]).real();
      ff(k) += rho_ * g_[j] * (I * frame[j] * wx[k][j]).real();
    }
  // Slip term rho int |u_s|^2 / 2 n_k ds (n = -i t out of the body, into the fluid) and the viscous
  // term -mu sum omega (dX_k - t . V_k ds) per panel; the friction -mu... + mu omega t . V_k ds is
  // friction() below, so the viscous term is friction() - mu sum omega dX_k.
  auto s = slip(flow, f, vel);
  const std::vector<double> outer_slip = s;
  if (layer_ == WallLayer::Sheets && sheet_defect_.size() == s.size()) {
    // The slip left after the sheets' creation (zero on the creation panels) and their wall vorticity.
    for (std::size_t k = 0; k < s.size(); ++k) s[k] -= sheet_defect_[k], om[k] += sheet_omega_[k];
    fv += sheet_force_;
  }
  const double mu = rho_ * nu_;
  Vec3d fs = Vec3d::Zero(), fw = Vec3d::Zero();
  for (std::size_t k = 0; k + 1 < d.body.size(); ++k) {
    const cplx a = d.z[d.body[k]], b = d.z[d.body[k + 1]], r = 0.5 * (a + b) - ref;
    const cplx nds = -I * (b - a);
    const double q = 0.5 * rho_ * s[k] * s[k];
    fs(0) += q * nds.real(), fs(1) += q * nds.imag(), fs(2) += q * (r.real() * nds.imag() - r.imag() * nds.real());
    for (int m = 0; m < 3; ++m) {
      const auto& fm = flow.modePotential(m);
      fw(m) -= mu * om[k] * (fm[d.body[k + 1]].real() - fm[d.body[k]].real());
    }
  }
  fw += friction(flow, om);
  // The earth-frame wall term (sheets; solver/section/README.md, "The vortex-force load in the earth frame"):
  // a thin layer's vortex force with velocities relative to the wall is the body-frame suction
  // rho int U^2 / 2 n_k ds of the slip U it cancels. The part U_p = d phi_p / ds - V_t of it that the station's
  // potential carries is a flow whose linear pressure the station takes at fixed points of its earth-fixed
  // domain (-rho dphi_p/dt there): its quadratic pressure there is the earth one, rho int |V_b + U_p t|^2 / 2 n_k
  // ds (the inviscid station's body_quadratic), and the difference is added here (opt-in). The elements' own velocity
  // (blobs and counter-vortices) stays relative to the wall: their positions are body-frame.
  Vec3d fe = Vec3d::Zero(), fl = Vec3d::Zero();
  if (layer_ == WallLayer::Sheets) {  // computed when off too (a diagnostic then, not in the load)
    double blob_sum = 0;
    for (double g : g_) blob_sum += g;
    for (std::size_t k = 0; k + 1 < d.body.size(); ++k) {
      const cplx a = d.z[d.body[k]], b = d.z[d.body[k + 1]], r = 0.5 * (a + b) - ref;
      const double ds = std::abs(b - a);
      const cplx t = (b - a) / ds, nds = -I * (b - a);
      const cplx vb = cplx(vel(0), vel(1)) + I * vel(2) * r;  // rigid velocity, u + i v
      const double vt = (vb * std::conj(t)).real();
      const double up = (f[d.body[k + 1]].real() - f[d.body[k]].real()) / ds - vt;
      const double q = rho_ * (up * vt + 0.5 * std::norm(vb));  // (|V_b + U_p t|^2 - U_p^2) / 2
      fe(0) += q * nds.real(), fe(1) += q * nds.imag(), fe(2) += q * (r.real() * nds.imag() - r.imag() * nds.real());
      // Diagnostic variant: the whole outer slip but the counter-vortices' (the bound circulation's) part.
      const cplx wcv = has_centre_ ? std::conj(-I * (-blob_sum) / (2 * kPi * (0.5 * (a + b) - c_))) : cplx(0);  // u + i v, vortex -sum Gamma at c
      const double ul = (k < outer_slip.size() ? outer_slip[k] : up) - (wcv * std::conj(t)).real();
      const double ql = rho_ * (ul * vt + 0.5 * std::norm(vb));
      fl(0) += ql * nds.real(), fl(1) += ql * nds.imag(), fl(2) += ql * (r.real() * nds.imag() - r.imag() * nds.real());
    }
  }
  vortex_parts_[0] = fv, vortex_parts_[1] = fw, vortex_parts_[2] = fs, vortex_parts_[3] = ff, vortex_parts_[4] = fe, vortex_parts_[5] = fl;
  vortex_load_ = fv + fw + fs;
  if (earth_wall_) vortex_load_ += fe;
  has_vortex_load_ = true;
}

Vec3d StationVortices::friction(const SectionFlow& flow, const std::vector<double>& om) const {
  const Domain& d = flow.domain();
  const cplx ref = flow.spec().ref;
  const double mu = rho_ * nu_;
  Vec3d F = Vec3d::Zero();
  for (std::size_t k = 0; k + 1 < d.body.size(); ++k) {
    const cplx a = d.z[d.body[k]], b = d.z[d.body[k + 1]], m = 0.5 * (a + b);
    const double ds = std::abs(b - a);
    const cplx t = (b - a) / ds;
    const double omega = om[k];
    const cplx dF = mu * omega * t * ds;
    const cplx r = m - ref;
    F(0) += dF.real();
    F(1) += dF.imag();
    F(2) += r.real() * dF.imag() - r.imag() * dF.real();
  }
  return F;
}

}  // namespace ssfsrvm::section::vortex

namespace ssfsrvm::section::vortex {

std::complex<double> wettedCentroid(const Contour& body) {
  using cplx = std::complex<double>;
  // The area centroid of the part below z = 0 (the contour clipped by the half plane): inside a
  // convex wetted part, unlike the mean of the points, which crowd where the contour is refined.
  std::vector<cplx> clip;
  const auto& q = body.points;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const cplx a(q[i].x(), q[i].y()), b(q[(i + 1) % q.size()].x(), q[(i + 1) % q.size()].y());
    if (a.imag() <= 0) clip.push_back(a);
    if ((a.imag() < 0) != (b.imag() < 0) && a.imag() != b.imag()) clip.push_back(a + (b - a) * (-a.imag() / (b.imag() - a.imag())));
  }
  double area = 0;
  cplx m = 0;
  for (std::size_t i = 0; i < clip.size(); ++i) {
    const cplx a = clip[i], b = clip[(i + 1) % clip.size()];
    const double cr = a.real() * b.imag() - b.real() * a.imag();
    area += cr, m += cr * (a + b);
  }
  if (std::abs(area) < 1e-300) throw InputError("section", "has no wetted area below the calm surface");
  return m / (3 * area);
}

}  // namespace ssfsrvm::section::vortex

namespace ssfsrvm::section::vortex {

void StationVortices::save(CheckpointWriter& w) const {
  w.tag("station-vortices");
  w.f64(nu_), w.f64(core_), w.f64(c_.real()), w.f64(c_.imag());
  walk_.save(w);
  w.u64(z_.size());
  for (std::size_t j = 0; j < z_.size(); ++j) w.f64(z_[j].real()), w.f64(z_[j].imag()), w.f64(u_[j].real()), w.f64(u_[j].imag());
  w.doubles(g_);
  w.f64(budget_.created), w.f64(budget_.removed), w.f64(budget_.total), w.f64(budget_.created_abs);
  w.doubles(w_after_);
  w.matrix(wall_load_), w.matrix(removal_load_);
  w.boolean(has_wall_load_);
  w.matrix(vortex_load_);
  for (int i = 0; i < 3; ++i) w.matrix(vortex_parts_[i]);  // the frame part is a diagnostic of the last step
  w.boolean(has_vortex_load_);
  w.f64(mismatch_);
  w.i64(steps_);
  w.boolean(layer_ == WallLayer::Sheets);
  if (layer_ == WallLayer::Sheets) {
    sheets_.save(w), w.f64(sheet_cap_);
    chain_.save(w);  // the last step's chain (where the sheets are drawn until the next step)
  }
}

void StationVortices::restore(CheckpointReader& r) {
  r.expect("station-vortices");
  const double nu = r.f64(), core = r.f64(), cr = r.f64(), ci = r.f64();
  if (nu != nu_ || core != core_ || cplx(cr, ci) != c_) r.fail("station vortices of another viscosity, core or centre");
  walk_.restore(r);
  const std::size_t n = r.count(4 * 9);
  z_.resize(n), u_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double x = r.f64(), y = r.f64(), ux = r.f64(), uy = r.f64();
    z_[j] = {x, y}, u_[j] = {ux, uy};
  }
  g_ = r.doubles();
  if (g_.size() != n) r.fail("blob circulations that do not match the positions");
  touch();
  budget_.created = r.f64(), budget_.removed = r.f64(), budget_.total = r.f64(), budget_.created_abs = r.f64();
  w_after_ = r.doubles();
  r.matrix(wall_load_), r.matrix(removal_load_);
  has_wall_load_ = r.boolean();
  r.matrix(vortex_load_);
  for (int i = 0; i < 3; ++i) r.matrix(vortex_parts_[i]);
  has_vortex_load_ = r.boolean();
  mismatch_ = r.f64();
  steps_ = r.i64();
  if (r.boolean() != (layer_ == WallLayer::Sheets)) r.fail("station vortices of another wall layer (blobs / sheets)");
  if (layer_ == WallLayer::Sheets) {
    sheets_.restore(r), sheet_cap_ = r.f64();
    chain_ = WallChain::restore(r);
  }
}

}  // namespace ssfsrvm::section::vortex

namespace ssfsrvm::section::vortex {

double StationVortices::bodyFrameWeight(cplx p) const {
  if (reach_ <= 0) return 0;
  const double r = std::abs(p - ref_) / reach_;
  return r <= kFrameNear ? 1.0 : r >= kFrameFar ? 0.0 : (kFrameFar - r) / (kFrameFar - kFrameNear);
}

std::complex<double> StationVortices::earthPosition(cplx p, const Vec3d& x) const {
  const cplx moved = ref_ + cplx(x(0), x(1)) + std::exp(I * x(2)) * (p - ref_);
  return p + bodyFrameWeight(p) * (moved - p);
}

}  // namespace ssfsrvm::section::vortex
