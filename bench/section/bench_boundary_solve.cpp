// What a station pays when its section changes (forward speed: every step), side by side in one
// run (issue 5): a fresh SectionFlow (domain, Cauchy matrix assembly, dense LU, rcond, added mass)
// against its parts, a bare dense LU of the same size, and one RK4 surface step on it.
//   bench_boundary_solve [panels ...] [--json]     (default: 100 200 400 panels; CPU seconds, best of 3)
//   bench_boundary_solve --case FILE [--set key=value ...] [--steps N] [--planes K]   (a forward-speed case's own sections)
// Section: a half-immersed circle of the default hull's beam (R = 0.2 m); the domain as the ship
// case lays it for the default hull's roll period (solver/cases/ship_case.cpp: beaches of 2
// wavelengths, fs_dx = lambda / 20, fs_dx_near = beam / 20, closure lambda / 8).
// --case: the case is run N steps inviscid (default 8) with every station wrapped; the sections each
// plane is given are kept, and for K planes (default 3, spread over the hull) every consecutive pair
// of sections is rebuilt here on the case's tank (its summary.json) to split a section change into
// domain / assembly + LU (CauchySolver) / the whole SectionFlow, against a bare LU of the same size,
// and to count the domain nodes that keep their position (what a reuse of assembled blocks could
// keep). The stations' own setSection / loads / advance CPU time per step is printed too.
#include <Eigen/Dense>

#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include <filesystem>
#include <fstream>
#include <map>
#include <array>
#include <algorithm>
#include <mutex>
#include <nlohmann/json.hpp>

#include "solver/cases/ship_case.hpp"
#include "solver/section/cauchy_solver.hpp"
#include "solver/section/loads.hpp"
#include "solver/section/flow_station.hpp"
#include "solver/section/section_flow.hpp"

namespace {
using namespace ssfsrvm::section;
// CPU time of this thread: the shared machine's load does not enter (everything here is one thread).
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

FlowSpec spec(int panels) {
  const double t0 = 1.7, lam = 9.81 * t0 * t0 / (2 * std::numbers::pi), beam = 0.4;
  FlowSpec f;
  f.domain.depth = std::max(lam / 2, 3 * beam);
  f.domain.half_length = 0.5 * beam + 5 * lam;
  f.domain.fs_dx = lam / 20;
  f.domain.fs_dx_near = std::min(lam / 60, beam / 20);
  f.domain.closure_dx_max = lam / 8;
  f.domain.body_panels = panels;
  f.beach = {2 * lam, 2 * std::numbers::pi / t0};
  return f;
}

template <class F>
double best(int repeats, F&& f) {
  double b = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = cpuSeconds();
    f();
    b = std::min(b, cpuSeconds() - t0);
  }
  return b;
}

struct Row {
  int panels = 0, unknowns = 0, nodes = 0;
  double domain = 0, solver = 0, lu = 0, flow = 0, solve = 0, step = 0;
};

Row measure(int panels) {
  const Contour body = circleSection(0.2, 0, 2048);
  const FlowSpec f = spec(panels);
  Row r;
  r.panels = panels;
  Domain d;
  r.domain = best(3, [&] { d = buildDomain(&body, f.domain); });
  r.nodes = static_cast<int>(d.size());
  std::unique_ptr<CauchySolver> cs;
  r.solver = best(3, [&] { cs = std::make_unique<CauchySolver>(d); });
  r.unknowns = cs->unknowns();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd A(r.unknowns, r.unknowns);
  for (Eigen::Index j = 0; j < A.cols(); ++j)
    for (Eigen::Index i = 0; i < A.rows(); ++i) A(i, j) = u(rng) + (i == j ? r.unknowns : 0);
  r.lu = best(3, [&] {
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    if (!(lu.rcond() > 0)) std::abort();
  });
  std::unique_ptr<SectionFlow> flow;
  r.flow = best(3, [&] { flow = std::make_unique<SectionFlow>(&body, f); });
  std::vector<double> pk(d.size(), 0.1), sk(d.size(), 0.2);
  r.solve = best(5, [&] { (void)cs->solve(pk, sk); });
  Eigen::VectorXd eta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow->surfaceSize())), phi = eta;
  r.step = best(3, [&] { stepSurfaceRk4(*flow, 0, 0.01, eta, phi, [](double) { return Vec3d(0, 0, 0.1); }); });
  return r;
}
// A changed section through the fixed block (DomainSpec::fs_fixed_from, CauchySolver::FixedBlock)
// against a fresh dense CauchySolver on the same domain, and the block's one-off cost.
struct ReuseRow {
  int panels = 0, unknowns = 0, band = 0;
  double fresh = 0, reused = 0, block = 0, lu = 0, diff = 0;
};

