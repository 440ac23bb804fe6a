#include "engine/map/mesh_io.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <unordered_map>

namespace engine {

using Vec3 = Eigen::Vector3d;

std::optional<MeshFormat> meshFormatFromPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".gltf") return MeshFormat::kGltf2;
  if (ext == ".glb") return MeshFormat::kGlb2;
  if (ext == ".obj") return MeshFormat::kObj;
  return std::nullopt;
}

const char* meshFormatId(MeshFormat format) {
  switch (format) {
    case MeshFormat::kGltf2: return "gltf2";
    case MeshFormat::kGlb2: return "glb2";
    case MeshFormat::kObj: return "obj";
  }
  return "obj";
}

std::vector<MeshTriangle> extrudeWalls(const Map& map, const MeshExportOptions& options) {
  std::vector<MeshTriangle> out;
  out.reserve(map.walls.size() * 12);
  const double h = options.wallHeight, half = 0.5 * options.wallThickness;
  for (const Wall& w : map.walls) {
    Vec2 d = w.b - w.a;
    double len = d.norm();
    if (!(len > 0.0)) continue;
    d /= len;
    Vec2 n(-d.y(), d.x());
    Vec2 a = options.extendEnds ? Vec2(w.a - half * d) : w.a;
    Vec2 b = options.extendEnds ? Vec2(w.b + half * d) : w.b;
    // Floor corners counter-clockwise seen from above, then the same at the top.
    const Vec2 c[4] = {a - half * n, b - half * n, b + half * n, a + half * n};
    Vec3 lo[4], hi[4];
    for (int i = 0; i < 4; ++i) {
      lo[i] = Vec3(c[i].x(), c[i].y(), 0.0);
      hi[i] = Vec3(c[i].x(), c[i].y(), h);
    }
    auto quad = [&](const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
      out.push_back({{p0, p1, p2}, w.color});
      out.push_back({{p0, p2, p3}, w.color});
    };
    quad(lo[0], lo[3], lo[2], lo[1]);  // bottom, facing down
    quad(hi[0], hi[1], hi[2], hi[3]);  // top, facing up
    for (int i = 0; i < 4; ++i) {
      int j = (i + 1) % 4;
      quad(lo[i], lo[j], hi[j], hi[i]);  // sides, facing out
    }
  }
  return out;
}

namespace {

// Map (x, y, height) to the exported Y-up frame (x, height, -y).
aiVector3D toYUp(const Vec3& p) {
  return aiVector3D(static_cast<float>(p.x()), static_cast<float>(p.z()),
                    static_cast<float>(-p.y()));
}

// An aiMaterial named `name` with an RGB colour as diffuse and base colour.
aiMaterial* makeMaterial(const std::string& name, const Rgb& rgb) {
  auto* m = new aiMaterial();
  aiString n(name);
  m->AddProperty(&n, AI_MATKEY_NAME);
  aiColor4D c(static_cast<float>(rgb[0]) / 255.0f, static_cast<float>(rgb[1]) / 255.0f,
              static_cast<float>(rgb[2]) / 255.0f, 1.0f);
  m->AddProperty(&c, 1, AI_MATKEY_COLOR_DIFFUSE);
  m->AddProperty(&c, 1, AI_MATKEY_BASE_COLOR);
  return m;
}

// One mesh of flat-shaded triangles (three vertices of their own each).
aiMesh* makeMesh(const std::vector<const MeshTriangle*>& tris, unsigned material) {
  auto* mesh = new aiMesh();
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mMaterialIndex = material;
  mesh->mNumVertices = static_cast<unsigned>(tris.size() * 3);
  mesh->mVertices = new aiVector3D[mesh->mNumVertices];
  mesh->mNormals = new aiVector3D[mesh->mNumVertices];
  mesh->mNumFaces = static_cast<unsigned>(tris.size());
  mesh->mFaces = new aiFace[mesh->mNumFaces];
  for (size_t t = 0; t < tris.size(); ++t) {
    const MeshTriangle& tri = *tris[t];
    Vec3 nrm = (tri.v[1] - tri.v[0]).cross(tri.v[2] - tri.v[0]).normalized();
    aiFace& f = mesh->mFaces[t];
    f.mNumIndices = 3;
    f.mIndices = new unsigned[3];
    for (unsigned k = 0; k < 3; ++k) {
      unsigned idx = static_cast<unsigned>(t * 3) + k;
      mesh->mVertices[idx] = toYUp(tri.v[k]);
      aiVector3D nv = toYUp(nrm);
      mesh->mNormals[idx] = nv;
      f.mIndices[k] = idx;
    }
  }
  return mesh;
}

// Counts the faces of a mesh file as assimp reads it back.
long countFaces(const std::string& path, std::string& error) {
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(path, aiProcess_Triangulate);
  if (!s) {
    error = path + ": cannot read back the exported file: " + importer.GetErrorString();
    return -1;
  }
  long faces = 0;
  for (unsigned i = 0; i < s->mNumMeshes; ++i) faces += s->mMeshes[i]->mNumFaces;
  return faces;
}

}  // namespace

