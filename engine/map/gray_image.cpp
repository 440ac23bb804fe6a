#include "engine/map/gray_image.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cstring>

namespace engine {

namespace {

// Reads the whitespace-and-comment separated header fields of a PGM.
class PgmHeader {
 public:
  explicit PgmHeader(const std::string& bytes) : s_(bytes), pos_(2) {}

  // Next unsigned integer field; false if absent or not a number.
  bool next(int64_t& value) {
    skipSpace();
    if (pos_ >= s_.size() || !std::isdigit(static_cast<unsigned char>(s_[pos_]))) return false;
    value = 0;
    while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
      value = value * 10 + (s_[pos_++] - '0');
      if (value > (int64_t{1} << 40)) return false;
    }
    return true;
  }
  size_t pos() const { return pos_; }

 private:
  void skipSpace() {
    while (pos_ < s_.size()) {
      if (s_[pos_] == '#') {
        while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(s_[pos_]))) {
        ++pos_;
      } else {
        break;
      }
    }
  }

  const std::string& s_;
  size_t pos_;
};

// Stores sample `v` as pixel i, scaled from 0..maxval to 0..255; false if v exceeds maxval.
bool storeSample(int64_t v, int64_t maxval, size_t i, const std::string& name, GrayImage& im,
                 std::string& error) {
  if (v > maxval) {
    error =
        name + ": PGM sample " + std::to_string(v) + " exceeds maxval " + std::to_string(maxval);
    return false;
  }
  im.pixels[i] = static_cast<uint8_t>((v * 255 + maxval / 2) / maxval);
  return true;
}

// The width, height and maxval of a PGM header, each checked before anything is allocated.
bool readPgmHeader(PgmHeader& header, const std::string& name, int64_t& w, int64_t& h,
                   int64_t& maxval, std::string& error) {
  if (!header.next(w) || !header.next(h) || !header.next(maxval)) {
    error = name + ": bad PGM header (expected width, height and maxval)";
    return false;
  }
  if (w <= 0 || h <= 0 || w > kMaxImagePixels || h > kMaxImagePixels || w * h > kMaxImagePixels) {
    error = name + ": unsupported PGM size " + std::to_string(w) + " x " + std::to_string(h);
    return false;
  }
  if (maxval < 1 || maxval > 65535) {
    error = name + ": PGM maxval " + std::to_string(maxval) + " out of range 1..65535";
    return false;
  }
  return true;
}

// The samples of a binary PGM (P5): one or two bytes each, big-endian.
bool readBinarySamples(const std::string& bytes, const PgmHeader& header, int64_t maxval,
                       const std::string& name, GrayImage& im, std::string& error) {
  const size_t count = static_cast<size_t>(im.width) * static_cast<size_t>(im.height);
  // Exactly one whitespace byte separates the header from the samples.
  const size_t start = header.pos() + 1;
  const size_t bytesPer = maxval > 255 ? 2 : 1;
  const size_t need = count * bytesPer;
  const size_t have = bytes.size() > start ? bytes.size() - start : 0;
  if (have < need) {
    error = name + ": truncated PGM pixel data (" + std::to_string(have) + " of " +
            std::to_string(need) + " bytes)";
    return false;
  }
  im.pixels.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + start + i * bytesPer);
    const int64_t v = bytesPer == 2 ? (p[0] << 8) | p[1] : p[0];
    if (!storeSample(v, maxval, i, name, im, error)) return false;
  }
  return true;
}

// The samples of an ASCII PGM (P2): decimal numbers after the header.
bool readAsciiSamples(const std::string& bytes, PgmHeader& header, int64_t maxval,
                      const std::string& name, GrayImage& im, std::string& error) {
  const size_t count = static_cast<size_t>(im.width) * static_cast<size_t>(im.height);
  // ASCII samples take at least a digit and a separator each.
  const size_t have = bytes.size() - std::min(bytes.size(), header.pos());
  if (have < 2 * count - 1) {
    error = name + ": truncated PGM pixel data (" + std::to_string(have) + " bytes for " +
            std::to_string(count) + " samples)";
    return false;
  }
  im.pixels.resize(count);
  for (size_t i = 0; i < count; ++i) {
    int64_t v = 0;
    if (!header.next(v)) {
      error = name + ": truncated or bad PGM pixel data (sample " + std::to_string(i) + " of " +
              std::to_string(count) + ")";
      return false;
    }
    if (!storeSample(v, maxval, i, name, im, error)) return false;
  }
  return true;
}

