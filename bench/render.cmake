# Render and video-export throughput at 1280 x 720 on the headless EGL context (llvmpipe).
add_executable(render_bench ${CMAKE_CURRENT_LIST_DIR}/render_bench.cpp)
target_link_libraries(render_bench PRIVATE engine_render engine_video benchmark::benchmark
  rlpr_warnings)
