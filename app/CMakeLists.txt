# app: lab (sessions, experiments, views), cli (headless commands), gui (editor, live view).
set(LAB_SOURCES
  app/lab/version.cpp
  app/lab/config.cpp
  app/lab/config_io.cpp
  app/lab/session.cpp
  app/lab/training.cpp
  app/lab/transfer.cpp
)
list(TRANSFORM LAB_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
rlpr_library(lab SOURCES ${LAB_SOURCES} DEPS rl engine nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(lab PRIVATE RLPR_VERSION="${RLPR_VERSION}"
  RLPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(CLI_SOURCES
  app/cli/main.cpp
  app/cli/common.cpp
  app/cli/commands.cpp
  app/cli/progress.cpp
  app/cli/cmd_train.cpp
  app/cli/cmd_observe.cpp
  app/cli/cmd_map.cpp
  app/cli/cmd_simulate.cpp
  app/cli/cmd_transfer.cpp
)
list(TRANSFORM CLI_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
add_executable(rlpr-lab ${CLI_SOURCES})
target_link_libraries(rlpr-lab PRIVATE lab CLI11::CLI11 rlpr_warnings)
target_compile_definitions(rlpr-lab PRIVATE RLPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(rlpr-lab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