ReuseRow measureReuse(int panels) {
  FlowSpec f = spec(panels);
  f.domain.fs_fixed_from = 0.2 + 2 * f.domain.fs_dx_near;  // the circle's half beam and two near panels
  // Two sections as a hull passing the plane gives them: the block built on the first, timed on the second.
  const Contour first = circleSection(0.195, 0, 2048), body = circleSection(0.2, 0, 2048);
  const Domain d0 = buildDomain(&first, f.domain), d = buildDomain(&body, f.domain);
  std::shared_ptr<const CauchySolver::FixedBlock> blk;
  ReuseRow r;
  r.panels = panels;
  r.block = best(3, [&] { blk = CauchySolver::fixedBlock(d0); });
  if (!blk || !CauchySolver::fits(*blk, d)) std::abort();
  std::unique_ptr<CauchySolver> dense, reused;
  r.fresh = best(3, [&] { dense = std::make_unique<CauchySolver>(d); });
  r.reused = best(3, [&] { reused = std::make_unique<CauchySolver>(d, blk); });
  r.unknowns = reused->unknowns();
  r.band = reused->unknowns() - reused->fixedUnknowns();
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(r.unknowns, r.unknowns) + r.unknowns * Eigen::MatrixXd::Identity(r.unknowns, r.unknowns);
  r.lu = best(3, [&] {
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    if (!(lu.rcond() > 0)) std::abort();
  });
  std::vector<double> pk(d.size()), sk(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) pk[i] = std::sin(0.1 * static_cast<double>(i)), sk[i] = std::cos(0.3 * static_cast<double>(i));
  const auto fa = dense->solve(pk, sk), fb = reused->solve(pk, sk);
  double e = 0, m = 0;
  for (std::size_t i = 0; i < fa.size(); ++i) e = std::max(e, std::abs(fa[i] - fb[i])), m = std::max(m, std::abs(fa[i]));
  r.diff = e / m;
  return r;
}

// A plane's changed sections one after another (a hull passing: circle R 0.19 + 0.0005 k m, k = 0 .. K),
// three ways side by side: the fresh dense solver (the lattice domain, CauchySolver(d)), the fixed block
// (CauchySolver(d, block): X, S and its LU per section) and the preconditioned path (CauchySolver(d,
// block, reference): the reference passed on as SectionFlow passes it). Per section: the solver alone,
// then a whole station step on SectionFlow (construction with its mode problems and added mass, the
// loads' evaluation, one RK4 surface step), the solves it makes counted.
struct SequenceRow {
  int panels = 0, unknowns = 0, band = 0, sections = 0;
  double dense = 0, block = 0, refd = 0;            // solver per section, CPU s
  double step_dense = 0, step_block = 0, step_ref = 0;  // SectionFlow step per section, CPU s
  double solve_dense = 0, solve_block = 0, solve_ref = 0, solve_ref2 = 0, solve_ref3 = 0, solve_iterations = 0;  // one solve, CPU s
  double lu = 0, diff = 0, diff_flow = 0;
  long solves_per_step = 0, iterations = 0, ref_solves = 0, refactorised = 0, fallbacks = 0;
  int probe_max = 0;
};

