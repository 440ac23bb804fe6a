# Training throughput: actions/s while learning (le-RLPR TSTC, default office) beside the bare
# simulation step of the same run.
add_executable(train_bench ${CMAKE_CURRENT_LIST_DIR}/train_bench.cpp)
target_link_libraries(train_bench PRIVATE lab benchmark::benchmark rlpr_warnings)
