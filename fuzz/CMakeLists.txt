# libFuzzer targets for every loader of untrusted input (built by the fuzz preset with clang 14;
# scripts/fuzz.sh builds and runs them). Each links only the library it fuzzes.
function(rlpr_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} rlpr_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

rlpr_fuzzer(fuzz_map_json SOURCES fuzz_map_json.cpp DEPS engine_map)
rlpr_fuzzer(fuzz_ros_map SOURCES fuzz_ros_map.cpp DEPS engine_map)
rlpr_fuzzer(fuzz_image SOURCES fuzz_image.cpp DEPS engine_map)
rlpr_fuzzer(fuzz_mesh_slice SOURCES fuzz_mesh_slice.cpp DEPS engine_mesh)
rlpr_fuzzer(fuzz_agent_table SOURCES fuzz_agent_table.cpp DEPS rl)
# The configuration reader is part of lab; its two sources are compiled in directly so that the
# fuzz build does not build the whole lab library (renderer, video, sessions).
rlpr_fuzzer(fuzz_config
  SOURCES fuzz_config.cpp ${PROJECT_SOURCE_DIR}/app/lab/config.cpp
          ${PROJECT_SOURCE_DIR}/app/lab/config_io.cpp
  DEPS rl engine_sim nlohmann_json::nlohmann_json)
