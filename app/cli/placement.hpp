#pragma once
// How this process takes part in a run: alone (the default build, or an MPI build started without
// a launcher), or as one MPI rank of several (issue 11: stations spread over ranks, rank 0 writes
// the traces and the summary; a sweep's variants spread over ranks). Only placement.cpp knows
// whether the program was built with MPI (SSFSRVM_WITH_MPI, from ssfsrvm_parallel).
#include <memory>

#include "solver/cases/ship_case.hpp"
#include "solver/cases/sweep.hpp"

namespace ssfsrvm::app {

// MPI start-up for the program's lifetime (main); nothing in a build without MPI.
class ProcessSession {
public:
  ProcessSession(int& argc, char**& argv);
  ~ProcessSession();
  ProcessSession(const ProcessSession&) = delete;
  ProcessSession& operator=(const ProcessSession&) = delete;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

int processRank();   // 0 alone
int processCount();  // 1 alone
// The exit code of the program on every rank: with several ranks it waits until all got here and
// returns the largest code of all; when this rank ends with an error or a stop and the others do
// not follow within seconds (they wait for it in a collective), it ends them all. Alone: code.
int finishTogether(int code);

// The placement of `ssfsrvm run` in this process. Alone (or one rank): every plane, traces written.
// Several ranks: an MPI station share (plane id % ranks), rank 0 writes traces and summary.
cases::RunPlacement runPlacement();

// The row channel of `ssfsrvm sweep` over the ranks; null alone.
std::unique_ptr<cases::SweepChannel> sweepChannel();

}  // namespace ssfsrvm::app
