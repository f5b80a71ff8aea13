#include "app/cli/placement.hpp"

#ifdef SSFSRVM_WITH_MPI
#include "solver/parallel/mpi_share.hpp"
#endif

namespace ssfsrvm::app {

#ifdef SSFSRVM_WITH_MPI

struct ProcessSession::Impl {
  parallel::MpiSession mpi;
  Impl(int& argc, char**& argv) : mpi(argc, argv) {}
};
ProcessSession::ProcessSession(int& argc, char**& argv) : impl_(std::make_unique<Impl>(argc, argv)) {}
ProcessSession::~ProcessSession() = default;

int processRank() { return parallel::worldRank(); }
int processCount() { return parallel::worldSize(); }
int finishTogether(int code) { return parallel::MpiSession::finishTogether(code); }

cases::RunPlacement runPlacement() {
  if (parallel::worldSize() <= 1) return {};
  cases::RunPlacement p;
  auto share = std::make_shared<parallel::MpiStationShare>();
  p.writes_traces = share->rank() == 0;
  p.share = std::move(share);
  return p;
}

std::unique_ptr<cases::SweepChannel> sweepChannel() {
  if (parallel::worldSize() <= 1) return nullptr;
  return parallel::makeMpiSweepChannel();
}

#else

struct ProcessSession::Impl {};
ProcessSession::ProcessSession(int&, char**&) {}
ProcessSession::~ProcessSession() = default;
int processRank() { return 0; }
int processCount() { return 1; }
int finishTogether(int code) { return code; }
cases::RunPlacement runPlacement() { return {}; }
std::unique_ptr<cases::SweepChannel> sweepChannel() { return nullptr; }

#endif

}  // namespace ssfsrvm::app
