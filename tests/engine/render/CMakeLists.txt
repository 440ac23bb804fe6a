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
    gl_test_util.cpp
  DEPS engine_render)
