# Whole-run throughput: a default training run with its evaluations, CPU time split into learning
# and evaluation per block of episodes (a timing harness, not Google Benchmark: one run is one
# measurement).
add_executable(run_bench ${CMAKE_CURRENT_LIST_DIR}/run_bench.cpp)
target_link_libraries(run_bench PRIVATE lab rlpr_warnings)
