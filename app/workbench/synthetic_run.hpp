#pragma once
// A stand-in Simulation<RunSnapshot> for the workbench, its tests and image tests: a decaying
// roll (with small coupled sway, heave and pitch) of a box section, counter-rotating blob
// clouds shed at the bilge corners and a radiated wave on the free surface. Deterministic for
// equal parameters. It is not physics: it exercises the panels, the runner and the headless
// path with data of the right shape until (and besides) the real ship run.
#include "solver/cases/params.hpp"
#include "solver/cases/run_snapshot.hpp"
#include "solver/cases/runner.hpp"

#include <memory>

namespace ssfsrvm::workbench {

struct SyntheticCase {
  double t_end = 20.0;         // s
  double dt = 0.01;            // s
  double roll0_deg = 10.0;     // initial heel, deg
  double period = 2.5;         // natural roll period, s
  double damping = 0.04;       // damping ratio
  int stations = 3;            // active planes over the hull
  double length = 5.0;         // m, hull length (stations at 1/4 .. 3/4)
  double x_aft = -2.5;         // m, x of the aft end
  double beam = 0.9;           // m, box section
  double draft = 0.3;          // m
  int blobs_per_cloud = 60;
  double step_delay_ms = 2.0;  // wall-clock cost of a step (emulates the solver)
  bool busy = false;           // spend step_delay_ms computing (loads a core) instead of sleeping
};

void declareSyntheticCase(cases::ParamTable& table, SyntheticCase& c);

std::unique_ptr<cases::Simulation<cases::RunSnapshot>> makeSyntheticRun(const SyntheticCase& c);

}  // namespace ssfsrvm::workbench
