#include "solver/geometry/mesh_io.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>
#include <unordered_map>

#include "solver/common/error.hpp"

namespace ssfsrvm::geometry {

double unitScale(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  if (unit == "ft") return 0.3048;
  if (unit == "in") return 0.0254;
  throw InputError("--unit", fmt::format("unknown length unit '{}' (use m, cm, mm, ft or in)", unit));
}

namespace {

// Returns the hull-frame unit vector of a mesh axis name, e.g. "+y" -> (0,1,0).
Vec3 axisVector(const std::string& name, const char* option) {
  if (name.size() == 2 && (name[0] == '+' || name[0] == '-')) {
    const double s = name[0] == '+' ? 1.0 : -1.0;
    switch (name[1]) {
      case 'x': case 'X': return {s, 0, 0};
      case 'y': case 'Y': return {0, s, 0};
      case 'z': case 'Z': return {0, 0, s};
      default: break;
    }
  }
  throw InputError(option, fmt::format("'{}' is not an axis (use one of +x -x +y -y +z -z)", name));
}

bool openAlongCentrePlane(const TriMesh& mesh, double seam) {
  for (const auto& [a, b] : openEdges(mesh))
    if (std::abs(mesh.vertices[a].y()) <= seam && std::abs(mesh.vertices[b].y()) <= seam) return true;
  return false;
}

std::string lowerExtension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e.empty() ? e : e.substr(1);
}

}  // namespace

std::string readMaybeGzip(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open the file");
  std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (raw.size() < 2 || static_cast<unsigned char>(raw[0]) != 0x1f || static_cast<unsigned char>(raw[1]) != 0x8b)
    return raw;
  gzFile gz = gzopen(file.string().c_str(), "rb");
  if (!gz) throw InputError(file.string(), "cannot open the gzip stream");
  std::string out;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(gz, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  int err = 0;
  const char* msg = gzerror(gz, &err);
  const std::string reason = (n < 0 && msg) ? msg : "";
  gzclose(gz);
  if (n < 0) throw InputError(file.string(), "corrupt gzip data: " + reason);
  return out;
}

LoadedHull importMesh(TriMesh mesh, const ImportOptions& options) {
  if (!(options.scale > 0) || !std::isfinite(options.scale))
    throw InputError("--scale", fmt::format("the scale must be a positive number, got {}", options.scale));
  const Vec3 fwd = axisVector(options.forward, "--forward");
  const Vec3 up = axisVector(options.up, "--up");
  if (std::abs(fwd.dot(up)) > 0.5)
    throw InputError("--up", fmt::format("the up axis '{}' must differ from the forward axis '{}'", options.up,
                                         options.forward));
  const Vec3 port = up.cross(fwd);  // right-handed: x forward, y port, z up
  Eigen::Matrix3d to_hull;
  to_hull.row(0) = fwd.transpose();
  to_hull.row(1) = port.transpose();
  to_hull.row(2) = up.transpose();
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!mesh.vertices[v].allFinite())
      throw InputError(mesh.name, fmt::format("vertex {} has a non-finite coordinate", v));
    mesh.vertices[v] = options.scale * (to_hull * mesh.vertices[v]) + options.offset;
  }
  // A reflection of the axes (it cannot happen with a right-handed port axis) would flip normals;
  // orientOutward fixes orientation in any case.

  LoadedHull out;
  const MeshReport pre = checkMesh(mesh);  // throws for empty / NaN before anything else
  const double diag = pre.bounds.diagonal();
  const double seam = 1e-6 * diag;
  weldVertices(mesh, 1e-9 * diag);
  const std::size_t degenerate = removeDegenerateTriangles(mesh);
  bool mirror = options.mirror == Mirror::Always;
  if (options.mirror == Mirror::Auto) {
    // A half hull lies on one side of the centre plane and is open along it; a closed body that
    // merely sits at y >= 0 is not mirrored.
    const bool one_side = pre.bounds.lo.y() >= -seam || pre.bounds.hi.y() <= seam;
    mirror = one_side && openAlongCentrePlane(mesh, seam);
  }
  if (mirror) mirrorAboutCentrePlane(mesh, seam);
  const std::size_t flipped = orientOutward(mesh);
  out.report = checkMesh(mesh);
  out.report.mirrored = mirror;
  out.report.flipped_triangles = flipped;
  if (degenerate > 0)
    out.report.warnings.push_back(
        fmt::format("{}: {} degenerate (zero-area) triangles removed", mesh.name, degenerate));
  const double length = out.report.bounds.size().x();
  if (length > 600.0 || length < 0.05)
    out.report.warnings.push_back(fmt::format(
        "{}: the hull is {:.4g} m long; check the length unit (--unit/--scale) and the forward axis", mesh.name,
        length));
  out.mesh = std::move(mesh);
  return out;
}

