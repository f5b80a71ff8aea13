// Wall time per simulated roll cycle of a roll decay (issue 5), inviscid and viscous
// (numerics.viscous = true), on all threads.
//   bench_roll_cycle [--case FILE] [--set key=value ...] [--steps N] [--viscous-steps M]
//                    [--viscous-only] [--trace FILE] [--merge-levels L] [--merge-near-cell CORES] [--json]
// --merge-levels / --merge-near-cell: the viscous stations' population control (StationVortices
// defaults; 0 0 is the control before 2026-12-14: fixed 1-core cells beyond 6 cores only).
// Defaults: the default hull's decay (assets/cases/default_roll_decay.toml), 100 inviscid and 20 viscous steps.
// A short run is extrapolated per cycle and is a lower bound for the viscous one (its blobs build up over
// the first cycles); a run over whole cycles measures them. The roll period is taken from the run's own
// roll trace (twice the mean interval between zero crossings) once it has two crossings, else from
// 170 steps (the default hull: dt = 0.01 s, about T_roll / 170).
// Where the time goes: every station model is wrapped (RunPlacement::station_hook) and the thread CPU
// time of its setSection / loads / advance calls summed; the rest of the process CPU time is the
// driver's serial part. --trace writes one CSV line per step (wall, CPU, blobs, roll).
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <omp.h>
#include <set>
#include <string>
#include <vector>

#include "solver/cases/ship_case.hpp"
#include "solver/section/vortex/station_vortices.hpp"

