#include "engine/map/mesh_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace engine {
namespace {

namespace fs = std::filesystem;

// A fresh temporary folder per test.
fs::path tempDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("rlpr_mesh_io_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Two walls: a plain one along x and a landmark-coloured one along y, 1 m apart (no contact).
Map twoWalls() {
  Map m;
  m.name = "two";
  m.walls.push_back({Vec2(0.0, 0.0), Vec2(4.0, 0.0), 0});
  m.walls.push_back({Vec2(6.0, 1.0), Vec2(6.0, 3.0), 3});
  return m;
}

double totalLength(const std::vector<Wall>& walls, int color) {
  double s = 0.0;
  for (const Wall& w : walls)
    if (w.color == color) s += (w.b - w.a).norm();
  return s;
}

void bounds(const std::vector<Wall>& walls, int color, Vec2& lo, Vec2& hi) {
  lo = Vec2::Constant(1e9);
  hi = Vec2::Constant(-1e9);
  for (const Wall& w : walls) {
    if (w.color != color) continue;
    lo = lo.cwiseMin(w.a).cwiseMin(w.b);
    hi = hi.cwiseMax(w.a).cwiseMax(w.b);
  }
}

TEST(MeshIo, FormatFromPath) {
  EXPECT_EQ(meshFormatFromPath("a/b.gltf"), MeshFormat::kGltf2);
  EXPECT_EQ(meshFormatFromPath("B.GLB"), MeshFormat::kGlb2);
  EXPECT_EQ(meshFormatFromPath("x.obj"), MeshFormat::kObj);
  EXPECT_FALSE(meshFormatFromPath("x.stl").has_value());
  EXPECT_STREQ(meshFormatId(MeshFormat::kGlb2), "glb2");
}

TEST(MeshIo, ExtrusionIsClosedBoxes) {
  Map m = twoWalls();
  std::vector<MeshTriangle> tris = extrudeWalls(m);
  ASSERT_EQ(tris.size(), 24u);
  // Every box: 12 triangles, heights 0 and 2.5, outward normals sum to zero (closed surface).
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
  double zmin = 1e9, zmax = -1e9;
  for (size_t i = 0; i < 12; ++i) {
    const MeshTriangle& t = tris[i];
    area += (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]);
    for (const auto& v : t.v) {
      zmin = std::min(zmin, v.z());
      zmax = std::max(zmax, v.z());
    }
  }
  EXPECT_NEAR(area.norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(zmin, 0.0);
  EXPECT_DOUBLE_EQ(zmax, 2.5);
  // The first box: 4.1 m long (ends extended by half the thickness), 0.1 m thick.
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (size_t i = 0; i < 12; ++i)
    for (const auto& v : tris[i].v) {
      xmin = std::min(xmin, v.x());
      xmax = std::max(xmax, v.x());
      ymin = std::min(ymin, v.y());
      ymax = std::max(ymax, v.y());
    }
  EXPECT_NEAR(xmin, -0.05, 1e-12);
  EXPECT_NEAR(xmax, 4.05, 1e-12);
  EXPECT_NEAR(ymin, -0.05, 1e-12);
  EXPECT_NEAR(ymax, 0.05, 1e-12);
  EXPECT_EQ(tris[12].color, 3);
}

TEST(MeshIo, SliceOfExtrusionGivesBoxOutlines) {
  Map m = twoWalls();
  std::vector<MeshTriangle> tris = extrudeWalls(m);
  std::vector<Wall> walls = sliceTriangles(tris, 1.0);
  // Each box outline is a rectangle: 4 walls after simplification.
  EXPECT_EQ(walls.size(), 8u);
  EXPECT_NEAR(totalLength(walls, 0), 2 * (4.1 + 0.1), 1e-6);
  EXPECT_NEAR(totalLength(walls, 3), 2 * (2.1 + 0.1), 1e-6);
  Vec2 lo, hi;
  bounds(walls, 3, lo, hi);
  EXPECT_NEAR(lo.x(), 5.95, 1e-6);
  EXPECT_NEAR(hi.x(), 6.05, 1e-6);
  EXPECT_NEAR(lo.y(), 0.95, 1e-6);
  EXPECT_NEAR(hi.y(), 3.05, 1e-6);
  // Above the walls nothing is cut.
  EXPECT_TRUE(sliceTriangles(tris, 3.0).empty());
}

TEST(MeshIo, SliceSimplifiesCollinearPieces) {
  // A wall split into triangles along its length: a fan of thin strips in one plane, the cut
  // must come out as one straight wall.
  std::vector<MeshTriangle> tris;
  for (int i = 0; i < 10; ++i) {
    double x0 = i * 0.5, x1 = (i + 1) * 0.5;
    Eigen::Vector3d a(x0, 0, 0), b(x1, 0, 0), c(x1, 0, 2), d(x0, 0, 2);
    tris.push_back({{a, b, c}, 0});
    tris.push_back({{a, c, d}, 0});
  }
  std::vector<Wall> walls = sliceTriangles(tris, 1.0);
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_NEAR((walls[0].b - walls[0].a).norm(), 5.0, 1e-9);
}

TEST(MeshIo, SliceThroughVertexDoesNotDuplicate) {
  // The plane passes exactly through the shared edge of two triangles of a vertical quad.
  Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(2, 0, 1), d(0, 0, 1);
  std::vector<MeshTriangle> tris = {{{a, b, c}, 0}, {{a, c, d}, 0}};
  std::vector<Wall> walls = sliceTriangles(tris, 0.5);
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_NEAR((walls[0].b - walls[0].a).norm(), 2.0, 1e-9);
}

// Found by fuzz/fuzz_mesh_slice: a NaN vertex reached an undefined float-to-integer cast in the
// point welder; huge finite coordinates overflowed the same cast.
TEST(MeshIo, SliceSkipsNonFiniteAndHugeVertices) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double huge = std::numeric_limits<double>::max();
  Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(2, 0, 1), d(0, 0, 1);
  std::vector<MeshTriangle> tris = {
      {{Eigen::Vector3d(nan, 0, -1), Eigen::Vector3d(1, 0, -1), Eigen::Vector3d(1, 0, 1)}, 0},
      {{Eigen::Vector3d(-huge, 0, -1), Eigen::Vector3d(huge, 0, -1), Eigen::Vector3d(huge, 5, 1)},
       0},
      {{Eigen::Vector3d(0, 1e300, -1), Eigen::Vector3d(0, -1e300, -1), Eigen::Vector3d(0, 0, 1)},
       0},
      {{a, b, c}, 1},
      {{a, c, d}, 1}};
  std::vector<Wall> walls = sliceTriangles(tris, 0.5);
  for (const Wall& w : walls) EXPECT_TRUE(w.a.allFinite() && w.b.allFinite());
  const auto coloured = std::count_if(walls.begin(), walls.end(), [](const Wall& w) {
    return w.color == 1 && std::abs((w.b - w.a).norm() - 2.0) < 1e-9;
  });
  EXPECT_EQ(coloured, 1);
}

class MeshRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(MeshRoundTrip, ExportThenSliceImport) {
  fs::path dir = tempDir(std::string("rt_") + GetParam());
  std::string path = (dir / (std::string("plan.") + GetParam())).string();
  std::string error;
  auto format = meshFormatFromPath(path);
  ASSERT_TRUE(format.has_value());
  ASSERT_TRUE(exportMesh(twoWalls(), path, *format, {}, error)) << error;
  ASSERT_GT(fs::file_size(path), 0u);
  MeshImportOptions opt;
  opt.sliceHeight = 1.2;
  auto map = importMeshSlice(path, opt, error);
  ASSERT_TRUE(map.has_value()) << error;
  EXPECT_EQ(map->name, "plan");
  EXPECT_TRUE(map->goals.empty());
  EXPECT_EQ(map->walls.size(), 8u);
  // Landmark colour 3 survives as the material name; outlines keep their size (float precision).
  EXPECT_NEAR(totalLength(map->walls, 3), 4.4, 1e-4);
  EXPECT_NEAR(totalLength(map->walls, 0), 8.4, 1e-4);
  Vec2 lo, hi;
  bounds(map->walls, 0, lo, hi);
  EXPECT_NEAR(lo.x(), -0.05, 1e-5);
  EXPECT_NEAR(hi.y(), 0.05, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshRoundTrip, ::testing::Values("glb", "gltf", "obj"));

TEST(MeshIo, ObjWritesMaterialsWithPaletteColours) {
  fs::path dir = tempDir("mtl");
  std::string path = (dir / "plan.obj").string();
  std::string error;
  ASSERT_TRUE(exportMesh(twoWalls(), path, MeshFormat::kObj, {}, error)) << error;
  std::ifstream in(dir / "plan.mtl");
  ASSERT_TRUE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  std::string mtl = ss.str();
  EXPECT_NE(mtl.find("landmark_3"), std::string::npos);
  EXPECT_NE(mtl.find("plain_wall"), std::string::npos);
  // Palette colour 3 is (255, 225, 25): the Kd line after "newmtl landmark_3".
  size_t at = mtl.find("Kd ", mtl.find("newmtl landmark_3"));
  ASSERT_NE(at, std::string::npos) << mtl;
  std::istringstream kd(mtl.substr(at + 3));
  double r = 0, g = 0, b = 0;
  kd >> r >> g >> b;
  EXPECT_NEAR(r, 1.0, 1e-6);
  EXPECT_NEAR(g, 225.0 / 255.0, 1e-6);
  EXPECT_NEAR(b, 25.0 / 255.0, 1e-6);
}

TEST(MeshIo, ExportErrorsNameTheFile) {
  std::string error;
  Map empty;
  EXPECT_FALSE(exportMesh(empty, "/tmp/x.glb", MeshFormat::kGlb2, {}, error));
  EXPECT_EQ(error, "/tmp/x.glb: the map has no walls to export");
  EXPECT_FALSE(exportMesh(twoWalls(), "/nonexistent-dir/x.glb", MeshFormat::kGlb2, {}, error));
  EXPECT_EQ(error.rfind("/nonexistent-dir/x.glb: ", 0), 0u) << error;
}

TEST(MeshIo, ImportErrorsNameTheFile) {
  std::string error;
  EXPECT_FALSE(importMeshSlice("/nonexistent/plan.glb", {}, error).has_value());
  EXPECT_EQ(error.rfind("/nonexistent/plan.glb: cannot read mesh", 0), 0u) << error;
  fs::path dir = tempDir("high");
  std::string path = (dir / "plan.glb").string();
  ASSERT_TRUE(exportMesh(twoWalls(), path, MeshFormat::kGlb2, {}, error)) << error;
  MeshImportOptions opt;
  opt.sliceHeight = 5.0;
  EXPECT_FALSE(importMeshSlice(path, opt, error).has_value());
  EXPECT_NE(error.find("cuts no wall"), std::string::npos) << error;
}

TEST(MeshIo, ImportRefusesOverflowingVertices) {
  // 1e39 does not fit a float: assimp reads it as infinity, which the import refuses.
  fs::path dir = tempDir("overflow");
  const std::string path = (dir / "plan.obj").string();
  std::ofstream(path) << "v 0 0 0\nv 1e39 0 0\nv 1 1 0\nf 1 2 3\n";
  std::string error;
  EXPECT_FALSE(importMeshSlice(path, {}, error).has_value());
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
}

}  // namespace
}  // namespace engine
