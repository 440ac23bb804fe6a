# app: lab (sessions, experiments, views), cli (headless commands), gui (editor, live view).
# lab_train: configs, sessions, training, evaluation and run folders; the part of lab the
# determinism check links (tests/determinism), with no GL, video or mesh dependency.
set(LAB_TRAIN_SOURCES
  app/lab/config.cpp
  app/lab/config_io.cpp
  app/lab/data_dir.cpp
  app/lab/decision.cpp
  app/lab/evaluator.cpp
  app/lab/perception.cpp
  app/lab/session.cpp
  app/lab/sha256.cpp
  app/lab/training.cpp
  app/lab/version.cpp
)
list(TRANSFORM LAB_TRAIN_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
rlpr_library(lab_train SOURCES ${LAB_TRAIN_SOURCES} DEPS rl engine_io engine_map engine_sim
  nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads)
target_compile_definitions(lab_train PRIVATE RLPR_VERSION="${RLPR_VERSION}")
set_source_files_properties(${PROJECT_SOURCE_DIR}/app/lab/data_dir.cpp PROPERTIES
  COMPILE_DEFINITIONS RLPR_INSTALL_DATA_REL="${RLPR_INSTALL_DATA_REL}")
if(RLPR_DETERMINISM_ONLY)
  return()
endif()

set(LAB_SOURCES
  app/lab/agreement.cpp
  app/lab/aliasing.cpp
  app/lab/checkpoint.cpp
  app/lab/compare_video.cpp
  app/lab/ablations.cpp
  app/lab/experiment/archive.cpp
  app/lab/experiment/backends.cpp
  app/lab/experiment/cell_index.cpp
  app/lab/experiment/compare.cpp
  app/lab/experiment/expand.cpp
  app/lab/experiment/figures.cpp
  app/lab/experiment/folder_report.cpp
  app/lab/experiment/placeholders.cpp
  app/lab/experiment/report.cpp
  app/lab/experiment/results.cpp
  app/lab/experiment/run_cell.cpp
  app/lab/experiment/runner.cpp
  app/lab/experiment/spec.cpp
  app/lab/experiment/suite_report.cpp
  app/lab/experiment/verdict.cpp
  app/lab/grid_census.cpp
  app/lab/grid_video.cpp
  app/lab/grid_world.cpp
  app/lab/open_run.cpp
  app/lab/stats.cpp
  app/lab/trace.cpp
  app/lab/transfer.cpp
  app/lab/video_export.cpp
  app/lab/views/frame.cpp
  app/lab/views/grid_view.cpp
  app/lab/views/map_view.cpp
  app/lab/views/offscreen.cpp
  app/lab/views/perception_view.cpp
  app/lab/views/plot_data.cpp
  app/lab/views/plot_view.cpp
  app/lab/views/qfield.cpp
  app/lab/views/qfield_view.cpp
  app/lab/views/rlpr_view.cpp
  app/lab/views/robot_view.cpp
  app/lab/views/scene.cpp
  app/lab/views/view_common.cpp
)
list(TRANSFORM LAB_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
rlpr_library(lab SOURCES ${LAB_SOURCES} DEPS lab_train rl engine nlohmann_json::nlohmann_json
  OpenSSL::Crypto Threads::Threads)

set(CLI_SOURCES
  app/cli/main.cpp
  app/cli/common.cpp
  app/cli/commands.cpp
  app/cli/progress.cpp
  app/cli/cmd_train.cpp
  app/cli/cmd_observe.cpp
  app/cli/cmd_demo.cpp
  app/cli/cmd_map.cpp
  app/cli/cmd_simulate.cpp
  app/cli/cmd_transfer.cpp
  app/cli/cmd_render.cpp
  app/cli/cmd_grid.cpp
  app/cli/grid_options.cpp
  app/cli/requests.cpp
  app/cli/cmd_experiment.cpp
)
list(TRANSFORM CLI_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
add_executable(rlpr-lab ${CLI_SOURCES})
target_link_libraries(rlpr-lab PRIVATE lab CLI11::CLI11 rlpr_warnings)
set_target_properties(rlpr-lab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# gui: the ImGui editor and live view (the only code that includes ImGui or GLFW).
set(GUI_SOURCES
  auto_landmarks_edit.cpp autosave.cpp background_image.cpp document.cpp edit_history.cpp editor_app.cpp editor_live.cpp
  editor_panes.cpp file_browser.cpp glfw_input.cpp grid_live.cpp gui_command.cpp gui_main.cpp headless_host.cpp
  imgui_layer.cpp lecture.cpp live_panel.cpp live_plots.cpp live_run.cpp live_trainer.cpp map_edit.cpp
  map_files.cpp map_pane.cpp map_viewport.cpp menu_bar.cpp observation_panel.cpp
  panel_context.cpp presets.cpp problems_panel.cpp recent_files.cpp snapping.cpp tool.cpp
  tool_calibrate.cpp tool_common.cpp tool_door.cpp tool_inspect.cpp tool_paint.cpp
  tool_region.cpp tool_select.cpp tool_wall.cpp tools_panel.cpp views_panel.cpp
)
list(TRANSFORM GUI_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/app/gui/)
rlpr_library(gui SOURCES ${GUI_SOURCES}
  DEPS lab engine_mesh PkgConfig::IMGUI glfw OpenGL::OpenGL OpenGL::EGL CLI11::CLI11)
target_link_libraries(gui PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(rlpr-lab PRIVATE gui)