bool exportMesh(const Map& map, const std::string& path, MeshFormat format,
                const MeshExportOptions& options, std::string& error) {
  std::vector<MeshTriangle> tris = extrudeWalls(map, options);
  if (tris.empty()) {
    error = path + ": the map has no walls to export";
    return false;
  }
  // Group by colour: one mesh and one material per colour used, in colour order.
  std::map<int, std::vector<const MeshTriangle*>> byColor;
  for (const MeshTriangle& t : tris) byColor[t.color].push_back(&t);
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode(map.name.empty() ? "floor_plan" : map.name);
  const unsigned groups = static_cast<unsigned>(byColor.size());
  scene->mNumMaterials = groups;
  scene->mMaterials = new aiMaterial*[groups];
  scene->mNumMeshes = groups;
  scene->mMeshes = new aiMesh*[groups];
  scene->mRootNode->mNumMeshes = groups;
  scene->mRootNode->mMeshes = new unsigned[groups];
  unsigned i = 0;
  for (const auto& [color, list] : byColor) {
    bool landmark = color >= 1 && color <= static_cast<int>(map.palette.size());
    Rgb rgb = landmark ? map.palette[static_cast<size_t>(color - 1)] : Rgb{74, 74, 74};
    std::string name = landmark ? "landmark_" + std::to_string(color) : "plain_wall";
    scene->mMaterials[i] = makeMaterial(name, rgb);
    scene->mMeshes[i] = makeMesh(list, i);
    scene->mMeshes[i]->mName = aiString(name);
    scene->mRootNode->mMeshes[i] = i;
    ++i;
  }

  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), meshFormatId(format), path) != aiReturn_SUCCESS) {
    error = path + ": export as " + meshFormatId(format) + " failed: " + exporter.GetErrorString();
    return false;
  }
  std::error_code ec;
  auto size = std::filesystem::file_size(path, ec);
  if (ec || size == 0) {
    error = path + ": the exporter reported success but wrote no file";
    return false;
  }
  // assimp 5.2's OBJ exporter can report success and write no faces: read it back and count them.
  if (format == MeshFormat::kObj) {
    long faces = countFaces(path, error);
    if (faces < 0) return false;
    if (faces != static_cast<long>(tris.size())) {
      error = path + ": wrote " + std::to_string(faces) + " faces instead of " +
              std::to_string(tris.size());
      return false;
    }
  }
  return true;
}

