# engine_map
add_library(engine_map INTERFACE)
target_include_directories(engine_map INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(engine_map INTERFACE Eigen3::Eigen)
