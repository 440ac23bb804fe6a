# Representation tests (observers, RLPR, abstraction):
set(RL_REPR_TESTS
  abstraction_test.cpp
  alloc_counter.cpp
  observer_sensing_test.cpp
  observers_test.cpp
  rlpr_test.cpp
)
# Learning tests (Q(lambda), TSTC, APSST, SITSA):
set(RL_LEARN_TESTS
  agent_test.cpp
  apsst_test.cpp
  grid_learner_test.cpp
  grid_mdp_test.cpp
  hot_path_test.cpp
  learn_alloc_hook.cpp
  learners_test.cpp
  obs_index_test.cpp
  policy_test.cpp
  quota_test.cpp
  sitsa_test.cpp
  table_io_test.cpp
  tile_coding_test.cpp
)
if(RL_REPR_TESTS)
  rlpr_test(rl_repr_tests SOURCES ${RL_REPR_TESTS} DEPS rl)
endif()
if(RL_LEARN_TESTS)
  rlpr_test(rl_learn_tests SOURCES ${RL_LEARN_TESTS} DEPS rl)
endif()
