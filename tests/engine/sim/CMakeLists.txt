# engine_sim tests: motion, collisions, episodes, sensors, line extraction.
rlpr_test(engine_sim_tests
  SOURCES
    world_test.cpp
    episode_test.cpp
    sensors_test.cpp
    line_extraction_test.cpp
  DEPS engine_sim)
