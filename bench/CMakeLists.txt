# Benchmarks (Google Benchmark). Each family lives in its own <name>.cmake beside its sources.
file(GLOB bench_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${bench_parts})
  include(${part})
endforeach()
