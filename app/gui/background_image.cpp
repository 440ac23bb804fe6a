#include "app/gui/background_image.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <vector>

#include "engine/render/image.h"

namespace gui {

bool loadBackground(const std::string& path, BackgroundImage& image, std::string& error) {
  int w = 0, h = 0;
  std::vector<uint8_t> rgba;
  if (!engine::readPng(path, w, h, rgba, error)) return false;
  releaseBackground(image);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  image.texture = tex;
  image.width = w;
  image.height = h;
  image.path = path;
  image.origin = engine::Vec2::Zero();
  image.visible = true;
  return true;
}

void releaseBackground(BackgroundImage& image) {
  if (image.texture != 0) {
    GLuint tex = image.texture;
    glDeleteTextures(1, &tex);
  }
  image.texture = 0;
  image.width = image.height = 0;
}

bool calibrateBackground(BackgroundImage& image, const engine::Vec2& a, const engine::Vec2& b,
                         double length) {
  double shown = (b - a).norm();
  if (!(shown > 0.0) || !(length > 0.0)) return false;
  double k = length / shown;
  image.metresPerPixel *= k;
  image.origin = a + (image.origin - a) * k;
  return true;
}

}  // namespace gui
