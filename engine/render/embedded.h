// Files compiled into the binary at build time (engine/render/embed_files.cmake): the GLSL
// shaders from shaders/ and the DejaVu fonts from assets/fonts/, so an installed binary run from
// any folder needs no data files.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

namespace engine::embedded {

/// One embedded file; data[size] is an extra 0 byte, so text files are also C strings.
struct File {
  std::string_view name;  ///< path relative to the repo root, e.g. "shaders/draw.vert.glsl"
  const unsigned char* data = nullptr;
  std::size_t size = 0;

  /// The contents as text (for shaders).
  std::string_view text() const { return {reinterpret_cast<const char*>(data), size}; }
};

/// The shaders/*.glsl sources.
std::span<const File> shaders();
/// The fonts: "assets/fonts/DejaVuSans.ttf" and "assets/fonts/DejaVuSans-Bold.ttf".
std::span<const File> fonts();

/// The file of that name in files, or nullptr.
inline const File* find(std::span<const File> files, std::string_view name) {
  for (const File& f : files)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace engine::embedded
