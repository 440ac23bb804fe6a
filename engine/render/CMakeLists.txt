# engine_render: draw lists, tessellation, the GL 3.3 renderer, the layer compositor, render
# targets and textures, EGL and GLFW contexts, PNG I/O: every GL call of the project.
pkg_check_modules(RLPR_STB REQUIRED IMPORTED_TARGET stb)

# Shaders and fonts are compiled in (embed_files.cmake), so installed binaries need no data
# folder; each group regenerates when one of its files changes.
file(GLOB render_shaders CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(render_fonts ${PROJECT_SOURCE_DIR}/assets/fonts/DejaVuSans.ttf
  ${PROJECT_SOURCE_DIR}/assets/fonts/DejaVuSans-Bold.ttf)
function(render_embed group)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_${group}.cpp)
  list(JOIN ARGN "|" files)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${out} -DGROUP=${group} -DBASE=${PROJECT_SOURCE_DIR}
      -DFILES=${files} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
    DEPENDS ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
    COMMENT "Embedding ${group}" VERBATIM)
  set(render_embedded ${render_embedded} ${out} PARENT_SCOPE)
endfunction()
render_embed(shaders ${render_shaders})
render_embed(fonts ${render_fonts})

set(RENDER_SOURCES
  draw_list.cpp
  font.cpp
  tessellator.cpp
  tessellator_text.cpp
  triangulate.cpp
  renderer.cpp
  gl_util.cpp
  layer_compositor.cpp
  render_target.cpp
  texture.cpp
  egl_context.cpp
  glfw_window.cpp
  image.cpp
)
rlpr_library(engine_render SOURCES ${RENDER_SOURCES} ${render_embedded} DEPS Eigen3::Eigen)
target_link_libraries(engine_render PRIVATE engine_io OpenGL::OpenGL OpenGL::EGL glfw PNG::PNG
  PkgConfig::RLPR_STB)
