# engine_render
add_library(engine_render INTERFACE)
target_include_directories(engine_render INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(engine_render INTERFACE Eigen3::Eigen)
