#pragma once
// Forced roll of Ikeda's rectangle A (B 0.28 m, d 0.112 m, sharp bilges, roll about the waterline
// centre, omega_hat 0.751, T = 1.00 s) on SectionFlow + StationVortices directly, the loop of
// flow_station's advance: B44 from the wall load (station_vortices.hpp), from -rho phi_t with the
// blobs, and the part of the wall load that is the removal of blobs; the potential B44 is the flow
// without blobs (same loop, no vortices). Shared by bench_viscous_roll_parts and the validation test.
#include <cmath>
#include <functional>
#include <memory>

#include "solver/section/vortex/station_vortices.hpp"

namespace ssfsrvm::section::test {

struct ViscousRoll {
  double a44_wall = 0, a44_potential = 0, b44_wall = 0, b44_phi_t = 0, b44_removal = 0, b44_potential = 0, core = 0, circuit = 0;
  // The vortex-force load (station_vortices.hpp vortexLoad + SectionFlow::surfaceRest - A a, at the
  // end of each step) and its parts; the potential row is surfaceRest - A a without blobs.
  double b44_vortex = 0, a44_vortex = 0, b44_vortex_force = 0, b44_vortex_viscous = 0, b44_vortex_slip = 0,
         b44_vortex_surface = 0, b44_potential_end = 0;
  double slip_before = 0, slip_last_pass = 0;  // rms slip before creation, before its last pass (mean over the analysed cycle)
  double power = 0;  // mean power the body puts into the fluid over the analysed cycle, W/m
  std::size_t blobs = 0;
  vortex::StationVortexBudget budget;
};

// configure: called on the station's vortices before the run (e.g. its population control);
// observe: after every viscous step n (0-based), with the vortices and the body.
inline ViscousRoll viscousRoll(int panels, int per, int cycles, std::uint64_t seed, double amp, double band = 3,
                               int smooth_every = 10, int creation_passes = 1, double bilge_radius = 0,
                               const std::function<void(vortex::StationVortices&)>& configure = {},
                               const std::function<void(int, const vortex::StationVortices&, const Contour&)>& observe = {}) {
  ViscousRoll out;
  for (int visc = 0; visc < 2; ++visc) {
    const double T = 2 * M_PI / (0.751 / std::sqrt(0.14 / 9.81));
    const double w = 2 * M_PI / T, lam = 9.81 * T * T / (2 * M_PI), dt = T / per;
    const Contour body = rectangleSection(0.28, 0.112, bilge_radius, 0.06);
    FlowSpec f;
    f.domain.depth = lam / 2;
    f.domain.half_length = 4 * lam;
    f.domain.body_panels = panels;
    f.domain.fs_dx = lam / 20;
    f.domain.fs_dx_near = 0.01;
    f.domain.fs_growth = 1.15;
    f.domain.closure_dx_max = lam / 8;
    f.beach = {1.5 * lam, w};
    const double core = std::max(0.504 / panels, std::sqrt(2e-6 * dt));
    auto vort = std::make_shared<vortex::StationVortices>(1e-6, core, 1000, seed);
    vort->setCentre({0, -0.056});  // a point inside the body, mid-draft
    vort->setSurfaceBand(band);
    vort->setCreationPasses(creation_passes);
    vort->setFieldTolerance(1e-6);  // the ship runs' default (flow_station.hpp: 1e-10 .. 1e-9 measured on a station's field)
    vort->setRemovalDiagnostic(true);  // b44_removal
    if (configure) configure(*vort);
    const SectionFlow flow(&body, f, visc ? vort : nullptr);
    const auto motion = harmonicMotion(2, amp, w, T);
    Eigen::VectorXd eta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize())), phi = eta;
    double v2 = 0, pw = 0, pr = 0, pp = 0, mis = 0, a2 = 0, aw = 0, sb = 0, sl = 0;
    double ve2 = 0, ae2 = 0, pv = 0, av = 0, pvf = 0, pvv = 0, pvs = 0, pvsurf = 0;
    for (int n = 0; n < cycles * per; ++n) {
      const double t = n * dt;
      const Kinematics k0 = motion(t), k1 = motion(t + dt);
      const Vec3d r0 = flow.evaluate(t, eta, phi, k0.v).rest;
      stepSurfaceRk4(flow, t, dt, eta, phi, [&](double s) { return Vec3d(motion(t + s * dt).v); });
      if (smooth_every > 0 && (n + 1) % smooth_every == 0) flow.smooth(eta, phi);
      const Vec3d pot = 0.5 * (r0 + flow.evaluate(t + dt, eta, phi, k1.v).rest) - flow.addedMass() * (k1.v - k0.v) / dt;
      const Vec3d rem_prev = vort->removalLoad();
      // Without blobs the wall load is the finite difference of phi: the potential flow's load.
      if (visc) vort->step(flow, phi, k1.v, &body, dt);
      if (visc && observe) observe(n, *vort, body);
      if (n >= per * (cycles - 1)) {
        // The vortex-force load at t + dt with the exact kinematics there.
        const Vec3d surf = flow.surfaceRest(t + dt, eta, phi);
        const Vec3d vl = visc && vort->hasVortexLoad() ? vort->vortexLoad() : Vec3d::Zero();
        const Vec3d total = surf + vl - flow.addedMass() * k1.a;
        const double ve = k1.v(2), ae = k1.a(2);
        ve2 += ve * ve, ae2 += ae * ae, pv += -total(2) * ve, av += -total(2) * ae, pvsurf += -surf(2) * ve;
        if (visc) pvf += -vort->vortexLoadForce()(2) * ve, pvv += -vort->vortexLoadViscous()(2) * ve, pvs += -vort->vortexLoadSlip()(2) * ve;
        const double vm = motion(t + 0.5 * dt).v(2);  // the wall load is over [t, t + dt]
        const Vec3d wall = visc ? vort->wallLoad() : pot;
        const double am = (k1.v(2) - k0.v(2)) / dt;  // added inertia: F = -A a - B v
      a2 += am * am, aw += -wall(2) * am;
      v2 += vm * vm, pw += -wall(2) * vm, pp += -pot(2) * vm, pr += -rem_prev(2) * vm;
        mis = vort->lastMismatch();
        sb += vort->slipBefore() / per, sl += vort->slipBeforeLastPass() / per;
      }
    }
    if (visc) {
      out.a44_wall = aw / a2;
      out.b44_wall = pw / v2, out.b44_phi_t = pp / v2, out.b44_removal = pr / v2, out.power = pw / per;
      out.slip_before = sb, out.slip_last_pass = sl;
      out.core = core, out.circuit = mis, out.blobs = vort->positions().size(), out.budget = vort->budget();
      out.b44_vortex = pv / ve2, out.a44_vortex = av / ae2, out.b44_vortex_force = pvf / ve2;
      out.b44_vortex_viscous = pvv / ve2, out.b44_vortex_slip = pvs / ve2, out.b44_vortex_surface = pvsurf / ve2;
    } else {
      out.b44_potential = pw / v2, out.a44_potential = aw / a2, out.b44_potential_end = pv / ve2;
    }
  }
  return out;
}

}  // namespace ssfsrvm::section::test
