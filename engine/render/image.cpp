#include "engine/render/image.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "engine/io/atomic_file.h"

namespace engine {

bool writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba,
              std::string& error) {
  if (width <= 0 || height <= 0 ||
      rgba.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 4) {
    error = path + ": image of " + std::to_string(width) + "x" + std::to_string(height) +
            " needs " + std::to_string(static_cast<int64_t>(width) * height * 4) + " bytes, got " +
            std::to_string(rgba.size());
    return false;
  }
  // libpng streams into the file; engine/io makes it appear whole or not at all.
  AtomicFile file(path);
  FILE* f = std::fopen(file.tempPath().c_str(), "wb");
  if (f == nullptr) {
    error = path + ": cannot open for writing: " + std::strerror(errno);
    return false;
  }
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(width);
  img.height = static_cast<png_uint_32>(height);
  img.format = PNG_FORMAT_RGBA;
  int ok = png_image_write_to_stdio(&img, f, 0, rgba.data(), 0, nullptr);
  bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    error = path + ": cannot write PNG" + (ok ? std::string() : ": " + std::string(img.message));
    return false;  // ~AtomicFile removes the temporary file
  }
  return file.commit(error);
}

bool readPng(const std::string& path, int& width, int& height, std::vector<uint8_t>& rgba,
             std::string& error) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) {
    error = path + ": cannot read PNG: " + img.message;
    return false;
  }
  img.format = PNG_FORMAT_RGBA;
  rgba.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, rgba.data(), 0, nullptr)) {
    error = path + ": cannot decode PNG: " + img.message;
    png_image_free(&img);
    return false;
  }
  width = static_cast<int>(img.width);
  height = static_cast<int>(img.height);
  return true;
}

ImageDiff compareImages(const std::vector<uint8_t>& expected, const std::vector<uint8_t>& actual,
                        int width, int height, std::vector<uint8_t>* diff) {
  ImageDiff d;
  const size_t n =
      static_cast<size_t>(std::max(width, 0)) * static_cast<size_t>(std::max(height, 0));
  if (expected.size() != n * 4 || actual.size() != n * 4) {
    d.sameSize = false;
    d.maxDiff = 255;
    d.meanDiff = 255.0;
    return d;
  }
  if (diff != nullptr) diff->resize(n * 4);
  int64_t sum = 0;
  for (size_t p = 0; p < n; ++p) {
    int pixelMax = 0;
    for (size_t c = 0; c < 4; ++c) {
      int v = std::abs(static_cast<int>(expected[4 * p + c]) - static_cast<int>(actual[4 * p + c]));
      sum += v;
      pixelMax = std::max(pixelMax, v);
    }
    d.maxDiff = std::max(d.maxDiff, pixelMax);
    if (pixelMax > 0) ++d.differingPixels;
    if (diff != nullptr) {
      uint8_t* o = &(*diff)[4 * p];
      const uint8_t* e = &expected[4 * p];
      uint8_t dim = static_cast<uint8_t>((e[0] + e[1] + e[2]) / 12);
      o[0] = pixelMax > 0 ? static_cast<uint8_t>(std::min(255, 64 + 4 * pixelMax)) : dim;
      o[1] = dim;
      o[2] = dim;
      o[3] = 255;
    }
  }
  d.meanDiff = n > 0 ? static_cast<double>(sum) / static_cast<double>(n * 4) : 0.0;
  return d;
}

}  // namespace engine
