# Agent step throughput (encode + Q lookup + learning update) on synthetic observation streams.
add_executable(agent_bench ${CMAKE_CURRENT_LIST_DIR}/agent_bench.cpp)
target_link_libraries(agent_bench PRIVATE rl benchmark::benchmark rlpr_warnings)