namespace {
constexpr double kDefaultStepsPerCycle = 170;

double processCpuSeconds() {
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) + 1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

class TimedStation;
// CPU nanoseconds summed over all stations, per call kind (atomics: stations run in parallel), and
// the live stations (planes come and go at forward speed; the hook may run inside the parallel loop).
struct CallTimes {
  std::atomic<long long> set_section{0}, loads{0}, advance{0};
  std::mutex mutex;
  std::set<const TimedStation*> live;
};

class TimedStation : public ssfsrvm::section::StationModel {
public:
  TimedStation(std::unique_ptr<ssfsrvm::section::StationModel> inner, std::shared_ptr<CallTimes> times)
      : inner_(std::move(inner)), times_(std::move(times)) {
    const std::lock_guard<std::mutex> lock(times_->mutex);
    times_->live.insert(this);
  }
  ~TimedStation() override {
    const std::lock_guard<std::mutex> lock(times_->mutex);
    times_->live.erase(this);
  }
  void setSection(const std::vector<ssfsrvm::section::Contour>& loops, ssfsrvm::section::cplx ref) override {
    const double t0 = threadCpuSeconds();
    inner_->setSection(loops, ref);
    add(times_->set_section, t0);
  }
  ssfsrvm::section::SectionLoads loads(double t, const ssfsrvm::section::Kinematics& k) override {
    const double t0 = threadCpuSeconds();
    auto l = inner_->loads(t, k);
    add(times_->loads, t0);
    return l;
  }
  void advance(double t, double dt, const ssfsrvm::section::StepMotion& m) override {
    const double t0 = threadCpuSeconds();
    inner_->advance(t, dt, m);
    add(times_->advance, t0);
  }
  ssfsrvm::section::StationView view() const override { return inner_->view(); }
  std::size_t blobCount() const override { return inner_->blobCount(); }
  void save(ssfsrvm::CheckpointWriter& w) const override { inner_->save(w); }
  void restore(ssfsrvm::CheckpointReader& r) override { inner_->restore(r); }

private:
  static void add(std::atomic<long long>& a, double t0) { a += static_cast<long long>(1e9 * (threadCpuSeconds() - t0)); }
  std::unique_ptr<ssfsrvm::section::StationModel> inner_;
  std::shared_ptr<CallTimes> times_;
};

struct Run {
  int steps = 0;
  double dt_sim = 0;                  // s of simulated time per step
  double mean = 0, last_quarter = 0;  // s per step (wall)
  double cpu = 0;                     // CPU s per step, all threads together
  double set_section = 0, loads = 0, advance = 0;  // CPU s per step in the stations' calls
  std::size_t blobs = 0;              // all stations, at the end
  std::size_t max_blobs = 0;          // the station with most blobs (the parallel loop's longest task)
  std::size_t stations = 0;
  double period = 0;                  // s, from the roll trace; 0: fewer than two zero crossings
  double final_roll_deg = 0;
};

Run run(const std::string& case_file, const std::vector<std::string>& sets, bool viscous, int steps, std::FILE* trace) {
  using namespace ssfsrvm::cases;
  ShipCase c;
  ParamTable t;
  declareShipCase(t, c);
  t.loadFile(case_file);
  for (const auto& s : sets) t.assign(s);
  t.assign(viscous ? "numerics.viscous=true" : "numerics.viscous=false");
  auto times = std::make_shared<CallTimes>();
  RunPlacement placement;
  placement.station_hook = [times](long, std::unique_ptr<ssfsrvm::section::StationModel> m) {
    return std::unique_ptr<ssfsrvm::section::StationModel>(std::make_unique<TimedStation>(std::move(m), times));
  };
  auto sim = makeShipRun(c, {}, placement);
  Run r;
  r.steps = steps;
  r.dt_sim = c.dt;
  std::vector<double> dt;
  std::vector<double> crossings;
  double prev_roll = sim->snapshot().trace.size() ? sim->snapshot().trace[sim->snapshot().trace.size() - 1].position(2) : 0;
  const double c0 = processCpuSeconds();
  if (trace) std::fprintf(trace, "viscous,step,t_s,wall_s,cpu_s,stations,blobs_total,blobs_max,roll_deg\n");
  for (int k = 0; k < steps; ++k) {
    const double cs = processCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    sim->step();
    dt.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    const double cpu_step = processCpuSeconds() - cs;
    const auto snap = sim->snapshot();
    const auto& s = snap.trace[snap.trace.size() - 1];
    const double roll = s.position(2);
    if ((prev_roll > 0) != (roll > 0)) crossings.push_back(s.t - c.dt * roll / (roll - prev_roll));
    prev_roll = roll;
    r.final_roll_deg = roll * 180 / M_PI;
    if (trace) {
      std::size_t total = 0, most = 0, active = 0;
      for (const auto* st : times->live) {
        const std::size_t n = st->blobCount();
        total += n, most = std::max(most, n);
      }
      active = snap.stations.size();
      std::fprintf(trace, "%d,%d,%.6g,%.6g,%.6g,%zu,%zu,%zu,%.6g\n", viscous ? 1 : 0, k + 1, s.t, dt.back(), cpu_step, active, total,
                   most, r.final_roll_deg);
      std::fflush(trace);
    }
  }
  r.cpu = (processCpuSeconds() - c0) / steps;
  r.set_section = 1e-9 * static_cast<double>(times->set_section.load()) / steps;
  r.loads = 1e-9 * static_cast<double>(times->loads.load()) / steps;
  r.advance = 1e-9 * static_cast<double>(times->advance.load()) / steps;
  const std::size_t q = dt.size() - std::max<std::size_t>(1, dt.size() / 4);
  for (std::size_t k = 0; k < dt.size(); ++k) {
    r.mean += dt[k] / static_cast<double>(dt.size());
    if (k >= q) r.last_quarter += dt[k] / static_cast<double>(dt.size() - q);
  }
  if (crossings.size() >= 2) r.period = 2 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  for (const auto* st : times->live) {
    const std::size_t n = st->blobCount();
    r.blobs += n, r.max_blobs = std::max(r.max_blobs, n);
  }
  r.stations = sim->snapshot().stations.size();
  return r;
}

double stepsPerCycle(const Run& r) { return r.period > 0 ? r.period / r.dt_sim : kDefaultStepsPerCycle; }

void print(const char* name, const Run& r) {
  const double spc = stepsPerCycle(r);
  std::printf("  %s: %d steps (%.3g s simulated, %.2f cycles), %zu stations, roll period %s%.4g s (%.1f steps)\n", name, r.steps,
              r.steps * r.dt_sim, r.steps / spc, r.stations, r.period > 0 ? "" : "assumed ", spc * r.dt_sim, spc);
  std::printf("    wall %.4f s/step (last quarter %.4f) -> %.2f s per roll cycle (last quarter %.2f)\n", r.mean, r.last_quarter,
              r.mean * spc, r.last_quarter * spc);
  std::printf("    CPU  %.4f s/step (all threads) -> %.2f s per roll cycle\n", r.cpu, r.cpu * spc);
  const double rest = r.cpu - r.set_section - r.loads - r.advance;
  std::printf("    CPU per step in the stations: advance %.4f s (%.0f%%), loads %.4f s (%.0f%%), setSection %.4f s (%.0f%%), "
              "the rest (driver, serial) %.4f s (%.0f%%)\n",
              r.advance, 100 * r.advance / r.cpu, r.loads, 100 * r.loads / r.cpu, r.set_section, 100 * r.set_section / r.cpu, rest,
              100 * rest / r.cpu);
  std::printf("    blobs at the end %zu, fullest station %zu; final roll %.4f deg\n", r.blobs, r.max_blobs, r.final_roll_deg);
}
}  // namespace

