#pragma once
// Hull import: any mesh format assimp reads (STL ascii/binary, OBJ, PLY, ...), optionally
// gzip-compressed (file.stl.gz), brought into the hull frame (solver/common/conventions.hpp).
#include <filesystem>
#include <string>

#include "solver/geometry/mesh.hpp"
#include "solver/geometry/mesh_check.hpp"

namespace ssfsrvm::geometry {

enum class Mirror { Auto, Always, Never };

struct ImportOptions {
  double scale = 1.0;          // metres per mesh unit (0.001 for a mesh in millimetres)
  std::string forward = "+x";  // mesh axis that points to the bow: one of +x -x +y -y +z -z
  std::string up = "+z";       // mesh axis that points up
  Vec3 offset = Vec3::Zero();  // added after scaling and axis mapping (e.g. to put the baseline at z = 0)
  Mirror mirror = Mirror::Auto;  // Auto: mirror when every vertex lies on one side of the centre plane
};

// Parses a unit name (m, cm, mm, ft, in) into metres per unit; throws InputError for others.
double unitScale(const std::string& unit);

struct LoadedHull {
  TriMesh mesh;       // hull frame, metres, outward normals
  MeshReport report;  // counts and warnings (open deck, non-manifold edges, ...)
};

// Loads, transforms, mirrors, welds and orients a hull mesh. Throws InputError naming the file
// for an unreadable or empty file, a mesh with no triangles, non-finite coordinates, or bad options.
LoadedHull loadHull(const std::filesystem::path& file, const ImportOptions& options = {});

// Parses mesh data already in memory; `format` is the file extension assimp should assume
// ("stl", "obj", "ply", ...), `name` names the source in errors.
TriMesh readMesh(const std::string& data, const std::string& format, const std::string& name);

// Applies scale, axis mapping, offset and (auto) mirroring to a mesh already in memory.
LoadedHull importMesh(TriMesh mesh, const ImportOptions& options);

// Reads a file into memory, inflating it if it is gzip-compressed.
std::string readMaybeGzip(const std::filesystem::path& file);

// Writes a binary STL (used to export generated hulls).
void writeBinaryStl(const TriMesh& mesh, const std::filesystem::path& file);

}  // namespace ssfsrvm::geometry
