// 3D meshes of floor plans through assimp 5.2: export the walls as extruded boxes (glTF 2, GLB,
// OBJ) with the landmark colours as materials, and import wall outlines from a mesh floor plan
// by a horizontal slice through it.
//
// Axes: exported files are Y-up (the glTF convention): map (x, y) at height h becomes (x, h, -y).
// Import reads Y-up by default, Z-up on request.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/map/map.h"

namespace engine {

/// The mesh formats the exporter writes.
enum class MeshFormat {
  kGltf2,  ///< glTF 2 JSON with an external .bin buffer ("gltf2")
  kGlb2,   ///< binary glTF 2, one file ("glb2")
  kObj,    ///< Wavefront OBJ with a .mtl file of materials ("obj")
};

/// Settings of the extrusion (our choices).
struct MeshExportOptions {
  double wallHeight = 2.5;     ///< box height, metres
  double wallThickness = 0.1;  ///< box thickness, metres
  bool extendEnds = true;      ///< lengthen each box by half the thickness at both ends (closed corners)
};

/// Largest mesh file importMeshSlice hands to assimp, bytes (our choice: 256 MiB).
inline constexpr uint64_t kMaxMeshFileBytes = uint64_t{256} << 20;

/// Most vertices an imported mesh may have (our choice: a floor plan needs far fewer).
inline constexpr uint64_t kMaxMeshVertices = uint64_t{4} << 20;

/// Which axis of the imported model points up.
enum class UpAxis { kY, kZ };

/// Settings of the slice import (our choices).
struct MeshImportOptions {
  double sliceHeight = 1.0;         ///< height of the cutting plane above the model's floor, metres
  bool relativeToFloor = true;      ///< true: sliceHeight is above the lowest vertex; false: absolute
  UpAxis up = UpAxis::kY;           ///< up axis of the model
  double scale = 1.0;               ///< model units to metres
  double weldTolerance = 1e-4;      ///< cut points closer than this are joined, metres
  double simplifyTolerance = 0.01;  ///< Douglas-Peucker tolerance of the outlines, metres
  double minWallLength = 0.01;      ///< shorter walls after simplification are dropped, metres
};

/// A triangle in map coordinates: x, y in the floor plane and z = height, metres.
struct MeshTriangle {
  std::array<Eigen::Vector3d, 3> v;
  int color = 0;  ///< landmark colour of the wall it belongs to (0 = plain)
};

/// The format of a file name ending .gltf, .glb or .obj (case-insensitive); nullopt otherwise.
std::optional<MeshFormat> meshFormatFromPath(const std::string& path);

/// The assimp exporter id of a format ("gltf2", "glb2", "obj").
const char* meshFormatId(MeshFormat format);

/// The walls of a map as closed boxes, 12 triangles per wall, outward winding, z up.
std::vector<MeshTriangle> extrudeWalls(const Map& map, const MeshExportOptions& options = {});

/// Writes the extruded walls to `path` in `format`: one mesh and one material per wall colour
/// used ("plain_wall", "landmark_<k>" with the palette colour as diffuse and base colour).
/// Checks the exporter's return value, that the file exists and is not empty, and (OBJ) that it
/// reads back with every face; false with a message naming the file otherwise.
bool exportMesh(const Map& map, const std::string& path, MeshFormat format,
                const MeshExportOptions& options, std::string& error);

/// Cuts triangles with the plane z = height and joins the cut segments into outlines (walls of
/// one colour are joined only with each other), simplified by Douglas-Peucker. Triangles with a
/// non-finite vertex, and cuts that overflow, are skipped.
std::vector<Wall> sliceTriangles(std::span<const MeshTriangle> triangles, double height,
                                 const MeshImportOptions& options = {});

/// Reads a mesh file (any format assimp imports), bakes the node transforms and slices it.
/// Refuses (error naming the file) files over kMaxMeshFileBytes, meshes over kMaxMeshVertices,
/// vertex indices out of range and non-finite vertices.
/// Materials named "landmark_<k>" (as exportMesh writes them) give walls colour k if k is in
/// the default palette. The map is named after the file's stem and has no goal (read it with
/// MapReadOptions{.requireGoal = false} after saving).
std::optional<Map> importMeshSlice(const std::string& path, const MeshImportOptions& options,
                                   std::string& error);

}  // namespace engine
