// Cost of the geometry pipeline per call: hydrostatics and station slicing of the default hull
// and, when ../shared/data is present, of the 116k-triangle DTC mesh. Run:
//   build/release/bench/bench_geometry [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "solver/geometry/default_hull.hpp"
#include "solver/geometry/hydrostatics.hpp"
#include "solver/geometry/mesh_io.hpp"
#include "solver/geometry/slicing.hpp"

using namespace ssfsrvm::geometry;

namespace {

const TriMesh& defaultHull() {
  static const TriMesh mesh = makeDefaultHull().mesh;
  return mesh;
}

const TriMesh* dtcHull() {
  static const TriMesh* mesh = [] {
    const char* env = std::getenv("SSFSRVM_DATA_DIR");
    const std::filesystem::path file =
        std::filesystem::path(env ? env : SSFSRVM_DATA_DIR_DEFAULT) / "hulls/DTC-scaled.stl.gz";
    if (!std::filesystem::exists(file)) return static_cast<TriMesh*>(nullptr);
    return new TriMesh(loadHull(file).mesh);
  }();
  return mesh;
}

void hydrostatics(benchmark::State& state, const TriMesh* mesh, double draft) {
  if (!mesh) { state.SkipWithError("mesh not available"); return; }
  const HydrostaticModel model(*mesh);
  const double x_ref = 0.5 * (mesh->bounds().lo.x() + mesh->bounds().hi.x());
  for (auto _ : state) benchmark::DoNotOptimize(model.at(FloatingPosition{draft, 0.1, 0.01, x_ref}).volume);
  state.counters["triangles"] = static_cast<double>(mesh->triangles.size());
  state.counters["tri_per_s"] =
      benchmark::Counter(static_cast<double>(mesh->triangles.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void slicing(benchmark::State& state, const TriMesh* mesh, double draft) {
  if (!mesh) { state.SkipWithError("mesh not available"); return; }
  const Box3 b = mesh->bounds();
  const auto layout = layStations(static_cast<int>(state.range(0)), b.lo.x(), b.hi.x(), Spacing::Uniform);
  const FloatingPosition pos{draft, 0.1, 0.01, 0.5 * (b.lo.x() + b.hi.x())};
  for (auto _ : state) benchmark::DoNotOptimize(sliceStations(*mesh, pos, layout).size());
}

}  // namespace

BENCHMARK_CAPTURE(hydrostatics, default_hull, &defaultHull(), 0.13);
BENCHMARK_CAPTURE(hydrostatics, dtc, dtcHull(), 0.244);
BENCHMARK_CAPTURE(slicing, default_hull, &defaultHull(), 0.13)->Arg(20)->Arg(80);
BENCHMARK_CAPTURE(slicing, dtc, dtcHull(), 0.244)->Arg(20)->Arg(80);
BENCHMARK_MAIN();
