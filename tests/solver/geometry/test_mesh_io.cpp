// Hull import: formats, gzip, half hulls, units and axes, and the errors for unusable files.
#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>

#include "solver/common/error.hpp"
#include "solver/geometry/hydrostatics.hpp"
#include "solver/geometry/mesh_io.hpp"
#include "solver/geometry/shapes.hpp"

using namespace ssfsrvm::geometry;
namespace fs = std::filesystem;

namespace {

class MeshIo : public ::testing::Test {
protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("ssfsrvm_mesh_io_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path file(const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  fs::path dir;
};

std::string asciiStl(const TriMesh& m) {
  std::string s = "solid test\n";
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Vec3 v = m.corner(t, k);
      s += "   vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid test\n";
}

std::string obj(const TriMesh& m) {
  std::string s;
  for (const auto& v : m.vertices) s += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  for (const auto& t : m.triangles)
    s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  return s;
}

std::string ply(const TriMesh& m) {
  std::string s = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(m.vertices.size()) +
                  "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                  std::to_string(m.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) s += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  for (const auto& t : m.triangles) s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return s;
}

double volumeAt(const TriMesh& m, double draft) {
  return computeHydrostatics(m, FloatingPosition{draft, 0, 0, 0.5 * (m.bounds().lo.x() + m.bounds().hi.x())}).volume;
}

void expectError(const fs::path& p, const std::string& fragment, const ImportOptions& o = {}) {
  try {
    loadHull(p, o);
    ADD_FAILURE() << "no error for " << p;
  } catch (const ssfsrvm::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(p.filename().string()), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

}  // namespace

TEST_F(MeshIo, AsciiStlObjAndPlyGiveTheSameHull) {
  const TriMesh box = boxHull(2.0, 0.5, 0.4, 4, 4);
  for (const auto& p : {file("box.stl", asciiStl(box)), file("box.obj", obj(box)), file("box.ply", ply(box))}) {
    const LoadedHull h = loadHull(p);
    EXPECT_EQ(h.report.boundary_edges, 0u) << p;
    EXPECT_FALSE(h.report.mirrored) << p;
    EXPECT_NEAR(volumeAt(h.mesh, 0.2), 2.0 * 0.5 * 0.2, 1e-5) << p;
  }
}

TEST_F(MeshIo, BinaryStlCompressedWithGzip) {
  const TriMesh hull = wigleyHull(4.0, 0.4, 0.25, 0.4, 41, 15);
  const fs::path bin = dir / "w.stl";
  writeBinaryStl(hull, bin);
  const fs::path gz = dir / "w.stl.gz";
  {
    std::ifstream in(bin, std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    gzFile f = gzopen(gz.string().c_str(), "wb");
    ASSERT_NE(f, nullptr);
    ASSERT_EQ(gzwrite(f, data.data(), static_cast<unsigned>(data.size())), static_cast<int>(data.size()));
    gzclose(f);
  }
  const LoadedHull a = loadHull(bin), b = loadHull(gz);
  EXPECT_EQ(a.mesh.triangles.size(), hull.triangles.size());
  EXPECT_EQ(b.mesh.triangles.size(), hull.triangles.size());
  EXPECT_NEAR(volumeAt(b.mesh, 0.25), volumeAt(hull, 0.25), 1e-6 * volumeAt(hull, 0.25));
}

TEST_F(MeshIo, HalfHullIsMirrored) {
  TriMesh box = boxHull(2.0, 0.5, 0.4, 4, 4);
  for (auto& v : box.vertices) v.y() = std::max(v.y(), 0.0);  // fold the port half onto the centre plane
  std::erase_if(box.triangles, [&](const Triangle& t) {
    return box.vertices[t[0]].y() == 0 && box.vertices[t[1]].y() == 0 && box.vertices[t[2]].y() == 0;
  });
  const LoadedHull h = loadHull(file("half.stl", asciiStl(box)));
  EXPECT_TRUE(h.report.mirrored);
  EXPECT_EQ(h.report.boundary_edges, 0u);
  EXPECT_NEAR(volumeAt(h.mesh, 0.2), 2.0 * 0.5 * 0.2, 1e-5);
  ImportOptions no;
  no.mirror = Mirror::Never;
  EXPECT_GT(loadHull(file("half2.stl", asciiStl(box)), no).report.boundary_edges, 0u);
}

TEST_F(MeshIo, UnitsAndAxesBringTheMeshIntoTheHullFrame) {
  // A box 2000 x 500 x 400 mm lying with its length along +y and its height along -x.
  TriMesh box = boxHull(2000, 500, 400, 4, 4);
  for (auto& v : box.vertices) v = Vec3(-v.z(), v.x(), v.y());
  ImportOptions o;
  o.scale = unitScale("mm");
  o.forward = "+y";
  o.up = "-x";
  const LoadedHull h = loadHull(file("mm.obj", obj(box)), o);
  const Box3 b = h.mesh.bounds();
  EXPECT_NEAR(b.size().x(), 2.0, 1e-9);
  EXPECT_NEAR(b.size().y(), 0.5, 1e-9);
  EXPECT_NEAR(b.size().z(), 0.4, 1e-9);
  EXPECT_NEAR(volumeAt(h.mesh, 0.1), 0.1, 1e-7);
  EXPECT_THROW(unitScale("furlong"), ssfsrvm::InputError);
  o.up = "+y";
  EXPECT_THROW(loadHull(dir / "mm.obj", o), ssfsrvm::InputError);
  o.up = "up";
  EXPECT_THROW(loadHull(dir / "mm.obj", o), ssfsrvm::InputError);
}

TEST_F(MeshIo, UnusableFilesAreRejectedWithTheirName) {
  expectError(dir / "missing.stl", "no such file");
  expectError(file("empty.stl", ""), "empty");
  expectError(file("garbage.stl", "this is not a mesh at all\n"), "");
  expectError(file("nofacets.stl", "solid x\nendsolid x\n"), "");
  expectError(file("nan.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex nan 0 0\n"
                              "   vertex 0 1 0\n  endloop\n endfacet\nendsolid x\n"),
              "");
}
