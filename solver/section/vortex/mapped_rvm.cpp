#include "solver/section/vortex/mapped_rvm.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "solver/common/error.hpp"
#include "solver/fast/velocity.hpp"
#include "solver/section/vortex/population.hpp"

namespace ssfsrvm::section::vortex {

namespace {
constexpr double kPi = std::numbers::pi;
const cplx I(0, 1);
}  // namespace

MappedRvm::MappedRvm(const MappedRvmSpec& spec) : s_(spec), R_(spec.radius), walk_(spec.seed) {
  if (!(spec.radius > 0)) throw InputError("vortex body", fmt::format("radius must be positive ({})", spec.radius));
  if (spec.panels < 8 || spec.panels % 2) throw InputError("vortex body", fmt::format("panels must be even and >= 8 ({})", spec.panels));
  if (!(spec.dt > 0)) throw InputError("vortex body", fmt::format("dt must be positive ({})", spec.dt));
  if (!(spec.nu >= 0)) throw InputError("vortex body", fmt::format("nu must be >= 0 ({})", spec.nu));
  if (spec.wall_sheets) {
    if (spec.shape != MappedShape::Circle) throw InputError("vortex body", "the wall layer of sheets is for the circle only (not the plate)");
    if (!(spec.nu > 0) || !spec.diffuse) throw InputError("vortex body", fmt::format("the wall layer of sheets needs diffusion (nu {})", spec.nu));
    if (spec.sheet_split < 1) throw InputError("vortex body", fmt::format("sheet_split must be >= 1 ({})", spec.sheet_split));
    if (spec.sheet_thickness < 0) throw InputError("vortex body", fmt::format("sheet_thickness must be >= 0 ({})", spec.sheet_thickness));
    chain_ = WallChain::circle(R_, spec.panels);
    sheets_ = WallSheets(spec.nu, spec.sheet_thickness > 0 ? spec.sheet_thickness : 4 * std::sqrt(2 * spec.nu * spec.dt));
  }
  core_ = spec.core > 0 ? spec.core : 2 * kPi * R_ / spec.panels;
  const int N = spec.panels;
  const double dth = 2 * kPi / N;
  for (int k = 0; k < N; ++k) {
    mid_.push_back(R_ * std::exp(I * (dth * (k + 0.5))));
    birth_.push_back((R_ + R_ * dth) * std::exp(I * (dth * (k + 0.5))));
  }
}

double MappedRvm::zetaCore(cplx zeta) const {
  // delta / |z'|, at most two zeta-panels next to a plate tip (where |z'| -> 0).
  return std::min(core_ / std::max(std::abs(dmap(zeta)), 1e-12), 2 * R_ * 2 * kPi / s_.panels);
}

cplx MappedRvm::map(cplx z) const { return s_.shape == MappedShape::Circle ? z : z + R_ * R_ / z; }
cplx MappedRvm::dmap(cplx z) const { return s_.shape == MappedShape::Circle ? cplx(1) : 1.0 - R_ * R_ / (z * z); }
cplx MappedRvm::d2map(cplx z) const { return s_.shape == MappedShape::Circle ? cplx(0) : 2 * R_ * R_ / (z * z * z); }

cplx MappedRvm::outside(cplx z) const {
  if (s_.shape == MappedShape::Circle) return z;
  const cplx q = std::sqrt(z * z - 4 * R_ * R_);
  const cplx a = 0.5 * (z + q), b = 0.5 * (z - q);
  return std::abs(a) >= std::abs(b) ? a : b;
}

cplx MappedRvm::inverse(cplx z, cplx near) const {
  cplx zeta = z;
  if (s_.shape == MappedShape::Plate) {
    const cplx q = std::sqrt(z * z - 4 * R_ * R_);
    const cplx a = 0.5 * (z + q), b = 0.5 * (z - q);
    zeta = std::abs(a - near) <= std::abs(b - near) ? a : b;
  }
  if (std::abs(zeta) < R_) zeta = R_ * R_ / std::conj(zeta);  // reflection at the wall
  return zeta;
}

double MappedRvm::bodyArea() const { return s_.shape == MappedShape::Circle ? kPi * R_ * R_ : 0.0; }

std::vector<cplx> MappedRvm::positions() const {
  std::vector<cplx> z;
  z.reserve(zeta_.size());
  for (cplx c : zeta_) z.push_back(map(c));
  return z;
}

cplx MappedRvm::onCircle(double arc, double height) const { return (R_ + height) * std::exp(I * (arc / R_)); }

cplx MappedRvm::sheetZeta(std::size_t j) const { return onCircle(sheets_.arcs()[j], sheets_.heights()[j]); }

std::vector<cplx> MappedRvm::sheetPositions() const {
  std::vector<cplx> z;
  for (std::size_t j = 0; j < sheets_.size(); ++j) z.push_back(sheetZeta(j));
  return z;
}

cplx MappedRvm::impulse() const {
  // Dipole moment at infinity of the blobs and their images: z ~ zeta there, so the zeta positions.
  // A sheet counts as a blob at its height (with its image): about 2 y Gamma, none at the wall.
  double ix = 0, iy = 0;
  for (std::size_t j = 0; j < zeta_.size(); ++j) {
    const cplx d = zeta_[j] - R_ * R_ / std::conj(zeta_[j]);
    ix += gamma_[j] * d.imag();
    iy -= gamma_[j] * d.real();
  }
  for (std::size_t j = 0; j < sheets_.size(); ++j) {
    const cplx z = sheetZeta(j), d = z - R_ * R_ / std::conj(z);
    const double g = sheets_.strengths()[j] * sheets_.lengths()[j];
    ix += g * d.imag();
    iy -= g * d.real();
  }
  return {ix, iy};
}

double MappedRvm::addedMass(double rho, bool normal) const {
  // Circle: rho pi R^2 in any direction; plate (chord 4R): rho pi (2R)^2 normal to it, 0 along it.
  if (s_.shape == MappedShape::Circle) return rho * kPi * R_ * R_;
  return normal ? rho * kPi * 4 * R_ * R_ : 0.0;
}

void MappedRvm::velocities(cplx w_inf, const std::vector<cplx>& zeta, std::vector<cplx>& w_blobs,
                           const std::vector<cplx>& wall, std::vector<cplx>& w_wall, bool at_blobs) const {
  const std::size_t n = zeta.size();
  fast::BlobSet src;
  src.reserve(2 * n);
  std::vector<cplx> dz(n);
  for (std::size_t j = 0; j < n; ++j) {
    dz[j] = dmap(zeta[j]);
    const double cz = zetaCore(zeta[j]);
    const cplx im = R_ * R_ / std::conj(zeta[j]);
    src.push_back(zeta[j].real(), zeta[j].imag(), gamma_[j], cz);
    src.push_back(im.real(), im.imag(), -gamma_[j], cz);
  }
  fast::PointSet tg;
  const std::size_t nb = at_blobs ? n : 0;  // targets: the blobs (or none), then the wall points
  if (at_blobs)
    for (cplx c : zeta) tg.push_back(c.real(), c.imag());
  for (cplx c : wall) tg.push_back(c.real(), c.imag());
  fast::Velocity vel;
  if (n > 0) {
    fast::VelocityOptions o;
    o.threads = 1;  // the machine is shared; the results do not depend on it
    fast::induceVelocity(src, fast::points(tg), vel, o);
  } else {
    vel.assign(tg.size());
  }
  auto wzeta = [&](std::size_t i, cplx p) {
    return cplx(vel.u[i], -vel.v[i]) + w_inf - std::conj(w_inf) * R_ * R_ / (p * p);
  };
  w_blobs.resize(nb);
  for (std::size_t j = 0; j < nb; ++j) {
    cplx w = wzeta(j, zeta[j]) / dz[j];
    if (s_.shape == MappedShape::Plate) {
      // Routh's self-term of a vortex in a mapped plane; |z'| floored at 0.1 next to the tips,
      // where a blob's core covers the singular point anyway.
      cplx d = dz[j];
      if (std::abs(d) < 0.1) d *= 0.1 / std::max(std::abs(d), 1e-12);
      w += -gamma_[j] / (4 * kPi * I) * d2map(zeta[j]) / (d * d);
    }
    w_blobs[j] = w;
  }
  w_wall.resize(wall.size());
  for (std::size_t k = 0; k < wall.size(); ++k) w_wall[k] = wzeta(nb + k, wall[k]);
}

std::vector<cplx> MappedRvm::velocityAt(const std::vector<cplx>& z, cplx w_inf) const {
  std::vector<cplx> zeta, wb, ww;
  for (cplx p : z) zeta.push_back(outside(p));
  std::vector<cplx> out;
  velocities(w_inf, zeta_, wb, zeta, ww, false);
  for (std::size_t k = 0; k < z.size(); ++k) out.push_back(ww[k] / dmap(zeta[k]));
  return out;
}

void MappedRvm::step(cplx v0, cplx v1) {
  const double dt = s_.dt;
  // 1. Creation: the blob row one panel off the wall, or sheets at the wall.
  if (s_.wall_sheets)
    createSheets(v0);
  else
    createBlobRow(v0);
  // 2. Convection, Heun, in the physical plane.
  const std::size_t n = zeta_.size();
  std::vector<cplx> z0(n), zs(n), zetas(n), w1, w2, dummy;
  velocities(-std::conj(v0), zeta_, w1, {}, dummy);
  recordVortexForce(w1, -std::conj(v0));
  for (std::size_t j = 0; j < n; ++j) {
    z0[j] = map(zeta_[j]);
    zs[j] = z0[j] + dt * std::conj(w1[j]);
    zetas[j] = inverse(zs[j], zeta_[j]);
  }
  velocities(-std::conj(v1), zetas, w2, {}, dummy);
  for (std::size_t j = 0; j < n; ++j) {
    const cplx zn = z0[j] + 0.5 * dt * std::conj(w1[j] + w2[j]);
    zeta_[j] = inverse(zn, zetas[j]);
  }
  // 3-4. Diffusion with reflection.
  if (s_.diffuse && s_.nu > 0) {
    const double sig = std::sqrt(2 * s_.nu * dt);
    for (std::size_t j = 0; j < n; ++j) {
      double a, b;
      walk_.normal2(a, b);
      const cplx z = map(zeta_[j]) + sig * cplx(a, b);
      zeta_[j] = inverse(z, zeta_[j]);
    }
  }
  if (s_.wall_sheets) {
    // The sheets move and walk after the blobs' draws; those above delta_L join the blobs (moved already).
    std::vector<SheetRelease> out;
    budget_.removed += sheets_.move(chain_, sheet_u_, sheet_v_, dt, walk_, out);
    for (const SheetRelease& r : out) zeta_.push_back(onCircle(r.arc, r.height)), gamma_.push_back(r.circulation);
  }
  t_ += dt;
  ++steps_;
  // 5. Population control.
  if (s_.merge_every > 0 && steps_ % s_.merge_every == 0) merge();
  budget_.blobs_total = sheets_.circulation();
  for (double g : gamma_) budget_.blobs_total += g;
}

void MappedRvm::createSheets(cplx v0) {
  const int N = s_.panels;
  std::vector<cplx> wb, ww;
  velocities(-std::conj(v0), zeta_, wb, mid_, ww, false);
  double existing = sheets_.circulation();
  for (double g : gamma_) existing += g;
  const auto defect = sheets_.wallDefect(chain_);
  std::vector<double> U(static_cast<std::size_t>(N));
  double left = 0;  // the circulation the panels' slips would create
  for (int k = 0; k < N; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    U[kk] = (ww[kk] * (I * mid_[kk] / R_)).real();
    sheet_cap_ = std::max(sheet_cap_, std::abs(U[kk]) / s_.sheet_split);
    left += (U[kk] - defect[kk]) * chain_.length(kk);
  }
  // Kelvin: a uniform slip correction so that blobs + sheets total zero after the creation (the
  // continuum's circulation of the outer slip is minus the blobs' through the images).
  const double corr = (-existing - left) / chain_.arc.back();
  for (double& u : U) u += corr;
  budget_.correction += std::abs(corr) * chain_.arc.back();
  const std::size_t first = sheets_.size();
  if (sheet_cap_ > 0) budget_.created += sheets_.create(chain_, U, sheet_cap_);
  for (std::size_t j = first; j < sheets_.size(); ++j) budget_.created_abs += std::abs(sheets_.strengths()[j] * sheets_.lengths()[j]);
  creation_impulse_ = 0;  // made at the wall (y = 0)
  sheet_omega_ = sheets_.wallVorticity(chain_, s_.dt);
  sheets_.velocities(chain_, U, sheet_u_, sheet_v_);
}

void MappedRvm::createBlobRow(cplx v0) {
  const int N = s_.panels;
  // Creation off the wall from the slip of the present state (body frame: the wall is at rest).
  // A row of Gaussian blobs (core delta_zeta) at height h over the wall with its images gives the
  // wall a velocity jump of gamma erf(h / delta) (the fraction of the smeared sheet above the wall,
  // doubled by the images): the sheet rule Gamma = u_s ds (counter-clockwise tangent, fluid outside)
  // divided by erf(h / delta) cancels the smooth part of the slip; a second pass on the slip left
  // (curvature, discreteness) adds to the same new blobs. (An exact collocation solve amplifies the
  // checkerboard mode that the cores smooth out, and blew up.)
  double existing = 0;
  for (double g : gamma_) existing += g;
  const std::size_t old = zeta_.size();
  const double dth = 2 * kPi / N;
  for (int k = 0; k < N; ++k) zeta_.push_back(birth_[static_cast<std::size_t>(k)]), gamma_.push_back(0.0);
  std::vector<cplx> wb, ww;
  velocities(-std::conj(v0), zeta_, wb, mid_, ww, false);  // the new blobs are still zero
  std::vector<double> slip(static_cast<std::size_t>(N)), pass1(static_cast<std::size_t>(N));
  for (int k = 0; k < N; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    slip[kk] = (ww[kk] * (I * mid_[kk] / R_)).real();
  }
  for (int pass = 0; pass < 2; ++pass) {
    for (int k = 0; k < N; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const double h = std::abs(birth_[kk]) - R_;
      pass1[kk] = slip[kk] * R_ * dth / std::erf(h / zetaCore(birth_[kk]));
      gamma_[old + kk] += pass1[kk];
    }
    if (pass == 1) break;
    // The slip left: add the first pass's blobs (with their images) to it, directly (N x N).
    for (int k = 0; k < N; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const cplx p = mid_[kk], t = I * p / R_;
      cplx w = 0;
      for (int l = 0; l < N; ++l) {
        const auto ll = static_cast<std::size_t>(l);
        const cplx q = birth_[ll], qi = R_ * R_ / std::conj(q);
        const double c = zetaCore(q);
        auto kern = [&](cplx src) {
          const cplx d = p - src;
          return (1.0 - std::exp(-std::norm(d) / (c * c))) / (2 * kPi * I * d);
        };
        w += pass1[ll] * (kern(q) - kern(qi));
      }
      slip[kk] += (w * t).real();
    }
  }
  double sum = 0;
  for (int k = 0; k < N; ++k) sum += gamma_[old + static_cast<std::size_t>(k)];
  const double corr = (-existing - sum) / N;
  for (int k = 0; k < N; ++k) {
    double& g = gamma_[old + static_cast<std::size_t>(k)];
    g += corr;
    budget_.created += g;
    budget_.created_abs += std::abs(g);
  }
  budget_.correction += std::abs(corr) * N;
  creation_impulse_ = 0;
  for (std::size_t j = old; j < zeta_.size(); ++j) {
    const cplx d = zeta_[j] - R_ * R_ / std::conj(zeta_[j]);
    creation_impulse_ += gamma_[j] * cplx(d.imag(), -d.real());
  }
}

void MappedRvm::recordVortexForce(const std::vector<cplx>& w, cplx) {
  // Mode k = x (e = 1) and y (e = i): dX/dzeta = w_inf - conj(w_inf) R^2 / zeta^2 - w_inf z'(zeta).
  auto dfX = [&](cplx e, cplx zeta) {
    const cplx wi = -std::conj(e);
    return wi - std::conj(wi) * R_ * R_ / (zeta * zeta) - wi * dmap(zeta);
  };
  const cplx ex(1, 0), ey(0, 1);
  double fx = 0, fy = 0;
  vortex_lamb_ = 0;
  for (std::size_t j = 0; j < zeta_.size(); ++j) {
    const cplx dz = dmap(zeta_[j]);
    const cplx iw = I * std::conj(w[j]) * gamma_[j];
    vortex_lamb_ += iw;
    fx -= (iw * dfX(ex, zeta_[j]) / dz).real();
    fy -= (iw * dfX(ey, zeta_[j]) / dz).real();
  }
  for (std::size_t j = 0; j < sheets_.size(); ++j) {
    // A sheet with its Prandtl velocity u t + v n (body frame) at its own position (circle: z' = 1).
    const cplx z = sheetZeta(j), e = z / std::abs(z);
    const cplx iw = I * (sheet_u_[j] * (I * e) + sheet_v_[j] * e) * (sheets_.strengths()[j] * sheets_.lengths()[j]);
    vortex_lamb_ += iw;
    fx -= (iw * dfX(ex, z)).real();
    fy -= (iw * dfX(ey, z)).real();
  }
  // Viscous term -nu oint omega t . (grad X - e) ds: t ds = dz, t . grad X ds = Re(f_X' dzeta) (finite
  // at the tips); the wall vorticity from the blobs' kernels at the panel midpoints, each blob with
  // its mirror image across the wall (zeta -> R^2 / conj(zeta)) of the SAME sign: the even extension
  // of the vorticity, without which a kernel sum at a wall sees only the half of each core inside
  // the fluid and tends to half the wall vorticity as the core goes to zero. (The images of opposite
  // sign of the velocity field cancel the blobs' kernels at the wall instead: that field has no
  // vorticity at the wall, its shear sits in the blob layer.)
  double vx = 0, vy = 0;
  if (s_.nu > 0) {
    const int N = s_.panels;
    const double dth = 2 * kPi / N;
    std::vector<cplx> zb(2 * zeta_.size());
    for (std::size_t j = 0; j < zeta_.size(); ++j) zb[2 * j] = map(zeta_[j]), zb[2 * j + 1] = map(R_ * R_ / std::conj(zeta_[j]));
    for (int k = 0; k < N; ++k) {
      const cplx m = mid_[static_cast<std::size_t>(k)], zm = map(m);
      const cplx dzeta = I * m * dth, dzw = dmap(m) * dzeta;
      double om = 0;
      for (std::size_t j = 0; j < zb.size(); ++j)
        om += gamma_[j / 2] * std::exp(-std::norm(zm - zb[j]) / (core_ * core_)) / (kPi * core_ * core_);
      if (s_.wall_sheets) om += sheet_omega_[static_cast<std::size_t>(k)];
      vx -= s_.nu * om * ((dfX(ex, m) * dzeta).real() - (dzw * std::conj(ex)).real());
      vy -= s_.nu * om * ((dfX(ey, m) * dzeta).real() - (dzw * std::conj(ey)).real());
    }
  }
  vortex_force_viscous_ = {vx, vy};
  vortex_force_ = cplx(fx, fy) + vortex_force_viscous_;
}

void MappedRvm::merge() {
  budget_.removed_last = 0;
  // Removal far out, then merging in physical cells beyond |zeta| > R (1 + merge_from).
  std::vector<cplx> z, zeta;
  std::vector<double> g;
  for (std::size_t j = 0; j < zeta_.size(); ++j) {
    const cplx p = map(zeta_[j]);
    if (std::abs(p) > s_.remove_beyond * R_) {
      budget_.removed += gamma_[j];
      budget_.removed_last += gamma_[j];
      continue;
    }
    z.push_back(p), zeta.push_back(zeta_[j]), g.push_back(gamma_[j]);
  }
  const std::vector<cplx> zeta_in = zeta;
  const MergeStats st = mergeSameSign(
      z, g, s_.merge_cell * core_, [&](std::size_t j) { return std::abs(zeta_in[j]) >= R_ * (1 + s_.merge_from); }, &zeta);
  // The kept blobs keep their circle-plane position exactly; a merged one is mapped back from its centroid.
  for (std::size_t j = st.kept; j < z.size(); ++j) zeta[j] = outside(z[j]);
  zeta_ = std::move(zeta);
  gamma_ = std::move(g);
}

}  // namespace ssfsrvm::section::vortex