SequenceRow measureSequence(int panels, int sections, double dr, int refactor_iterations, int contour_points) {
  FlowSpec f = spec(panels);
  f.domain.fs_fixed_from = 0.2 + 2 * f.domain.fs_dx_near;
  std::vector<Contour> secs;
  for (int k = 0; k <= sections; ++k) secs.push_back(circleSection(0.2 - dr * (sections - k), 0, contour_points));
  std::vector<Domain> doms;
  for (const auto& c : secs) doms.push_back(buildDomain(&c, f.domain));
  const auto blk = CauchySolver::fixedBlock(doms.front());
  if (!blk) std::abort();
  SequenceRow r;
  r.panels = panels, r.sections = sections;
  std::vector<double> pk(doms.back().size()), sk(doms.back().size());
  for (std::size_t i = 0; i < pk.size(); ++i) pk[i] = std::sin(0.1 * static_cast<double>(i)), sk[i] = std::cos(0.3 * static_cast<double>(i));
  // The solver alone, per section (section 0 builds the first reference, not timed), the three
  // interleaved section by section (a shared machine's load drifts).
  std::shared_ptr<CauchySolver> ref = std::make_shared<CauchySolver>(doms.front(), blk);
  ref->prepareAsReference();  // as SectionFlow does (its cost is in the reference column when it refactorises)
  for (int k = 1; k <= sections; ++k) {
    const Domain& d = doms[static_cast<std::size_t>(k)];
    std::unique_ptr<CauchySolver> a, b;
    std::shared_ptr<CauchySolver> c;
    double t0 = cpuSeconds();
    a = std::make_unique<CauchySolver>(d);
    r.dense += cpuSeconds() - t0;
    t0 = cpuSeconds();
    b = std::make_unique<CauchySolver>(d, blk);
    r.block += cpuSeconds() - t0;
    t0 = cpuSeconds();
    c = std::make_shared<CauchySolver>(d, blk, ref, refactor_iterations);
    if (!c->usesReference()) c->prepareAsReference();
    r.refd += cpuSeconds() - t0;
    r.probe_max = std::max(r.probe_max, c->probeIterations());
    if (!c->usesReference()) ref = c, ++r.refactorised;
    if (k == sections) {
      r.unknowns = a->unknowns(), r.band = a->unknowns() - b->fixedUnknowns();
      r.solve_dense = best(5, [&] { (void)a->solve(pk, sk); });
      r.solve_block = best(5, [&] { (void)b->solve(pk, sk); });
      r.solve_ref = best(5, [&] { (void)c->solve(pk, sk); });
      using Data = std::vector<const std::vector<double>*>;
      r.solve_ref2 = best(5, [&] { (void)c->solve(Data{&pk, &pk}, Data{&sk, &pk}); });
      r.solve_ref3 = best(5, [&] { (void)c->solve(Data{&pk, &pk, &sk}, Data{&sk, &pk, &pk}); });
      const long it0 = c->iterationCount(), s0 = c->solveCount();
      (void)c->solve(pk, sk);
      r.solve_iterations = static_cast<double>(c->iterationCount() - it0) / static_cast<double>(c->solveCount() - s0);
      const auto fa = a->solve(pk, sk), fc = c->solve(pk, sk);
      double e = 0, m = 0;
      for (std::size_t i = 0; i < fa.size(); ++i) e = std::max(e, std::abs(fa[i] - fc[i])), m = std::max(m, std::abs(fa[i]));
      r.diff = e / m;
    }
  }
  r.dense /= sections, r.block /= sections, r.refd /= sections;
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(r.unknowns, r.unknowns) + r.unknowns * Eigen::MatrixXd::Identity(r.unknowns, r.unknowns);
  r.lu = best(3, [&] {
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    if (!(lu.rcond() > 0)) std::abort();
  });
  // A station's step per section: a fresh SectionFlow, the loads' evaluation, one RK4 step.
  FlowSpec fd = f, fb = f, fr = f;
  fd.domain.fs_fixed_from = 0;  // the default layout: a fresh dense LU per section
  fr.reference_solve = true;
  fr.reference_iterations = refactor_iterations;
  std::unique_ptr<SectionFlow> prev_ref = std::make_unique<SectionFlow>(&secs.front(), fr);
  Vec3d last_dense = Vec3d::Zero(), last_ref = Vec3d::Zero();
  for (int k = 1; k <= sections; ++k) {
    const Contour& c = secs[static_cast<std::size_t>(k)];
    auto step = [&](const FlowSpec& fs, std::unique_ptr<SectionFlow>& keep, std::shared_ptr<const FlowReference> reference, Vec3d& rest) {
      const double t0 = cpuSeconds();
      auto flow = std::make_unique<SectionFlow>(&c, fs, nullptr, std::move(reference));
      Eigen::VectorXd eta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow->surfaceSize())), phi = eta;
      for (Eigen::Index i = 0; i < eta.size(); ++i) eta(i) = 1e-3 * std::sin(3.0 * flow->surfaceY(static_cast<std::size_t>(i)));
      rest = flow->evaluate(0, eta, phi, Vec3d(0.01, 0, 0.1)).rest;
      stepSurfaceRk4(*flow, 0, 0.01, eta, phi, [](double) { return Vec3d(0.01, 0, 0.1); });
      const double dt = cpuSeconds() - t0;
      keep = std::move(flow);
      return dt;
    };
    std::unique_ptr<SectionFlow> fd_flow, fb_flow, fr_flow;
    Vec3d rest_block;
    r.step_dense += step(fd, fd_flow, nullptr, last_dense);
    r.step_block += step(fb, fb_flow, nullptr, rest_block);
    r.step_ref += step(fr, fr_flow, prev_ref->reference(), last_ref);
    r.solves_per_step = fr_flow->solver().solveCount();
    r.iterations += fr_flow->solver().iterationCount();
    r.fallbacks += fr_flow->solver().fallbackCount();
    if (fr_flow->solver().usesReference()) r.ref_solves += fr_flow->solver().solveCount();
    r.diff_flow = std::max(r.diff_flow, (last_ref - rest_block).norm() / rest_block.norm());
    prev_ref = std::move(fr_flow);
  }
  r.step_dense /= sections, r.step_block /= sections, r.step_ref /= sections;
  return r;
}

// A plane's station steps (the sequence of --sequence) pass by pass: the fresh dense LU on the default
// layout and the reference path alternately, a whole pass of 20 sections each, so that each variant's
// allocations follow one another as in a ship run of that variant (interleaved section by section, the
// allocator's returns and re-faults of one variant's matrices fall on the other's). Also for a profiler
// (P_ONLY_REFERENCE=1: the reference passes only).
int alonePasses(int panels, int sections, int passes, int contour_points) {
  FlowSpec f = spec(panels);
  f.domain.fs_fixed_from = 0.2 + 2 * f.domain.fs_dx_near;
  f.reference_solve = true;
  FlowSpec fd = f;
  fd.domain.fs_fixed_from = 0, fd.reference_solve = false;
  std::vector<Contour> secs;
  for (int k = 0; k <= sections; ++k) secs.push_back(circleSection(0.2 - 0.01 / sections * (sections - k), 0, contour_points));
  const bool only_ref = std::getenv("P_ONLY_REFERENCE") != nullptr;
  double best_ref = 1e300, best_dense = 1e300;
  std::vector<double> ref_passes, dense_passes;
  auto pass = [&](bool ref) {
    double total = 0;
    std::unique_ptr<SectionFlow> prev = std::make_unique<SectionFlow>(&secs.front(), ref ? f : fd);
    for (int k = 1; k <= sections; ++k) {
      const double t0 = cpuSeconds();
      auto flow = std::make_unique<SectionFlow>(&secs[static_cast<std::size_t>(k)], ref ? f : fd, nullptr,
                                                ref ? prev->reference() : nullptr);
      Eigen::VectorXd eta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow->surfaceSize())), phi = eta;
      for (Eigen::Index i = 0; i < eta.size(); ++i) eta(i) = 1e-3 * std::sin(3.0 * flow->surfaceY(static_cast<std::size_t>(i)));
      (void)flow->evaluate(0, eta, phi, Vec3d(0.01, 0, 0.1));
      stepSurfaceRk4(*flow, 0, 0.01, eta, phi, [](double) { return Vec3d(0.01, 0, 0.1); });
      total += cpuSeconds() - t0;
      prev = std::move(flow);
    }
    return total / sections;
  };
  for (int p = 0; p < passes; ++p) {
    if (!only_ref) dense_passes.push_back(pass(false)), best_dense = std::min(best_dense, dense_passes.back());
    ref_passes.push_back(pass(true)), best_ref = std::min(best_ref, ref_passes.back());
  }
  std::printf("%d panels, %d sections, %d passes each, CPU s per step: dense (default layout) best %.4f [", panels, sections, passes, best_dense);
  for (double v : dense_passes) std::printf(" %.4f", v);
  std::printf(" ], reference best %.4f [", best_ref);
  for (double v : ref_passes) std::printf(" %.4f", v);
  if (only_ref) std::printf(" ]\n");
  else std::printf(" ], ratio of the bests %.2f\n", best_dense / best_ref);
  return 0;
}

