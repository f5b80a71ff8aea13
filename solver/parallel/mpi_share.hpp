#pragma once
// MPI for the ship runs and sweeps (issue 11). Built only with SSFSRVM_MPI=ON (library
// ssfsrvm_parallel); this header does not include mpi.h, so its users need not either.
//
// Station parallelism (MpiStationShare): every rank runs the same case; rank r steps the planes
// with id % size == r. Plane ids are consecutive in the order planes are born (0 .. n-1 along the
// hull at zero speed; with forward speed a new id at the bow every Delta L / U), so the active planes
// always form a run of consecutive ids and round-robin ownership keeps every rank within one plane
// of n / size, however many are born and retired, and gives each rank a mix of bow, midship, stern
// and wake planes (their costs differ). Ownership is fixed for a plane's life: its fluid state
// lives on its owner and never moves.
//
// The exchange. Eq. (5) needs the sums over stations of A_jk and A_4k. Summing each rank's partial
// sums in one MPI_Allreduce would be the smallest message, but its result depends on how the
// stations are split (floating-point addition is not associative), so traces would change with the
// rank count. Instead one MPI_Allgatherv gives every rank each plane's loads (15 doubles: A_jk 3x3,
// A_4k 3, the viscous part 3) and every rank sums them in station order exactly as the single
// process does: bit-for-bit the same traces with 1, 2 or 3 ranks. The traffic is the same order of
// magnitude (120 bytes per plane per evaluation: 5 kB for 40 planes, against 160 bytes for the sums),
// still one collective per step, latency-bound below some tens of kB.
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "solver/cases/sweep.hpp"
#include "solver/ship/station_share.hpp"

namespace ssfsrvm::parallel {

// MPI start-up and shut-down for a program. MPI is initialised only when the process was started
// by an MPI launcher (mpirun, mpiexec, srun: their environment variables) or SSFSRVM_MPI_INIT=1,
// so the same binary run by hand is one process without the MPI start-up cost; SSFSRVM_MPI_INIT=0
// keeps it off under a launcher too.
class MpiSession {
public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  // Ends every rank (an error on one rank would leave the others waiting in a collective).
  [[noreturn]] static void abort(int code);
  // The end of a program on every rank: waits (non-blocking barrier) until every rank got here and
  // returns the largest exit code of all, so they all finalise cleanly. A rank that does not arrive
  // within `deadline_s` while this one ends with an error or a stop (code != 0) is stuck in a
  // collective (another rank failed or stopped a step earlier): then every rank is ended (abort).
  // Without MPI: returns code.
  static int finishTogether(int code, double deadline_s = 10.0);
};

bool active();  // MPI initialised and not finalised
int worldRank();  // 0 without MPI
int worldSize();  // 1 without MPI

struct ExchangeStats {
  long calls = 0;
  double seconds = 0;      // wall time inside exchange() (the collective, packing, waiting for the slowest rank)
  double bytes_last = 0;   // bytes every rank receives in the last call
  double bytes_total = 0;
};

class MpiStationShare : public ship::StationShare {
public:
  MpiStationShare();  // on a duplicate of MPI_COMM_WORLD
  ~MpiStationShare() override;
  bool owns(long plane_id) const override;
  void exchange(const std::vector<long>& ids, std::vector<section::SectionLoads>& loads) override;
  int rank() const { return rank_; }
  int size() const { return size_; }
  const ExchangeStats& stats() const { return stats_; }
  // True on every rank when any rank passes true (a logical-or all-reduce). Called by every rank
  // at the same step boundary, it lets all ranks stop after the same step on a signal that reached
  // them at different moments (not wired into the run yet: that needs a hook in the run itself).
  bool agreeStop(bool here) override;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int rank_ = 0, size_ = 1;
  ExchangeStats stats_;
};

// Rows of a sweep sent to rank 0 (point-to-point on its own communicator).
std::unique_ptr<cases::SweepChannel> makeMpiSweepChannel();

// A barrier on MPI_COMM_WORLD (nothing without MPI).
void barrier();

}  // namespace ssfsrvm::parallel
