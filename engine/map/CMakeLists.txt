# engine_map: the map model, its formats (rlpr-map JSON, ROS map_server, SVG) and free space.
set(ENGINE_MAP_SOURCES
  auto_landmarks.cpp
  building_import.cpp
  free_space.cpp
  grid_ops.cpp
  generator.cpp
  gray_image.cpp
  map_check.cpp
  map_info.cpp
  map_io.cpp
  ros_map.cpp
  shortest_path.cpp
  svg_export.cpp
  wall_extraction.cpp
)
list(TRANSFORM ENGINE_MAP_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
rlpr_library(engine_map SOURCES ${ENGINE_MAP_SOURCES} DEPS base engine_io Eigen3::Eigen)
# nlohmann-json and libpng are implementation details: no public header includes them.
target_link_libraries(engine_map PRIVATE nlohmann_json::nlohmann_json PNG::PNG)

# engine_mesh: floor plans as 3D meshes through assimp (export of extruded walls, slice import);
# a library of its own so that only its users link assimp (left out of the determinism check,
# whose libc++ build cannot link the libstdc++-built assimp).
if(RLPR_DETERMINISM_ONLY)
  return()
endif()
rlpr_library(engine_mesh SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mesh_io.cpp DEPS engine_map)
target_link_libraries(engine_mesh PRIVATE assimp::assimp)
