#include "solver/analysis/pmm.hpp"

#include "solver/analysis/harmonic.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numeric>

#include "solver/common/error.hpp"

namespace ssfsrvm::analysis {

PmmResult analysePmm(const PmmTest& test, const PmmRecord& rec) {
  const char* what = test.motion == PmmMotion::PureSway ? "pmm pure sway" : "pmm pure yaw";
  if (!(test.u > 0)) throw InputError(what, fmt::format("speed u must be positive (got {} m/s)", test.u));
  if (!(test.y_max > 0)) throw InputError(what, fmt::format("y_max must be positive (got {} m)", test.y_max));
  if (!(test.period > 0)) throw InputError(what, fmt::format("period must be positive (got {} s)", test.period));
  if (!(test.lpp > 0)) throw InputError(what, fmt::format("Lpp must be positive (got {} m)", test.lpp));
  if (!(test.draft > 0)) throw InputError(what, fmt::format("the draft T must be positive (got {} m)", test.draft));
  if (rec.sway_force.size() != rec.t.size() || rec.yaw_moment.size() != rec.t.size())
    throw InputError(what, "force and moment records must have one value per time sample");
  PmmResult r;
  r.motion = test.motion;
  r.omega = 2 * M_PI / test.period;
  const double t_end = test.t_end.value_or(rec.t.empty() ? 0.0 : rec.t.back());
  r.y_fit = firstHarmonic(rec.t, rec.sway_force, r.omega, test.t_start, t_end, what);
  r.n_fit = firstHarmonic(rec.t, rec.yaw_moment, r.omega, test.t_start, t_end, what);
  // q carries the draft: every force over 0.5 rho u^2 L T, moment over 0.5 rho u^2 L^2 T (pmm.hpp).
  const double q = 0.5 * test.rho * test.draft / test.lpp, u = test.u, L = test.lpp;
  r.to_section_4_1 = test.draft / test.lpp;
  if (test.motion == PmmMotion::PureSway) {
    // Y = Y_v v + Y_vdot v_dot with v = -v_max sin, v_dot = -v_dot_max cos.
    r.amplitude_rate = test.y_max * r.omega;
    r.amplitude_acc = test.y_max * r.omega * r.omega;
    r.y_rate = -r.y_fit.sin / r.amplitude_rate / (q * u * L * L);
    r.y_acc = -r.y_fit.cos / r.amplitude_acc / (q * L * L * L);
    r.n_rate = -r.n_fit.sin / r.amplitude_rate / (q * u * L * L * L);
    r.n_acc = -r.n_fit.cos / r.amplitude_acc / (q * L * L * L * L);
  } else {
    // Y = Y_r r + Y_rdot r_dot with r = -r_max cos, r_dot = r_dot_max sin.
    const double psi_max = std::atan(test.y_max * r.omega / u);
    r.amplitude_rate = psi_max * r.omega;
    r.amplitude_acc = psi_max * r.omega * r.omega;
    r.y_rate = -r.y_fit.cos / r.amplitude_rate / (q * u * L * L * L);
    r.y_acc = r.y_fit.sin / r.amplitude_acc / (q * L * L * L * L);
    r.n_rate = -r.n_fit.cos / r.amplitude_rate / (q * u * L * L * L * L);
    r.n_acc = r.n_fit.sin / r.amplitude_acc / (q * L * L * L * L * L);
  }
  r.y_mean = r.y_fit.mean / (q * u * u * L * L);
  r.n_mean = r.n_fit.mean / (q * u * u * L * L * L);
  // Sinkage and trim: time means over the same whole periods.
  if (!rec.heave.empty()) {
    if (rec.heave.size() != rec.t.size()) throw InputError(what, "heave record length differs from time");
    r.sinkage = timeMean(rec.t, rec.heave, r.y_fit.t0, r.y_fit.t1) / L;
  }
  if (!rec.pitch.empty()) {
    if (rec.pitch.size() != rec.t.size()) throw InputError(what, "pitch record length differs from time");
    r.trim = timeMean(rec.t, rec.pitch, r.y_fit.t0, r.y_fit.t1);
  }
  return r;
}

nlohmann::json pmmJson(const PmmTest& test, const PmmResult& r) {
  nlohmann::json j;
  const bool sway = r.motion == PmmMotion::PureSway;
  j["motion"] = sway ? "pure_sway" : "pure_yaw";
  j[sway ? "Yv" : "Yr"] = r.y_rate;
  j[sway ? "Yvdot" : "Yrdot"] = r.y_acc;
  j[sway ? "Nv" : "Nr"] = r.n_rate;
  j[sway ? "Nvdot" : "Nrdot"] = r.n_acc;
  j["Y_mean"] = r.y_mean;
  j["N_mean"] = r.n_mean;
  j["nondimensional"] = "seed 001 Tables 4, 6: force / (0.5 rho u^2 Lpp T), moment / (0.5 rho u^2 Lpp^2 T)";
  const double k = r.to_section_4_1;
  j["section_4_1_form"] = {{sway ? "Yv" : "Yr", k * r.y_rate},  {sway ? "Yvdot" : "Yrdot", k * r.y_acc},
                           {sway ? "Nv" : "Nr", k * r.n_rate},  {sway ? "Nvdot" : "Nrdot", k * r.n_acc},
                           {"Y_mean", k * r.y_mean},            {"N_mean", k * r.n_mean}};
  j["sinkage"] = r.sinkage ? nlohmann::json(*r.sinkage) : nlohmann::json(nullptr);
  j["trim"] = r.trim ? nlohmann::json(*r.trim) : nlohmann::json(nullptr);
  j["periods"] = r.y_fit.periods;
  j["window_s"] = {r.y_fit.t0, r.y_fit.t1};
  j["u_m_s"] = test.u;
  j["lpp_m"] = test.lpp;
  j["draft_m"] = test.draft;
  j["y_max_m"] = test.y_max;
  j["period_s"] = test.period;
  j["Y_residual_N"] = r.y_fit.residual;
  j["N_residual_Nm"] = r.n_fit.residual;
  return j;
}

}  // namespace ssfsrvm::analysis
