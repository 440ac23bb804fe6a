# engine: the world. Sub-libraries keep file I/O, physics, formats, rendering and video apart.
add_subdirectory(io)
add_subdirectory(map)
add_subdirectory(sim)
# The determinism check (RLPR_DETERMINISM_ONLY) needs neither GL nor video.
if(RLPR_DETERMINISM_ONLY)
  return()
endif()
add_subdirectory(render)
add_subdirectory(video)
add_library(engine INTERFACE)
target_link_libraries(engine INTERFACE engine_io engine_map engine_sim engine_render engine_video)
