// Links the solver library alone; its dynamic dependencies are checked by check_no_graphics.cmake.
#include "solver/geometry/default_hull.hpp"
#include "solver/geometry/mesh_io.hpp"

int main() {
  auto hull = ssfsrvm::geometry::makeDefaultHull();
  return hull.mesh.triangles.empty() ? 1 : 0;
}
