#pragma once
// How this process takes part in a run: alone (the default build), or as one MPI rank of several
// (issue 11: stations spread over ranks, rank 0 writes the traces and the summary).
#include "solver/cases/ship_case.hpp"

namespace ssfsrvm::app {

// The placement of `ssfsrvm run` in this process. Alone (or one rank): every plane, traces written.
cases::RunPlacement runPlacement();

}  // namespace ssfsrvm::app