// The sections a plane is given, and the CPU time of the stations' calls.
struct Recorder {
  std::mutex mutex;
  std::map<long, std::vector<std::pair<std::vector<Contour>, cplx>>> sections;
  double set_section = 0, loads = 0, advance = 0;  // CPU s, all stations
  long set_section_calls = 0, changed_calls = 0;
};

class RecordingStation : public StationModel {
public:
  RecordingStation(long id, std::unique_ptr<StationModel> inner, std::shared_ptr<Recorder> rec)
      : id_(id), inner_(std::move(inner)), rec_(std::move(rec)) {}
  void setSection(const std::vector<Contour>& loops, cplx ref) override {
    const double t0 = cpuSeconds();
    inner_->setSection(loops, ref);
    const double dt = cpuSeconds() - t0;
    const std::lock_guard<std::mutex> lock(rec_->mutex);
    rec_->set_section += dt, ++rec_->set_section_calls;
    auto& v = rec_->sections[id_];
    if (v.empty() || !same(v.back(), loops, ref)) v.emplace_back(loops, ref), ++rec_->changed_calls;
  }
  SectionLoads loads(double t, const Kinematics& k) override {
    const double t0 = cpuSeconds();
    auto l = inner_->loads(t, k);
    add(rec_->loads, t0);
    return l;
  }
  void advance(double t, double dt, const StepMotion& m) override {
    const double t0 = cpuSeconds();
    inner_->advance(t, dt, m);
    add(rec_->advance, t0);
  }
  StationView view() const override { return inner_->view(); }
  std::size_t blobCount() const override { return inner_->blobCount(); }

private:
  static bool same(const std::pair<std::vector<Contour>, cplx>& a, const std::vector<Contour>& loops, cplx ref) {
    if (a.second != ref || a.first.size() != loops.size()) return false;
    for (std::size_t k = 0; k < loops.size(); ++k)
      if (a.first[k].points != loops[k].points) return false;
    return true;
  }
  void add(double& acc, double t0) {
    const double dt = cpuSeconds() - t0;
    const std::lock_guard<std::mutex> lock(rec_->mutex);
    acc += dt;
  }
  long id_;
  std::unique_ptr<StationModel> inner_;
  std::shared_ptr<Recorder> rec_;
};

