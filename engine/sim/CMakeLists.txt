# engine_sim
add_library(engine_sim INTERFACE)
target_include_directories(engine_sim INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(engine_sim INTERFACE Eigen3::Eigen)