namespace {

// Welds nearby points into node ids with a hash grid of cell size `tol`.
class PointWelder {
 public:
  explicit PointWelder(double tol) : tol_(tol) {}
  int id(const Vec2& p) {
    int64_t cx = cell(p.x()), cy = cell(p.y());
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy) {
        auto it = grid_.find(key(cx + dx, cy + dy));
        if (it == grid_.end()) continue;
        for (int n : it->second)
          if ((points_[static_cast<size_t>(n)] - p).norm() <= tol_) return n;
      }
    int n = static_cast<int>(points_.size());
    points_.push_back(p);
    grid_[key(cx, cy)].push_back(n);
    return n;
  }
  const Vec2& point(int n) const { return points_[static_cast<size_t>(n)]; }
  size_t size() const { return points_.size(); }

 private:
  // Clamped: huge finite coordinates share the outermost cells instead of overflowing the cast.
  int64_t cell(double v) const {
    constexpr double kLimit = 4.0e18;
    return static_cast<int64_t>(std::clamp(std::floor(v / tol_), -kLimit, kLimit));
  }
  static uint64_t key(int64_t x, int64_t y) {
    return (static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull) ^ static_cast<uint64_t>(y);
  }
  double tol_;
  std::vector<Vec2> points_;
  std::unordered_map<uint64_t, std::vector<int>> grid_;
};

// Douglas-Peucker on pts[first..last] (inclusive), appending kept interior indices to keep.
void simplify(const std::vector<Vec2>& pts, size_t first, size_t last, double tol,
              std::vector<size_t>& keep) {
  if (last <= first + 1) return;
  double best = -1.0;
  size_t at = first;
  for (size_t i = first + 1; i < last; ++i) {
    double d = distancePointSegment(pts[i], pts[first], pts[last]);
    if (d > best) {
      best = d;
      at = i;
    }
  }
  if (best <= tol) return;
  simplify(pts, first, at, tol, keep);
  keep.push_back(at);
  simplify(pts, at, last, tol, keep);
}

// Simplifies one chain of points (closed: the first point repeats at the end) into walls.
void chainToWalls(const std::vector<Vec2>& pts, int color, const MeshImportOptions& o,
                  std::vector<Wall>& out) {
  if (pts.size() < 2) return;
  std::vector<size_t> keep{0};
  bool closed = pts.size() > 3 && (pts.front() - pts.back()).norm() <= o.weldTolerance;
  if (closed) {
    // Split a loop at the point farthest from its start so both halves are open chains.
    size_t far = 0;
    double best = -1.0;
    for (size_t i = 1; i + 1 < pts.size(); ++i) {
      double d = (pts[i] - pts[0]).norm();
      if (d > best) {
        best = d;
        far = i;
      }
    }
    simplify(pts, 0, far, o.simplifyTolerance, keep);
    keep.push_back(far);
    simplify(pts, far, pts.size() - 1, o.simplifyTolerance, keep);
  } else {
    simplify(pts, 0, pts.size() - 1, o.simplifyTolerance, keep);
  }
  keep.push_back(pts.size() - 1);
  for (size_t i = 0; i + 1 < keep.size(); ++i) {
    const Vec2& a = pts[keep[i]];
    const Vec2& b = pts[keep[i + 1]];
    if ((b - a).norm() >= o.minWallLength) out.push_back({a, b, color});
  }
}

}  // namespace

