// libFuzzer target: the mesh loading path. The first byte picks the format assimp is told to
// expect, the rest is the file. A mesh that loads is imported (mirroring, welding, orientation),
// checked, and put through hydrostatics and slicing at mid-height, as the commands would.
#include <cstddef>
#include <cstdint>
#include <string>

#include "solver/common/error.hpp"
#include "solver/geometry/hydrostatics.hpp"
#include "solver/geometry/mesh_io.hpp"
#include "solver/geometry/slicing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ssfsrvm;
  using namespace ssfsrvm::geometry;
  if (size < 1) return 0;
  static const char* const formats[] = {"stl", "obj", "ply", "off"};
  const std::string format = formats[data[0] % 4];
  const std::string body(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    LoadedHull hull = importMesh(readMesh(body, format, "fuzz." + format), {});
    const Box3 box = hull.mesh.bounds();
    FloatingPosition pos;
    pos.draft = 0.5 * (box.lo.z() + box.hi.z());
    pos.x_ref = 0.5 * (box.lo.x() + box.hi.x());
    pos.heel = 0.1;
    const HydrostaticModel model(hull.mesh);
    (void)model.at(pos);
    for (const auto& loop : sliceMesh(toEarth(hull.mesh, pos), pos.x_ref)) (void)wettedChains(loop, 0.0);
  } catch (const InputError&) {
  }
  return 0;
}