// Every plane's recorded sections replayed through inviscid flow stations on the case's tank, one
// station per plane, at rest: setSection + loads + advance per step, CPU time summed over the planes,
// with the default surface layout (a fresh dense LU per changed section) and with fs_fixed_from just
// beyond the widest waterline of the run (the fixed block, built once for all planes). The loads of
// the two differ by the layouts' discretisation (not round-off): printed as the largest difference
// of a plane's final rest force against the largest plane's.
void replayWithFixedBlock(const std::map<long, std::vector<std::pair<std::vector<Contour>, cplx>>>& sections,
                          const FlowSpec& tank, double dt, int steps) {
  double widest = 0;
  for (const auto& [id, v] : sections)
    for (const auto& sec : v)
      for (const auto& loop : sec.first)
        for (const auto& p : loop.points)
          if (p.y() <= 0) widest = std::max(widest, std::abs(p.x()));
  StationSpec st;
  st.flow = tank;
  st.dt = dt;
  double cpu[2] = {0, 0};
  std::map<long, Vec3d> rest[2];
  // The two variants plane by plane, alternately (a shared machine's load drifts over a run).
  const double fixed_from = widest + 2 * tank.domain.fs_dx_near;
  for (const auto& [id, v] : sections) {
    for (int variant = 0; variant < 2; ++variant) {
      st.flow.domain.fs_fixed_from = variant == 0 ? 0.0 : fixed_from;
      auto station = makeFlowStation(st);
      StepMotion m;
      m.dt = dt;
      double t = 0;
      const double t0 = cpuSeconds();
      for (const auto& sec : v) {
        station->setSection(sec.first, sec.second);
        const auto l = station->loads(t, m.start);
        rest[variant][id] = l.rest;
        station->advance(t, dt, m);
        t += dt;
      }
      cpu[variant] += cpuSeconds() - t0;
    }
  }
  // How many of the sections had fixed nodes that fit one block (the rest went the dense way).
  long with_body = 0, fitting = 0;
  std::shared_ptr<const CauchySolver::FixedBlock> blk;
  for (const auto& [id, v] : sections)
    for (const auto& sec : v) {
      const Contour* body = nullptr;
      for (const auto& loop : sec.first) {
        double zmin = 1e300;
        for (const auto& p : loop.points) zmin = std::min(zmin, p.y());
        if (zmin < 0) body = &loop;
      }
      if (!body) continue;
      ++with_body;
      const Domain d = buildDomain(body, st.flow.domain);
      if (!blk && !d.fixed.empty()) blk = CauchySolver::fixedBlock(d);
      if (blk && CauchySolver::fits(*blk, d)) ++fitting;
    }
  std::printf("    sections with a body %ld, of them on the one fixed block %ld\n", with_body, fitting);
  // Against the largest plane's force (a plane at the bow's tip has next to none).
  double worst = 0, largest = 0;
  for (const auto& [id, r0] : rest[0]) largest = std::max(largest, r0.norm()), worst = std::max(worst, (rest[1][id] - r0).norm());
  worst = largest > 0 ? worst / largest : 0.0;
  std::printf("  replay of the recorded sections, %zu planes, inviscid stations at rest (setSection + loads + advance):\n",
              sections.size());
  std::printf("    CPU per step, all planes: default layout (fresh dense LU per section) %.4f s, fixed block (fs_fixed_from %.4g m) "
              "%.4f s: %.2fx; final rest forces differ by up to %.2g of the largest plane's (the two layouts' discretisation)\n",
              cpu[0] / steps, fixed_from, cpu[1] / steps, cpu[0] / cpu[1], worst);
}

// The same recorded sections through SectionFlow directly, as a flow station steps them (a new flow
// per changed section with the surface state interpolated onto it, the loads' evaluation, one RK4
// step; the station's deformation stream function left out and a body velocity given instead, the
// same in every variant), three ways
// plane by plane alternately: the default layout, the fixed block, the fixed block with the reference
// path (FlowSpec::reference_solve, each plane passing its flow's reference() on: what the station
// does once it passes it, see bench/README.md). CPU per step over all planes; solves counted.
void replayWithReference(const std::map<long, std::vector<std::pair<std::vector<Contour>, cplx>>>& sections,
                         const FlowSpec& tank, double dt, int steps) {
  double widest = 0;
  for (const auto& [id, v] : sections)
    for (const auto& sec : v)
      for (const auto& loop : sec.first)
        for (const auto& p : loop.points)
          if (p.y() <= 0) widest = std::max(widest, std::abs(p.x()));
  const double fixed_from = widest + 2 * tank.domain.fs_dx_near;
  double cpu[3] = {0, 0, 0};
  long solves[3] = {0, 0, 0}, changed = 0, by_reference = 0, iterations = 0, ref_solves = 0, fallbacks = 0;
  std::map<long, Vec3d> rest[3];
  for (const auto& [id, v] : sections) {
    for (int variant = 0; variant < 3; ++variant) {
      FlowSpec f = tank;
      f.domain.fs_fixed_from = variant == 0 ? 0.0 : fixed_from;
      f.reference_solve = variant == 2;
      std::unique_ptr<SectionFlow> flow;
      Eigen::VectorXd eta, phi;
      const std::vector<Contour>* last = nullptr;
      double t = 0;
      const double t0 = cpuSeconds();
      for (const auto& sec : v) {
        const Contour* body = nullptr;
        for (const auto& loop : sec.first) {
          double zmin = 1e300;
          for (const auto& p : loop.points) zmin = std::min(zmin, p.y());
          if (zmin < 0) body = &loop;
        }
        bool same = last && last->size() == sec.first.size();
        for (std::size_t k = 0; same && k < sec.first.size(); ++k) same = (*last)[k].points == sec.first[k].points;
        if (!flow || !same) {
          FlowSpec fk = f;
          fk.ref = sec.second;
          auto next = std::make_unique<SectionFlow>(body, fk, nullptr, flow ? flow->reference() : nullptr);
          const auto m = static_cast<Eigen::Index>(next->surfaceSize());
          Eigen::VectorXd e = Eigen::VectorXd::Zero(m), p = e;
          if (flow) {  // linear in y from the old surface nodes (sorted)
            std::vector<std::array<double, 3>> old;
            for (std::size_t i = 0; i < flow->surfaceSize(); ++i)
              old.push_back({flow->surfaceY(i), eta(static_cast<Eigen::Index>(i)), phi(static_cast<Eigen::Index>(i))});
            std::sort(old.begin(), old.end());
            for (Eigen::Index i = 0; i < m; ++i) {
              const double y = next->surfaceY(static_cast<std::size_t>(i));
              auto it = std::lower_bound(old.begin(), old.end(), std::array<double, 3>{y, -1e300, -1e300});
              if (it == old.begin()) e(i) = old.front()[1], p(i) = old.front()[2];
              else if (it == old.end()) e(i) = old.back()[1], p(i) = old.back()[2];
              else {
                const auto& b = *it;
                const auto& a = *(it - 1);
                const double w = b[0] > a[0] ? (y - a[0]) / (b[0] - a[0]) : 0.0;
                e(i) = a[1] + w * (b[1] - a[1]), p(i) = a[2] + w * (b[2] - a[2]);
              }
            }
          }
          if (flow) {
            solves[variant] += flow->solver().solveCount();
            if (variant == 2) iterations += flow->solver().iterationCount(), fallbacks += flow->solver().fallbackCount();
          }
          flow = std::move(next), eta = e, phi = p;
          if (variant == 2 && body) {
            ++changed;
            if (flow->solver().usesReference()) ++by_reference;
          }
        }
        last = &sec.first;
        // A body moving (sway, heave, roll rate) so that every solve has data (a body at rest in calm
        // water without the deformation's stream function would give zero right-hand sides).
        const Vec3d vel(0.01, 0.01, 0.05);
        if (flow->hasBody()) rest[variant][id] = flow->evaluate(t, eta, phi, vel).rest;
        stepSurfaceRk4(*flow, t, dt, eta, phi, [&](double) { return vel; });
        t += dt;
      }
      cpu[variant] += cpuSeconds() - t0;
      if (flow) {
        solves[variant] += flow->solver().solveCount();
        if (variant == 2) iterations += flow->solver().iterationCount(), fallbacks += flow->solver().fallbackCount();
      }
    }
  }
  double worst = 0, largest = 0;
  for (const auto& [id, r0] : rest[1]) largest = std::max(largest, r0.norm()), worst = std::max(worst, (rest[2][id] - r0).norm());
  worst = largest > 0 ? worst / largest : 0.0;
  (void)ref_solves;
  std::printf("  replay through SectionFlow (the station's rebuild, interpolation, loads' evaluation, RK4 step), %zu planes:\n",
              sections.size());
  std::printf("    CPU per step, all planes: default layout %.4f s, fixed block %.4f s, fixed block + reference %.4f s: "
              "%.2fx / %.2fx on the two; solves per step %.1f / %.1f / %.1f\n",
              cpu[0] / steps, cpu[1] / steps, cpu[2] / steps, cpu[0] / cpu[2], cpu[1] / cpu[2],
              static_cast<double>(solves[0]) / steps, static_cast<double>(solves[1]) / steps, static_cast<double>(solves[2]) / steps);
  std::printf("    changed sections with a body %ld, of them on the reference path %ld; preconditioned iterations %ld (%.2f per solve of "
              "the run), fallbacks %ld; final rest forces, reference against block: up to %.2g of the largest plane's\n",
              changed, by_reference, iterations, solves[2] > 0 ? static_cast<double>(iterations) / static_cast<double>(solves[2]) : 0.0,
              fallbacks, worst);
}

