# The views on the default office at 1280 x 720 (llvmpipe): a frame with all views on (Q field
# cached), the Q-field sampling itself, and video export frames/s including H.264 encoding.
add_executable(views_bench ${CMAKE_CURRENT_LIST_DIR}/views_bench.cpp)
target_link_libraries(views_bench PRIVATE lab benchmark::benchmark rlpr_warnings)