namespace {

// assimp's PLY reader can loop for ever on a malformed header (found by fuzzing), so the header
// is checked here first, strictly, against the PLY format (Turk, "The PLY polygon file format").
void checkPlyHeader(const std::string& data, const std::string& name) {
  static const char* const types[] = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                                      "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  auto isType = [](const std::string& t) {
    return std::find(std::begin(types), std::end(types), t) != std::end(types);
  };
  std::istringstream in(data);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    const std::string where = fmt::format("{}:{}", name, number);
    if (number == 1) {
      if (line != "ply") throw InputError(where, "a PLY file must start with the line 'ply'");
      continue;
    }
    if (w.empty()) throw InputError(where, "empty line in the PLY header");
    const std::string& key = w[0];
    if (key == "end_header") return;
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        throw InputError(where, "malformed PLY format line: '" + line + "'");
    } else if (key == "element") {
      if (w.size() != 3 || w[2].find_first_not_of("0123456789") != std::string::npos || w[2].size() > 10)
        throw InputError(where, "malformed PLY element line (element NAME COUNT): '" + line + "'");
    } else if (key == "property") {
      const bool scalar = w.size() == 3 && isType(w[1]);
      const bool list = w.size() == 5 && w[1] == "list" && isType(w[2]) && isType(w[3]);
      if (!scalar && !list) throw InputError(where, "malformed PLY property line: '" + line + "'");
    } else {
      throw InputError(where, "unknown PLY header keyword '" + key + "'");
    }
  }
  throw InputError(name, "the PLY header has no end_header line");
}

}  // namespace

TriMesh readMesh(const std::string& data, const std::string& format, const std::string& name) {
  if (data.empty()) throw InputError(name, "the file is empty");
  if (format == "ply" || data.rfind("ply", 0) == 0) checkPlyHeader(data, name);
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                         aiProcess_SortByPType;
  const aiScene* scene = importer.ReadFileFromMemory(data.data(), data.size(), flags, format.c_str());
  if (!scene || !scene->mRootNode)
    throw InputError(name, fmt::format("cannot read it as a mesh ({})", importer.GetErrorString()));

  TriMesh mesh;
  mesh.name = name;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v)
      mesh.vertices.emplace_back(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z);
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      bool valid = true;
      for (unsigned k = 0; k < 3; ++k) valid = valid && face.mIndices[k] < am->mNumVertices;
      if (!valid) throw InputError(name, fmt::format("face {} of mesh {} refers to a missing vertex", f, m));
      mesh.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  if (mesh.triangles.empty()) throw InputError(name, "the file holds no triangles");
  return mesh;
}

LoadedHull loadHull(const std::filesystem::path& file, const ImportOptions& options) {
  if (!std::filesystem::exists(file)) throw InputError(file.string(), "no such file");
  if (std::filesystem::is_directory(file)) throw InputError(file.string(), "is a directory, not a mesh file");
  std::filesystem::path inner = file;
  if (lowerExtension(inner) == "gz") inner = inner.stem();
  TriMesh mesh = readMesh(readMaybeGzip(file), lowerExtension(inner), file.string());
  mesh.name = file.filename().string();
  return importMesh(std::move(mesh), options);
}

void writeBinaryStl(const TriMesh& mesh, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw InputError(file.string(), "cannot write the file");
  char header[80] = {};
  std::snprintf(header, sizeof header, "ssfsrvm %s", mesh.name.c_str());
  out.write(header, 80);
  const auto n = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3 a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    Vec3 nrm = (b - a).cross(c - a);
    if (nrm.norm() > 0) nrm.normalize();
    float f[12];
    for (int k = 0; k < 3; ++k) {
      f[k] = static_cast<float>(nrm[k]);
      f[3 + k] = static_cast<float>(a[k]);
      f[6 + k] = static_cast<float>(b[k]);
      f[9 + k] = static_cast<float>(c[k]);
    }
    out.write(reinterpret_cast<const char*>(f), sizeof f);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
  if (!out) throw InputError(file.string(), "write failed");
}

}  // namespace ssfsrvm::geometry
