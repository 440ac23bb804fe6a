# engine_map tests
rlpr_test(engine_map_tests
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/auto_landmarks_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/building_import_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/free_space_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/generator_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/map_check_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/map_io_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/map_malformed_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/ros_map_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/shipped_maps_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/shortest_path_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/svg_export_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/wall_extraction_test.cpp
  DEPS engine_map nlohmann_json::nlohmann_json)
# engine_mesh (assimp): export of extruded walls, slice import
rlpr_test(engine_mesh_io_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mesh_io_test.cpp DEPS engine_mesh)
# A synthetic SLAM-like occupancy grid of a generated office, as files (docs/map-format.md).
add_executable(slam_grid_tool ${CMAKE_CURRENT_SOURCE_DIR}/slam_grid_tool.cpp)
target_link_libraries(slam_grid_tool PRIVATE engine_map rlpr_warnings)