int main(int argc, char** argv) {
  int steps = 100, vsteps = 20;
  bool json = false, viscous_only = false;
  std::string case_file = SSFSRVM_SOURCE_DIR "/assets/cases/default_roll_decay.toml", trace_file;
  std::vector<std::string> sets;
  int merge_levels = ssfsrvm::section::vortex::StationVortices::kDefaultMergeLevels;
  double merge_near = ssfsrvm::section::vortex::StationVortices::kDefaultMergeNearCell;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) json = true;
    else if (std::strcmp(argv[i], "--viscous-only") == 0) viscous_only = true;
    else if (std::strcmp(argv[i], "--steps") == 0 && i + 1 < argc) steps = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--viscous-steps") == 0 && i + 1 < argc) vsteps = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--case") == 0 && i + 1 < argc) case_file = argv[++i];
    else if (std::strcmp(argv[i], "--set") == 0 && i + 1 < argc) sets.emplace_back(argv[++i]);
    else if (std::strcmp(argv[i], "--trace") == 0 && i + 1 < argc) trace_file = argv[++i];
    else if (std::strcmp(argv[i], "--merge-levels") == 0 && i + 1 < argc) merge_levels = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--merge-near-cell") == 0 && i + 1 < argc) merge_near = std::atof(argv[++i]);
    else {
      std::fprintf(stderr,
                   "bench_roll_cycle: unknown argument '%s' (--case FILE, --set key=value, --steps N, --viscous-steps M, "
                   "--viscous-only, --trace FILE, --merge-levels L, --merge-near-cell CORES, --json)\n",
                   argv[i]);
      return 2;
    }
  }
  if ((!viscous_only && steps < 4) || vsteps < 4) {
    std::fprintf(stderr, "bench_roll_cycle: at least 4 steps each\n");
    return 2;
  }
  try {
    // The viscous stations' population control (station_vortices.hpp); 0 0 is the earlier one.
    ssfsrvm::section::vortex::StationVortices::setPopulationDefaults(merge_levels, merge_near);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_roll_cycle: %s\n", e.what());
    return 2;
  }
  std::FILE* trace = nullptr;
  if (!trace_file.empty() && !(trace = std::fopen(trace_file.c_str(), "w"))) {
    std::fprintf(stderr, "bench_roll_cycle: cannot write the trace file '%s'\n", trace_file.c_str());
    return 2;
  }
  Run inv;
  if (!viscous_only) inv = run(case_file, sets, false, steps, trace);
  const Run vis = run(case_file, sets, true, vsteps, trace);
  if (trace) std::fclose(trace);
  const int threads = omp_get_max_threads();
  if (json) {
    std::printf("{\"threads\": %d, \"viscous_steps\": %d, \"viscous_steps_per_cycle\": %.4g, \"viscous_s_per_cycle\": %.4g, "
                "\"viscous_s_per_cycle_last_quarter\": %.4g, \"viscous_blobs_at_end\": %zu, \"viscous_cpu_s_per_cycle\": %.4g",
                threads, vsteps, stepsPerCycle(vis), vis.mean * stepsPerCycle(vis), vis.last_quarter * stepsPerCycle(vis), vis.blobs,
                vis.cpu * stepsPerCycle(vis));
    if (!viscous_only)
      std::printf(", \"inviscid_steps\": %d, \"inviscid_steps_per_cycle\": %.4g, \"inviscid_s_per_cycle\": %.4g, "
                  "\"inviscid_cpu_s_per_cycle\": %.4g",
                  steps, stepsPerCycle(inv), inv.mean * stepsPerCycle(inv), inv.cpu * stepsPerCycle(inv));
    std::printf("}\n");
    return 0;
  }
  std::printf("%s, %d threads:\n", case_file.c_str(), threads);
  if (!viscous_only) print("inviscid", inv);
  print("viscous", vis);
  if (!viscous_only) std::printf("  ratio viscous / inviscid per step (wall): %.1f\n", vis.mean / inv.mean);
  return 0;
}