int forwardSpeedCase(const std::string& file, const std::vector<std::string>& sets, int steps, int planes) {
  using namespace ssfsrvm::cases;
  const auto out = std::filesystem::temp_directory_path() / ("bench_boundary_solve_" + std::to_string(::getpid()));
  ShipCase c;
  ParamTable t;
  declareShipCase(t, c);
  t.loadFile(file);
  for (const auto& a : sets) t.assign(a);
  t.assign("numerics.viscous=false");
  auto rec = std::make_shared<Recorder>();
  RunPlacement placement;
  placement.station_hook = [rec](long id, std::unique_ptr<StationModel> m) {
    return std::unique_ptr<StationModel>(std::make_unique<RecordingStation>(id, std::move(m), rec));
  };
  double run_cpu = 0;
  {
    auto sim = makeShipRun(c, out, placement);
    {  // the set-up's first sections are not a step's
      const std::lock_guard<std::mutex> lock(rec->mutex);
      rec->set_section = rec->loads = rec->advance = 0, rec->set_section_calls = rec->changed_calls = 0;
    }
    timespec a{}, b{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &a);
    for (int k = 0; k < steps; ++k) sim->step();
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
    run_cpu = static_cast<double>(b.tv_sec - a.tv_sec) + 1e-9 * static_cast<double>(b.tv_nsec - a.tv_nsec);
  }  // the summary (with the tank) is written here
  nlohmann::json summary;
  std::ifstream(out / "summary.json") >> summary;
  std::filesystem::remove_all(out);
  const auto& tank = summary.at("tank");
  // The flow station's tank as ship_case.cpp lays it (fs_growth 1.15 there, not in the summary).
  FlowSpec f;
  f.rho = c.condition.rho;
  f.g = c.g;
  f.domain.depth = tank.at("depth_m");
  f.domain.half_length = tank.at("half_length_m");
  f.domain.body_panels = c.body_panels;
  f.domain.fs_dx = tank.at("fs_dx_m");
  f.domain.fs_dx_near = tank.at("fs_dx_near_m");
  f.domain.fs_growth = 1.15;
  f.domain.closure_dx_max = tank.at("wavelength_m").get<double>() / 8;
  f.beach = {tank.at("beach_length_m").get<double>(), tank.at("beach_strength_1_s").get<double>()};
  std::printf("%s: %d steps inviscid, %ld setSection calls, %ld with a changed section\n", file.c_str(), steps,
              rec->set_section_calls, rec->changed_calls);
  std::printf("  CPU per step, all stations: setSection %.4f s, loads %.4f s, advance %.4f s; the whole process %.4f s\n",
              rec->set_section / steps, rec->loads / steps, rec->advance / steps, run_cpu / steps);
  // Planes with a body in every recorded section, spread over the hull.
  std::vector<long> ids;
  for (const auto& [id, v] : rec->sections) {
    bool all = v.size() >= 2;
    for (const auto& s : v) all = all && !s.first.empty();
    if (all) ids.push_back(id);
  }
  if (ids.empty()) {
    std::printf("  no plane had two changed sections with a body: nothing to split\n");
    return 0;
  }
  std::vector<long> pick;
  for (int k = 0; k < planes; ++k) pick.push_back(ids[ids.size() * static_cast<std::size_t>(2 * k + 1) / static_cast<std::size_t>(2 * planes)]);
  pick.erase(std::unique(pick.begin(), pick.end()), pick.end());
  std::printf("  %6s %6s %8s | %9s %10s %9s %9s | nodes kept from the previous section: %s\n", "plane", "nodes", "unknowns",
              "domain", "CauchySolv", "bare LU", "SectionFl", "surface / walls+bottom / body; body loop points");
  for (long id : pick) {
    const auto& v = rec->sections[id];
    double dom = 0, sol = 0, lu = 0, flow = 0;
    std::size_t kept[3] = {0, 0, 0}, total[3] = {0, 0, 0};
    int nodes = 0, unknowns = 0;
    std::size_t contour = 0;  // points of the body loop as the station gets it (what reflection walks)
    Domain prev;
    for (std::size_t k = 0; k < v.size(); ++k) {
      FlowSpec fk = f;
      fk.ref = v[k].second;
      const Contour* body = nullptr;
      for (const auto& loop : v[k].first) {
        double zmin = 1e300;
        for (const auto& p : loop.points) zmin = std::min(zmin, p.y());
        if (zmin < 0) body = &loop;
      }
      if (body) contour = body->points.size();
      Domain d;
      dom += best(1, [&] { d = buildDomain(body, fk.domain); });
      std::unique_ptr<CauchySolver> cs;
      sol += best(1, [&] { cs = std::make_unique<CauchySolver>(d); });
      Eigen::MatrixXd A = Eigen::MatrixXd::Random(cs->unknowns(), cs->unknowns()) +
                          cs->unknowns() * Eigen::MatrixXd::Identity(cs->unknowns(), cs->unknowns());
      lu += best(1, [&] {
        Eigen::PartialPivLU<Eigen::MatrixXd> l(A);
        if (!(l.rcond() > 0)) std::abort();
      });
      flow += best(1, [&] { SectionFlow s(body, fk); });
      nodes = static_cast<int>(d.size()), unknowns = cs->unknowns();
      if (k > 0) {
        for (std::size_t i = 0; i < d.size(); ++i) {
          const int g = d.kind[i] == NodeKind::FreeSurface ? 0 : (d.kind[i] == NodeKind::Wall || d.kind[i] == NodeKind::WallCorner) ? 1 : 2;
          ++total[g];
          bool found = false;
          for (std::size_t j = 0; j < prev.size() && !found; ++j) found = prev.kind[j] == d.kind[i] && std::abs(prev.z[j] - d.z[i]) < 1e-12;
          if (found) ++kept[g];
        }
      }
      prev = d;
    }
    const double n = static_cast<double>(v.size());
    std::printf("  %6ld %6d %8d | %8.4fs %9.4fs %8.4fs %8.4fs | %zu/%zu, %zu/%zu, %zu/%zu (%zu sections); %zu\n", id, nodes,
                unknowns, dom / n, sol / n, lu / n, flow / n, kept[0], total[0], kept[1], total[1], kept[2], total[2], v.size(),
                contour);
  }
  replayWithFixedBlock(rec->sections, f, c.dt, steps);
  replayWithReference(rec->sections, f, c.dt, steps);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  bool json = false, reuse = false, sequence = false;
  int profile_passes = 0;
  int seq_sections = 20, refactor_iterations = CauchySolver::kRefactorIterations, contour_points = 2048;
  std::vector<int> panels;
  std::string case_file;
  std::vector<std::string> sets;
  int steps = 8, planes = 3;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) json = true;
    else if (std::strcmp(argv[i], "--reuse") == 0) reuse = true;
    else if (std::strcmp(argv[i], "--sequence") == 0) sequence = true;
    else if (std::strcmp(argv[i], "--alone") == 0 && i + 1 < argc) profile_passes = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--sections") == 0 && i + 1 < argc) seq_sections = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--refactor-iterations") == 0 && i + 1 < argc) refactor_iterations = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--contour-points") == 0 && i + 1 < argc) contour_points = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--case") == 0 && i + 1 < argc) case_file = argv[++i];
    else if (std::strcmp(argv[i], "--steps") == 0 && i + 1 < argc) steps = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--planes") == 0 && i + 1 < argc) planes = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--set") == 0 && i + 1 < argc) sets.emplace_back(argv[++i]);
    else if (std::atoi(argv[i]) > 0) panels.push_back(std::atoi(argv[i]));
    else {
      std::fprintf(stderr, "bench_boundary_solve: unknown argument '%s' (panel counts, --json, --reuse, --sequence, --sections K, "
                   "--refactor-iterations N, --contour-points N, --alone PASSES, --case FILE, --set key=value, --steps N, --planes K)\n", argv[i]);
      return 2;
    }
  }
  if (!case_file.empty()) {
    if (steps < 2 || planes < 1) {
      std::fprintf(stderr, "bench_boundary_solve: --steps at least 2, --planes at least 1\n");
      return 2;
    }
    return forwardSpeedCase(case_file, sets, steps, planes);
  }
  if (profile_passes > 0) {
    for (int p : panels.empty() ? std::vector<int>{80, 400} : panels) alonePasses(p, seq_sections, profile_passes, contour_points);
    return 0;
  }
  if (sequence) {
    if (panels.empty()) panels = {80, 200, 400};
    if (contour_points < 8) {
      std::fprintf(stderr, "bench_boundary_solve: --contour-points at least 8\n");
      return 2;
    }
    std::printf("a plane's changed sections: circle R 0.19 -> 0.2 m (%d contour points) in %d steps of %.2g m (the ship tank, fs_fixed_from "
                "0.24 m), CPU s per section; the three side by side section by section:\n", contour_points, seq_sections, 0.01 / seq_sections);
    std::printf("%7s %8s %5s | %9s %9s %9s %6s %6s | %9s | %9s %9s %9s %6s %6s | %s\n", "panels", "unknowns", "band", "dense",
                "block", "reference", "d/ref", "b/ref", "bare LU", "step dense", "step block", "step ref", "d/ref", "b/ref",
                "solves per step, iterations per solve, refactorised, probe max, fallbacks, solution difference, rest difference (ref vs block)");
    for (int p : panels) {
      const SequenceRow r = measureSequence(p, seq_sections, 0.01 / seq_sections, refactor_iterations, contour_points);
      std::printf("%7d %8d %5d | %8.4fs %8.4fs %8.4fs %6.2f %6.2f | %8.4fs | %8.4fs %8.4fs %8.4fs %6.2f %6.2f | %ld, %.2f, %ld of %d, %d, %ld, %.2g, %.2g\n",
                  r.panels, r.unknowns, r.band, r.dense, r.block, r.refd, r.dense / r.refd, r.block / r.refd, r.lu, r.step_dense,
                  r.step_block, r.step_ref, r.step_dense / r.step_ref, r.step_block / r.step_ref, r.solves_per_step,
                  r.ref_solves > 0 ? static_cast<double>(r.iterations) / static_cast<double>(r.ref_solves) : 0.0, r.refactorised,
                  r.sections, r.probe_max, r.fallbacks, r.diff, r.diff_flow);
      std::printf("%7s one solve (last section): dense %.3g ms, block %.3g ms, reference %.3g ms (%.0f iterations); two side by side %.3g ms, three %.3g ms\n",
                  "", 1e3 * r.solve_dense, 1e3 * r.solve_block, 1e3 * r.solve_ref, r.solve_iterations, 1e3 * r.solve_ref2, 1e3 * r.solve_ref3);
    }
    return 0;
  }
  if (reuse) {
    if (panels.empty()) panels = {200, 400};
    std::printf("a changed section (circle R 0.195 -> 0.2 m, the ship tank, fs_fixed_from 0.24 m), CPU s, best of 3:\n");
    std::printf("%7s %8s %6s | %10s %10s %6s | %9s %9s | %s\n", "panels", "unknowns", "band", "fresh LU", "fixed block", "ratio",
                "bare LU", "block once", "solution difference");
    for (int p : panels) {
      const ReuseRow r = measureReuse(p);
      std::printf("%7d %8d %6d | %9.4fs %9.4fs %6.2f | %8.4fs %8.4fs | %.2g\n", r.panels, r.unknowns, r.band, r.fresh, r.reused,
                  r.fresh / r.reused, r.lu, r.block, r.diff);
    }
    return 0;
  }
  if (panels.empty()) panels = {100, 200, 400};
  if (!json)
    std::printf("%7s %6s %8s | %9s %9s %9s %9s | %9s %9s | %s\n", "panels", "nodes", "unknowns", "domain", "CauchySolv",
                "bare LU", "SectionFl", "one solve", "RK4 step", "fresh flow / RK4 step");
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Row r = measure(panels[k]);
    if (json) {
      std::printf("%s{\"panels\": %d, \"nodes\": %d, \"unknowns\": %d, \"domain_s\": %.4g, \"cauchy_solver_s\": %.4g, "
                  "\"bare_lu_s\": %.4g, \"section_flow_s\": %.4g, \"solve_s\": %.4g, \"rk4_step_s\": %.4g}%s",
                  k == 0 ? "[" : "", r.panels, r.nodes, r.unknowns, r.domain, r.solver, r.lu, r.flow, r.solve, r.step,
                  k + 1 == panels.size() ? "]\n" : ",\n");
    } else {
      std::printf("%7d %6d %8d | %8.4fs %8.4fs %8.4fs %8.4fs | %8.5fs %8.4fs | %.2f\n", r.panels, r.nodes, r.unknowns,
                  r.domain, r.solver, r.lu, r.flow, r.solve, r.step, r.flow / r.step);
    }
  }
  return 0;
}
