// RGBA8 images on the CPU: PNG files (libpng) and comparisons for golden-image tests.
// Pixels are row-major, top row first, 4 bytes per pixel.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace engine {

/// Writes an RGBA8 image as PNG, atomically and durably (engine/io AtomicFile).
bool writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba,
              std::string& error);
/// Reads any PNG as RGBA8; false with a message naming the file on failure.
bool readPng(const std::string& path, int& width, int& height, std::vector<uint8_t>& rgba,
             std::string& error);

/// How two images differ, per channel value (0..255).
struct ImageDiff {
  bool sameSize = true;         ///< false: sizes differ, the other fields are not meaningful
  int maxDiff = 0;              ///< largest absolute difference of any channel
  double meanDiff = 0.0;        ///< mean absolute difference over all channels
  int64_t differingPixels = 0;  ///< pixels with any channel differing
};

/// Compares two width x height RGBA8 images. If diff is given it receives a visualisation:
/// the expected image dimmed, with differing pixels in red scaled by their difference.
ImageDiff compareImages(const std::vector<uint8_t>& expected, const std::vector<uint8_t>& actual,
                        int width, int height, std::vector<uint8_t>* diff = nullptr);

}  // namespace engine
