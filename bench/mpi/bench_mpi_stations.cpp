// Strong scaling of the stations over MPI ranks (issue 11). Every rank runs the same many-station
// case (default hull, inviscid free-surface flow stations, zero speed unless --speed) with the MPI
// station share; rank 0 prints one JSON line. bench/mpi/strong_scaling.sh runs it at 1 and 2 ranks
// and prints the ratio; bench/README.md has the figures and the estimate for 16-64 ranks.
//   mpirun -np P bench_mpi_stations [--stations N] [--steps K] [--speed U] [--panels M]
// Keys: ranks, threads, stations, steps, seconds, step_ms (mean), step_ms_median, cpu_ms_per_step (the
// busiest rank's CPU time per step), exchange_ms_per_step (inside the share's
// exchange: packing, the all-gather and the wait for the slowest rank), allgather_us (the same
// all-gather alone, repeated, median: the pure communication), bytes_per_exchange, final_roll (hex float:
// the same for every rank count).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <mpi.h>
#include <omp.h>
#include <string>
#include <vector>

#include "solver/cases/ship_case.hpp"
#include "solver/parallel/mpi_share.hpp"

namespace {

// CPU time of this process: on a machine shared with other work, the wall time of a rank includes
// the time the scheduler gave to others; its CPU time does not (but includes MPI's busy waiting).
double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  ssfsrvm::parallel::MpiSession session(argc, argv);
  int stations = 48, steps = 60, panels = 80;
  double speed = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--stations") == 0) stations = std::atoi(argv[i + 1]);
    else if (std::strcmp(argv[i], "--steps") == 0) steps = std::atoi(argv[i + 1]);
    else if (std::strcmp(argv[i], "--speed") == 0) speed = std::atof(argv[i + 1]);
    else if (std::strcmp(argv[i], "--panels") == 0) panels = std::atoi(argv[i + 1]);
  }
  using namespace ssfsrvm;
  const int ranks = parallel::worldSize(), rank = parallel::worldRank();
  cases::ShipCase c;
  cases::ParamTable t;
  cases::declareShipCase(t, c);
  t.loadFile(SSFSRVM_SOURCE_DIR "/assets/cases/default_roll_decay.toml");
  t.assign("stations.count=" + std::to_string(stations));
  t.assign("numerics.body_panels=" + std::to_string(panels));
  t.assign("motion.speed=" + std::to_string(speed));
  cases::recordParameters(t, c);

  std::shared_ptr<parallel::MpiStationShare> share;
  if (ranks > 1) share = std::make_shared<parallel::MpiStationShare>();
  cases::RunPlacement placement;
  placement.share = share;
  placement.writes_traces = rank == 0;
  auto sim = cases::makeShipRun(c, {}, placement);
  for (int k = 0; k < 2; ++k) sim->step();  // the first steps build the stations' solvers
  parallel::barrier();
  const double ex0 = share ? share->stats().seconds : 0;
  // Per-step times too: their median resists a machine loaded by other work better than the total.
  std::vector<double> per_step;
  const double cpu0 = cpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    const auto a = std::chrono::steady_clock::now();
    sim->step();
    per_step.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double cpu = cpuSeconds() - cpu0;
  double median = median_of(per_step);
  double exchange = share ? share->stats().seconds - ex0 : 0;
  const double bytes = share ? share->stats().bytes_last : 0;
  if (ranks > 1) {  // the slowest rank's figures
    MPI_Allreduce(MPI_IN_PLACE, &seconds, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &exchange, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &median, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &cpu, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  }
  // The all-gather alone, the same sizes as the exchange (15 doubles per plane, planes id % ranks).
  double allgather_us = 0;
  if (ranks > 1) {
    const int per = 15;
    std::vector<int> counts(static_cast<std::size_t>(ranks), 0), displs(static_cast<std::size_t>(ranks), 0);
    for (int i = 0; i < stations; ++i) counts[static_cast<std::size_t>(i % ranks)] += per;
    for (int r = 1; r < ranks; ++r) displs[static_cast<std::size_t>(r)] = displs[static_cast<std::size_t>(r - 1)] + counts[static_cast<std::size_t>(r - 1)];
    std::vector<double> send(static_cast<std::size_t>(counts[static_cast<std::size_t>(rank)]), 1.0),
        recv(static_cast<std::size_t>(stations * per));
    const int reps = 2000;
    std::vector<double> each;
    MPI_Barrier(MPI_COMM_WORLD);
    for (int k = 0; k < reps; ++k) {
      const double a = MPI_Wtime();
      MPI_Allgatherv(send.data(), counts[static_cast<std::size_t>(rank)], MPI_DOUBLE, recv.data(), counts.data(),
                     displs.data(), MPI_DOUBLE, MPI_COMM_WORLD);
      each.push_back(MPI_Wtime() - a);
    }
    allgather_us = median_of(each) * 1e6;
    MPI_Allreduce(MPI_IN_PLACE, &allgather_us, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  }
  const cases::RunSnapshot s = sim->snapshot();
  const double roll = s.trace[s.trace.size() - 1].position[2];
  // Active planes at the end (with forward speed more than the hull's stations: the wake planes).
  const long planes = share ? static_cast<long>(bytes) / 120 : static_cast<long>(s.stations.size());
  if (rank == 0)
    std::printf("{\"ranks\": %d, \"threads\": %d, \"stations\": %d, \"planes\": %ld, \"speed\": %g, \"steps\": %d, \"seconds\": %.4f, "
                "\"step_ms\": %.3f, \"step_ms_median\": %.3f, \"cpu_ms_per_step\": %.3f, \"exchange_ms_per_step\": %.4f, \"allgather_us\": %.2f, \"bytes_per_exchange\": %.0f, "
                "\"final_roll\": \"%a\"}\n",
                ranks, omp_get_max_threads(), stations, planes, speed, steps, seconds, 1e3 * seconds / steps, 1e3 * median, 1e3 * cpu / steps,
                1e3 * exchange / steps, allgather_us, bytes, roll);
  return 0;
}
