# engine_sim: Box2D world, motion model, episodes and sensors.
set(SIM_SOURCES
  spatial_grid.cpp
  world.cpp
  wall_rays.cpp
  episode.cpp
  sensors.cpp
  line_extraction.cpp
)
rlpr_library(engine_sim SOURCES ${SIM_SOURCES} DEPS base engine_map Eigen3::Eigen)
target_link_libraries(engine_sim PRIVATE box2d::box2d)
