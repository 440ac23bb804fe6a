# engine_sim tests: motion, collisions, episodes, sensors, line extraction, exact ray casts
# (against Box2D itself), the stepping against a plain Box2D reference.
rlpr_test(engine_sim_tests
  SOURCES
    world_test.cpp
    episode_test.cpp
    sensors_test.cpp
    sensing_reference_test.cpp
    line_extraction_test.cpp
    wall_rays_test.cpp
    world_reference_test.cpp
  DEPS engine_sim box2d::box2d)