std::optional<GrayImage> decodePgm(const std::string& bytes, const std::string& name,
                                   std::string& error) {
  const bool binary = bytes[1] == '5';
  PgmHeader header(bytes);
  int64_t w = 0, h = 0, maxval = 0;
  if (!readPgmHeader(header, name, w, h, maxval, error)) return std::nullopt;
  GrayImage im;
  im.width = static_cast<int>(w);
  im.height = static_cast<int>(h);
  const bool ok = binary ? readBinarySamples(bytes, header, maxval, name, im, error)
                         : readAsciiSamples(bytes, header, maxval, name, im, error);
  if (!ok) return std::nullopt;
  return im;
}

std::optional<GrayImage> decodePng(const std::string& bytes, const std::string& name,
                                   std::string& error) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) {
    error = name + ": bad PNG: " + png.message;
    png_image_free(&png);
    return std::nullopt;
  }
  if (static_cast<int64_t>(png.width) * png.height > kMaxImagePixels) {
    error = name + ": unsupported PNG size " + std::to_string(png.width) + " x " +
            std::to_string(png.height);
    png_image_free(&png);
    return std::nullopt;
  }
  // Deflate compresses at most about 1032:1, so a small file declaring a huge image is corrupt;
  // refuse it before allocating the image.
  constexpr int64_t kMaxDeflateRatio = 1032;
  if (static_cast<int64_t>(png.width) * png.height >
      kMaxDeflateRatio * static_cast<int64_t>(bytes.size()) + 65536) {
    error = name + ": PNG of " + std::to_string(png.width) + " x " + std::to_string(png.height) +
            " pixels cannot be stored in " + std::to_string(bytes.size()) + " bytes (truncated?)";
    png_image_free(&png);
    return std::nullopt;
  }
  const bool hasAlpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = hasAlpha ? PNG_FORMAT_GA : PNG_FORMAT_GRAY;
  std::vector<uint8_t> buf(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, buf.data(), 0, nullptr)) {
    error = name + ": bad PNG: " + png.message;
    png_image_free(&png);
    return std::nullopt;
  }
  GrayImage im;
  im.width = static_cast<int>(png.width);
  im.height = static_cast<int>(png.height);
  if (!hasAlpha) {
    im.pixels = std::move(buf);
    return im;
  }
  const size_t count = static_cast<size_t>(im.width) * static_cast<size_t>(im.height);
  im.pixels.resize(count);
  im.alpha.resize(count);
  for (size_t i = 0; i < count; ++i) {
    im.pixels[i] = buf[2 * i];
    im.alpha[i] = buf[2 * i + 1];
  }
  return im;
}

}  // namespace

std::optional<GrayImage> decodeImage(const std::string& bytes, const std::string& sourceName,
                                     std::string& error) {
  static constexpr unsigned char kPngMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPngMagic, 8) == 0)
    return decodePng(bytes, sourceName, error);
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2'))
    return decodePgm(bytes, sourceName, error);
  error = sourceName + ": not a PGM (P5, P2) or PNG image";
  return std::nullopt;
}

std::string encodePgm(const GrayImage& im) {
  std::string out = "P5\n" + std::to_string(im.width) + " " + std::to_string(im.height) + "\n255\n";
  out.append(reinterpret_cast<const char*>(im.pixels.data()), im.pixels.size());
  return out;
}

std::optional<std::string> encodePng(const GrayImage& im, std::string& error) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(im.width);
  png.height = static_cast<png_uint_32>(im.height);
  png.format = PNG_FORMAT_GRAY;
  png_alloc_size_t size = 0;
  if (!png_image_write_get_memory_size(png, size, 0, im.pixels.data(), 0, nullptr)) {
    error = std::string("PNG encoding failed: ") + png.message;
    return std::nullopt;
  }
  std::string out(size, '\0');
  if (!png_image_write_to_memory(&png, out.data(), &size, 0, im.pixels.data(), 0, nullptr)) {
    error = std::string("PNG encoding failed: ") + png.message;
    return std::nullopt;
  }
  out.resize(size);
  return out;
}

}  // namespace engine
