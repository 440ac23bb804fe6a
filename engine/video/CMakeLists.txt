# engine_video
add_library(engine_video INTERFACE)
target_include_directories(engine_video INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(engine_video INTERFACE Eigen3::Eigen)
