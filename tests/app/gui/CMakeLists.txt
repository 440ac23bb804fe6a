# GUI tests: the editor driven headless (EGL + ImGui opengl3 backend), its pure parts and the
# window under Xvfb.
rlpr_test(gui_unit_tests
  SOURCES auto_landmarks_edit_test.cpp autosave_test.cpp edit_history_test.cpp map_edit_test.cpp snapping_test.cpp recent_files_test.cpp
    live_trainer_test.cpp
  DEPS gui)
rlpr_test(gui_app_tests
  SOURCES gui_driver.cpp editor_test.cpp live_test.cpp files_test.cpp lecture_test.cpp
  DEPS gui)
rlpr_test(gui_window_tests SOURCES window_test.cpp DEPS gui LABELS xvfb)
add_dependencies(gui_window_tests rlpr-lab)
target_compile_definitions(gui_window_tests PRIVATE RLPR_CLI="$<TARGET_FILE:rlpr-lab>"
  RLPR_X_TEST_PRELOAD="${RLPR_X_TEST_PRELOAD}")
