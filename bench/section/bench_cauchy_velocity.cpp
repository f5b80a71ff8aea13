// The boundary's Cauchy integral at a station's blobs (issue 5): CauchySolver::velocityAt by the
// element treecode at tolerance 1e-6, for one solution and for four at the same points (the
// predictor's call: the flow and the three modes), against the element sums point by point
// (tol = 0) for the error; the blobs' potential at the boundary nodes (fast::blobPotential, the
// treecode at 1e-6 against its direct sum), the other per-step sum whose targets are few; and the
// boundary solve (CauchySolver::solve, LU and formKnownMap). CPU seconds of the one thread, best of k.
// Exits 1 when an error exceeds the tolerance or one and four solutions differ.
//   bench_cauchy_velocity [N ...] [--repeats K] [--velocity-only | --potential-only] [--json]     (default N: 1000 3000 10000 30000)
// Section: bench_station_step's half-immersed circle R = 0.14 m (80 body panels, the default hull's
// station size, and its free surface), the points seeded as its blobs: 40 % in a boundary layer
// within 4 cores (0.004 m) of the wall, 60 % in a wake disc of 4 R, all 3.5 cores below the surface.
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "solver/fast/potential.hpp"
#include "solver/section/section_flow.hpp"
#include "solver/section/shapes2d.hpp"
#include "support/circle_tank.hpp"

