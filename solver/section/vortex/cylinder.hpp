#pragma once
// The impulsively started circular cylinder (Koumoutsakos & Leonard 1995) by the random vortex
// method of mapped_rvm.hpp: radius R = 1 m, speed U = 1 m/s from t = 0, nu = 2 U R / Re (Re on the
// diameter), no free surface; the irrotational part by the circle theorem. T = U t / R.
// Drag from the vortex impulse, Cd = D / (rho U^2 R) = -(dI_x/dt) / (U^2 R) (no body-volume term:
// U is constant after t = 0), dI_x/dt by the least-squares slope of I_x(t) over +-window/2 in T
// (a window of 1 biases a parabola-like Cd(T) by (window^2 / 12) Cd'' / 2 ~ 1-2% here, and cuts
// the random-walk noise of the slope by window^1.5). With the sheet layer the impulse counts the
// sheets at their height (mapped_rvm.hpp): created at the wall they add none.
#include <cstdint>
#include <vector>

#include "solver/section/vortex/mapped_rvm.hpp"

namespace ssfsrvm::section::vortex {

struct CylinderSpec {
  double re = 550;
  double t_end = 6;       // in T
  int seeds = 4;
  std::uint64_t first_seed = 1;
  int panels = 0;         // 0: from Re (see cylinder.cpp)
  double dt = 0;          // in T; 0: 0.04 (cylinder.cpp)
  double core = 0;        // in R; 0: the panel length
  double window = 1.0;    // in T, for dI/dt
  double t_step = 0.25;   // output grid in T
  bool wall_sheets = false;  // the wall layer: the blob row (false) or vortex sheets (mapped_rvm.hpp)
  double sheet_walks = 2;    // delta_L in walk lengths sqrt(2 nu dt): converged at 256 panels from 2 down (README; the station's 4 is not here)
};

struct CylinderResult {
  std::vector<double> T, cd_mean, cd_std;
  // The vortex force (mapped_rvm.hpp; no creation jump), its mean over the same window: seed mean and std.
  std::vector<double> cd_vortex_mean, cd_vortex_std;
  // Diagnostic: the x part of sum Gamma e_z x u (MappedRvm::vortexLamb) over the same window, seed mean:
  // the impulse rate and the vortex force differ by it (zero in the continuum with no-slip).
  std::vector<double> cd_lamb_mean;
  int panels = 0;
  double dt = 0, core = 0, nu = 0;
  std::size_t blobs_end = 0;    // mean over seeds
  std::size_t sheets_end = 0;   // mean over seeds (the sheet layer)
  double sheet_thickness = 0;   // delta_L in R (the sheet layer)
  double budget_residual = 0;   // largest |residual| over seeds, m^2/s
  double created_abs = 0;       // of the first seed
  double seconds = 0;
};

CylinderResult runImpulsiveCylinder(const CylinderSpec& spec);

}  // namespace ssfsrvm::section::vortex
