// libFuzzer target: our part of the mesh import, the slice of triangles into walls
// (engine::sliceTriangles); assimp's own parsers are not ours to fuzz, importMeshSlice caps what
// it hands them (kMaxMeshFileBytes, kMaxMeshVertices). Input: byte 0 selects the coordinates
// (bit 0: small integers / 4 m, many shared vertices; else raw doubles, NaN and infinities
// included), byte 1 the slice height, byte 2 the weld and simplify tolerances; then per
// triangle 9 coordinates and a colour byte. Properties: never a crash; every wall is finite,
// of positive length, with a colour of some input triangle.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <set>
#include <vector>

#include "engine/map/mesh_io.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3) return 0;
  const bool small = data[0] & 1;
  const double height = (static_cast<int>(data[1]) - 128) / 16.0;
  engine::MeshImportOptions options;
  options.weldTolerance = (data[2] & 0x0f) * 0.01;
  options.simplifyTolerance = (data[2] >> 4) * 0.02;
  const size_t coordBytes = small ? 1 : 8;
  const size_t triBytes = 9 * coordBytes + 1;
  std::vector<engine::MeshTriangle> tris;
  std::set<int> colors;
  for (size_t p = 3; p + triBytes <= size && tris.size() < 4096; p += triBytes) {
    engine::MeshTriangle t;
    double c[9];
    for (int k = 0; k < 9; ++k) {
      if (small) {
        c[k] = static_cast<int8_t>(data[p + k]) / 4.0;
      } else {
        uint64_t bits = 0;
        std::memcpy(&bits, data + p + 8 * k, 8);
        c[k] = std::bit_cast<double>(bits);
      }
    }
    for (int v = 0; v < 3; ++v) t.v[v] = Eigen::Vector3d(c[3 * v], c[3 * v + 1], c[3 * v + 2]);
    t.color = data[p + triBytes - 1] % 8;
    colors.insert(t.color);
    tris.push_back(t);
  }
  for (const engine::Wall& w : engine::sliceTriangles(tris, height, options)) {
    fuzz::require(w.a.allFinite() && w.b.allFinite(), "sliced walls are finite");
    fuzz::require((w.a - w.b).norm() > 0.0, "sliced walls have a length");
    fuzz::require(colors.count(w.color) == 1, "a wall's colour is a triangle's");
  }
  return 0;
}