namespace {

// A cut segment between two welded points, with its wall's colour.
struct SliceEdge {
  int a, b, color;
};

// Cut each triangle: a vertex counts as above when z >= height (half-open, so a vertex on the
// plane never yields two cuts), giving one segment per triangle that straddles the plane; each
// segment once per colour.
std::vector<SliceEdge> cutEdges(std::span<const MeshTriangle> triangles, double height,
                                PointWelder& welder) {
  std::vector<SliceEdge> edges;
  std::map<std::tuple<int, int, int>, bool> seen;
  for (const MeshTriangle& t : triangles) {
    // A triangle with a non-finite vertex has no meaningful cut.
    if (!t.v[0].allFinite() || !t.v[1].allFinite() || !t.v[2].allFinite()) continue;
    bool up[3];
    for (int k = 0; k < 3; ++k) up[k] = t.v[static_cast<size_t>(k)].z() >= height;
    if (up[0] == up[1] && up[1] == up[2]) continue;
    Vec2 cut[2];
    int n = 0;
    for (int k = 0; k < 3 && n < 2; ++k) {
      const Vec3& p = t.v[static_cast<size_t>(k)];
      const Vec3& q = t.v[static_cast<size_t>((k + 1) % 3)];
      if (up[k] == up[(k + 1) % 3]) continue;
      double s = (height - p.z()) / (q.z() - p.z());
      Vec3 x = p + s * (q - p);
      cut[n++] = Vec2(x.x(), x.y());
    }
    // Cuts of finite vertices can still overflow (coordinates near the largest double).
    if (n < 2 || !cut[0].allFinite() || !cut[1].allFinite()) continue;
    int a = welder.id(cut[0]), b = welder.id(cut[1]);
    if (a == b) continue;
    auto key = std::make_tuple(std::min(a, b), std::max(a, b), t.color);
    if (seen.emplace(key, true).second) edges.push_back({a, b, t.color});
  }
  return edges;
}

// Joins the edges `ids` (all of colour `color`) into chains, as walls appended to `out`;
// junctions (degree != 2) end chains.
void joinEdges(const std::vector<SliceEdge>& edges, const std::vector<size_t>& ids, int color,
               const PointWelder& welder, const MeshImportOptions& options,
               std::vector<Wall>& out) {
  std::unordered_map<int, std::vector<size_t>> adj;
  for (size_t e : ids) {
    adj[edges[e].a].push_back(e);
    adj[edges[e].b].push_back(e);
  }
  std::vector<bool> used(edges.size(), false);
  auto walk = [&](int start, size_t firstEdge) {
    std::vector<Vec2> pts{welder.point(start)};
    int node = start;
    size_t e = firstEdge;
    for (;;) {
      used[e] = true;
      node = edges[e].a == node ? edges[e].b : edges[e].a;
      pts.push_back(welder.point(node));
      const std::vector<size_t>& next = adj[node];
      if (next.size() != 2 || node == start) break;
      e = used[next[0]] ? next[1] : next[0];
      if (used[e]) break;
    }
    chainToWalls(pts, color, options, out);
  };
  // Open chains first (from ends and junctions), then the remaining closed loops.
  for (size_t e : ids) {
    for (int end : {edges[e].a, edges[e].b})
      if (!used[e] && adj[end].size() != 2) walk(end, e);
  }
  for (size_t e : ids)
    if (!used[e]) walk(edges[e].a, e);
}

}  // namespace

std::vector<Wall> sliceTriangles(std::span<const MeshTriangle> triangles, double height,
                                 const MeshImportOptions& options) {
  PointWelder welder(std::max(options.weldTolerance, 1e-12));
  const std::vector<SliceEdge> edges = cutEdges(triangles, height, welder);
  // Edges of the same colour are joined into chains, colour by colour.
  std::vector<Wall> out;
  std::map<int, std::vector<size_t>> byColor;
  for (size_t i = 0; i < edges.size(); ++i) byColor[edges[i].color].push_back(i);
  for (const auto& [color, ids] : byColor) joinEdges(edges, ids, color, welder, options, out);
  return out;
}