namespace {
using namespace ssfsrvm;
using namespace ssfsrvm::section;
using cplx = std::complex<double>;

constexpr double kR = 0.14, kCore = 0.004;

FlowSpec spec() { return ssfsrvm::test::circleTank(80); }

std::vector<cplx> seededPoints(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<cplx> p;
  for (std::size_t j = 0; j < n; ++j) {
    cplx q;
    do {
      if (j % 5 < 2) q = std::polar(kR + kCore * (0.5 + 3.5 * u(rng)), -std::numbers::pi * u(rng));
      else q = std::polar(kR + 4 * kR * std::sqrt(u(rng)), -std::numbers::pi * u(rng));
    } while (q.imag() > -3.5 * kCore);
    p.push_back(q);
  }
  return p;
}

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double relL2(const std::vector<cplx>& a, const std::vector<cplx>& b) {
  double e = 0, s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e += std::norm(a[i] - b[i]), s += std::norm(b[i]);
  return std::sqrt(e / s);
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes;
  int repeats = 5;
  bool json = false, velocity = true, potential = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) json = true;
    else if (std::strcmp(argv[i], "--velocity-only") == 0) potential = false;
    else if (std::strcmp(argv[i], "--potential-only") == 0) velocity = false;
    else if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else if (argv[i][0] >= '0' && argv[i][0] <= '9') sizes.push_back(std::stoul(argv[i]));
    else {
      std::fprintf(stderr, "bench_cauchy_velocity: unknown argument '%s' (use N ..., --repeats K, --velocity-only, --potential-only, --json)\n", argv[i]);
      return 2;
    }
  }
  if (sizes.empty()) sizes = {1000, 3000, 10000, 30000};
  const Contour body = circleSection(kR, 0, 256);
  const SectionFlow flow(&body, spec());
  const Eigen::VectorXd phi = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize()));
  // Four solutions as in the predictor: a rolling-swaying flow and three rigid-mode-like ones.
  std::vector<std::vector<cplx>> f = {flow.solveBoundary(phi, Vec3d(0.1, 0.05, 1.0)), flow.solveBoundary(phi, Vec3d(1, 0, 0)),
                                      flow.solveBoundary(phi, Vec3d(0, 1, 0)), flow.solveBoundary(phi, Vec3d(0, 0, 1))};
  const std::vector<const std::vector<cplx>*> all = {&f[0], &f[1], &f[2], &f[3]};
  const CauchySolver& s = flow.solver();
  if (!json) std::printf("elements %zu; CPU s per call, best of %d\n%8s %12s %12s %12s %10s\n", flow.domain().size(), repeats, "points",
                         "1 solution", "4 solutions", "rel L2 err", "us/pt (4)");
  std::string out = "[";
  for (std::size_t n : velocity ? sizes : std::vector<std::size_t>{}) {
    const auto p = seededPoints(n, 7);
    double t1 = 1e300, t4 = 1e300;
    std::vector<cplx> w1;
    std::vector<std::vector<cplx>> w4;
    for (int r = 0; r < repeats; ++r) {
      double t0 = cpuSeconds();
      w1 = s.velocityAt(f[0], p, 1e-6);
      t1 = std::min(t1, cpuSeconds() - t0);
      t0 = cpuSeconds();
      w4 = s.velocityAt(all, p, 1e-6);
      t4 = std::min(t4, cpuSeconds() - t0);
    }
    // The element sums at up to 3000 of the points (the error estimate; every point above that).
    const std::size_t m = std::min<std::size_t>(n, 3000);
    std::vector<cplx> ref(m), got(m);
    double err = 0;
    for (std::size_t r = 0; r < 4; ++r) {
      for (std::size_t i = 0; i < m; ++i) ref[i] = s.velocityAt(f[r], p[i]), got[i] = w4[r][i];
      err = std::max(err, relL2(got, ref));
    }
    if (!(err <= 1e-6)) {
      std::fprintf(stderr, "bench_cauchy_velocity: velocity error %.3g above the tolerance 1e-6 at %zu points\n", err, n);
      return 1;
    }
    for (std::size_t i = 0; i < m; ++i)
      if (w1[i] != w4[0][i]) {
        std::fprintf(stderr, "bench_cauchy_velocity: one and four solutions differ at point %zu\n", i);
        return 1;
      }
    if (json) {
      char line[200];
      std::snprintf(line, sizeof line, "%s{\"points\":%zu,\"seconds_1\":%.6g,\"seconds_4\":%.6g,\"rel_l2_error\":%.3g}",
                    out.size() > 1 ? "," : "", n, t1, t4, err);
      out += line;
    } else {
      std::printf("%8zu %12.5f %12.5f %12.2e %10.3f\n", n, t1, t4, err, 1e6 * t4 / static_cast<double>(n));
    }
  }
  // The boundary solve through the LU and through the map -A^-1 B (CauchySolver::formKnownMap), and
  // the forming of the map.
  if (!json && velocity) {
    CauchySolver fresh(flow.domain());
    const std::size_t nn = flow.domain().size();
    std::vector<double> pk(nn), sk(nn);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> ud(-1, 1);
    for (std::size_t i = 0; i < nn; ++i) pk[i] = ud(rng), sk[i] = ud(rng);
    double t_lu = 1e300, t_map = 1e300;
    std::vector<cplx> x_lu, x_map;
    for (int k = 0; k < 50; ++k) {
      const double t0 = cpuSeconds();
      x_lu = fresh.solve(pk, sk);
      t_lu = std::min(t_lu, cpuSeconds() - t0);
    }
    const double t0 = cpuSeconds();
    fresh.formKnownMap();
    const double t_form = cpuSeconds() - t0;
    for (int k = 0; k < 50; ++k) {
      const double t1 = cpuSeconds();
      x_map = fresh.solve(pk, sk);
      t_map = std::min(t_map, cpuSeconds() - t1);
    }
    std::printf("boundary solve, %d unknowns: LU %.3f ms, map %.3f ms (%.2fx), forming the map %.1f ms (%.0f LU solves); "
                "map against LU rel L2 %.1e\n",
                fresh.unknowns(), 1e3 * t_lu, 1e3 * t_map, t_lu / t_map, 1e3 * t_form, t_form / t_lu, relL2(x_map, x_lu));
  }
  // The blobs' potential f = phi + i psi at the boundary's nodes (each blob paired with a counter-vortex
  // at the section's centre, Gaussian core 0.004 m), seeded circulations.
  const std::vector<cplx>& nodes = flow.domain().z;
  if (!json && potential)
    std::printf("blob potential at the %zu boundary nodes\n%8s %12s %12s\n", nodes.size(), "blobs", "tol 1e-6 (s)", "rel L2 err");
  out += json ? "],\"potential\":[" : "";
  bool first = true;
  for (std::size_t n : potential ? sizes : std::vector<std::size_t>{}) {
    const auto zb = seededPoints(n, 11);
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> gd(-1e-4, 1e-4);
    std::vector<double> gam(n);
    for (double& v : gam) v = gd(rng);
    std::vector<cplx> fp, fd;
    double t = 1e300;
    for (int r = 0; r < repeats; ++r) {
      const double t0 = cpuSeconds();
      fast::blobPotential(zb, gam, kCore, cplx(0, -0.07), nodes, fp, 1e-6);
      t = std::min(t, cpuSeconds() - t0);
    }
    double err = -1;
    if (n <= 3000) {
      fast::blobPotential(zb, gam, kCore, cplx(0, -0.07), nodes, fd, 0);
      err = relL2(fp, fd);
      if (!(err <= 1e-6)) {
        std::fprintf(stderr, "bench_cauchy_velocity: potential error %.3g above the tolerance 1e-6 at %zu blobs\n", err, n);
        return 1;
      }
    }
    if (json) {
      char line[160];
      std::snprintf(line, sizeof line, "%s{\"blobs\":%zu,\"seconds\":%.6g,\"rel_l2_error\":%.3g}", first ? "" : ",", n, t, err);
      out += line;
    } else {
      std::printf("%8zu %12.5f %12.2e\n", n, t, err);
    }
    first = false;
  }
  if (json) std::printf("{\"velocity\":%s]}\n", out.c_str());
  return 0;
}
