# rl: learning and representations. Depends on the standard library and Eigen only.
# Representation sources (observations, abstraction, observers):
set(RL_REPR_SOURCES
  rl/abstraction.cpp
  rl/observers.cpp
  rl/rlpr.cpp
)
# Learning sources (value functions, learners, policies, TSTC, APSST, SITSA):
set(RL_LEARN_SOURCES
  rl/agent.cpp
  rl/apsst.cpp
  rl/encoder.cpp
  rl/grid_learner.cpp
  rl/grid_mdp.cpp
  rl/learners.cpp
  rl/linear_q.cpp
  rl/obs_index.cpp
  rl/policy.cpp
  rl/quota.cpp
  rl/sitsa.cpp
  rl/table_io.cpp
  rl/tile_coding.cpp
)
list(TRANSFORM RL_REPR_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
list(TRANSFORM RL_LEARN_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
rlpr_library(rl SOURCES ${RL_REPR_SOURCES} ${RL_LEARN_SOURCES} DEPS base Eigen3::Eigen)