namespace {

// The file is readable and no larger than kMaxMeshFileBytes: assimp's parsers are not ours, and
// a floor plan is far below the cap.
bool checkMeshFile(const std::string& path, std::string& error) {
  std::error_code ec;
  const uintmax_t fileBytes = std::filesystem::file_size(path, ec);
  if (ec) {
    error = path + ": cannot read mesh: " + ec.message();
    return false;
  }
  if (fileBytes > kMaxMeshFileBytes) {
    error = path + ": " + std::to_string(fileBytes) + " bytes, more than the " +
            std::to_string(kMaxMeshFileBytes) + " a floor plan may have";
    return false;
  }
  return true;
}

// The landmark colour of a mesh: k for a material named "landmark_<k>" of the default palette,
// else 0.
int meshColor(const aiScene* s, const aiMesh* mesh, int paletteSize) {
  int color = 0;
  if (mesh->mMaterialIndex < s->mNumMaterials) {
    aiString name;
    s->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_NAME, name);
    std::string n = name.C_Str();
    if (n.rfind("landmark_", 0) == 0) {
      int k = std::atoi(n.c_str() + 9);
      if (k >= 1 && k <= paletteSize) color = k;
    }
  }
  return color;
}

// The triangles of mesh `m` in map coordinates (up axis, scale) appended to `tris`, `floor`
// lowered to their lowest vertex; false on a vertex index out of range or a non-finite vertex.
bool meshTriangles(const aiScene* s, unsigned m, const MeshImportOptions& options,
                   const std::string& path, std::vector<MeshTriangle>& tris, double& floor,
                   std::string& error) {
  const aiMesh* mesh = s->mMeshes[m];
  const int color = meshColor(s, mesh, static_cast<int>(defaultPalette().size()));
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& face = mesh->mFaces[f];
    if (face.mNumIndices != 3) continue;
    MeshTriangle t;
    t.color = color;
    bool finite = true;
    for (unsigned k = 0; k < 3; ++k) {
      if (face.mIndices[k] >= mesh->mNumVertices) {
        error = path + ": mesh " + std::to_string(m) + " face " + std::to_string(f) +
                ": vertex index out of range";
        return false;
      }
      const aiVector3D& p = mesh->mVertices[face.mIndices[k]];
      double x = p.x, y = p.y, z = p.z;
      Vec3 v = options.up == UpAxis::kY ? Vec3(x, -z, y) : Vec3(x, y, z);
      t.v[k] = v * options.scale;
      finite = finite && t.v[k].allFinite();
    }
    if (!finite) {
      error = path + ": mesh " + std::to_string(m) + " face " + std::to_string(f) +
              ": a vertex is not a finite number";
      return false;
    }
    for (const Vec3& v : t.v) floor = std::min(floor, v.z());
    tris.push_back(t);
  }
  return true;
}

}  // namespace

std::optional<Map> importMeshSlice(const std::string& path, const MeshImportOptions& options,
                                   std::string& error) {
  if (!checkMeshFile(path, error)) return std::nullopt;
  Assimp::Importer importer;
  const aiScene* s =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                  aiProcess_ValidateDataStructure);
  if (!s || !s->mRootNode) {
    error = path + ": cannot read mesh: " + importer.GetErrorString();
    return std::nullopt;
  }
  uint64_t vertices = 0;
  for (unsigned m = 0; m < s->mNumMeshes; ++m) vertices += s->mMeshes[m]->mNumVertices;
  if (vertices > kMaxMeshVertices) {
    error = path + ": " + std::to_string(vertices) + " vertices, more than the " +
            std::to_string(kMaxMeshVertices) + " a floor plan may have";
    return std::nullopt;
  }
  std::vector<MeshTriangle> tris;
  double floor = std::numeric_limits<double>::infinity();
  for (unsigned m = 0; m < s->mNumMeshes; ++m)
    if (!meshTriangles(s, m, options, path, tris, floor, error)) return std::nullopt;
  if (tris.empty()) {
    error = path + ": the mesh has no triangles";
    return std::nullopt;
  }
  double h = options.relativeToFloor ? floor + options.sliceHeight : options.sliceHeight;
  Map map;
  map.name = std::filesystem::path(path).stem().string();
  map.walls = sliceTriangles(tris, h, options);
  if (map.walls.empty()) {
    error = path + ": the plane at height " + std::to_string(h) + " m cuts no wall";
    return std::nullopt;
  }
  return map;
}

}  // namespace engine
