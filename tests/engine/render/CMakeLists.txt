# engine_render_tests: camera, draw lists, fonts, tessellation, PNG, and GL rendering on a
# headless EGL context (llvmpipe) including golden images.
rlpr_test(engine_render_tests
  SOURCES
    camera_test.cpp
    draw_list_test.cpp
    tessellator_test.cpp
    image_test.cpp
    renderer_test.cpp
    golden_test.cpp
    layer_compositor_test.cpp
    render_target_test.cpp
    gl_test_util.cpp
  DEPS engine_render engine_io)

# The window test needs an X display: CTest runs it under xvfb-run (installed by setup.sh).
add_executable(engine_render_window_tests window_test.cpp)
target_link_libraries(engine_render_window_tests PRIVATE engine_render glfw OpenGL::OpenGL
  GTest::gtest_main rlpr_warnings)
find_program(RLPR_XVFB_RUN xvfb-run)
if(RLPR_XVFB_RUN)
  add_test(NAME engine_render_window_tests COMMAND ${RLPR_XVFB_RUN} -a -s "-screen 0 640x480x24"
    ${RLPR_X_TEST_ENV} $<TARGET_FILE:engine_render_window_tests>)
else()
  add_test(NAME engine_render_window_tests COMMAND engine_render_window_tests)
endif()
rlpr_test_timeout(window_timeout "xvfb")
set_tests_properties(engine_render_window_tests PROPERTIES LABELS unit
  ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1" TIMEOUT ${window_timeout})
