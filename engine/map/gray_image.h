// 8-bit grey images for occupancy maps: PGM (binary P5 and ASCII P2) and PNG (libpng).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace engine {

/// Largest image accepted when decoding, in pixels (our choice: a 16384 x 16384 map).
inline constexpr int64_t kMaxImagePixels = int64_t{1} << 28;

/// A grey image, row-major, row 0 at the top.
struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  ///< 0 = black .. 255 = white
  std::vector<uint8_t> alpha;   ///< empty, or opacity per pixel (PNG with transparency)
};

/// Decodes PGM (P5, P2; maxval up to 65535, scaled to 0..255) or PNG (any colour type, converted
/// to grey) from file bytes, telling them apart by their magic. Errors name `sourceName`.
std::optional<GrayImage> decodeImage(const std::string& bytes, const std::string& sourceName,
                                     std::string& error);

/// Binary PGM (P5, maxval 255).
std::string encodePgm(const GrayImage& image);

/// 8-bit grey PNG; nullopt and `error` set if libpng fails.
std::optional<std::string> encodePng(const GrayImage& image, std::string& error);

}  // namespace engine
