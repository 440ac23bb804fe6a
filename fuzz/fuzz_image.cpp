// libFuzzer target: the grey image decoder for occupancy maps (engine::decodeImage: PGM P5/P2,
// PNG through libpng). Properties: never a crash; errors name the file; a decoded image has
// width x height pixels (and as many alpha values, if any) within kMaxImagePixels.
#include <cstddef>
#include <cstdint>

#include "engine/map/gray_image.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string error;
  std::optional<engine::GrayImage> image =
      engine::decodeImage(fuzz::asString(data, size), "fuzz.img", error);
  if (!image) {
    fuzz::require(error.rfind("fuzz.img", 0) == 0, "an image error names the file", error);
    return 0;
  }
  const auto pixels = static_cast<size_t>(image->width) * static_cast<size_t>(image->height);
  fuzz::require(image->width > 0 && image->height > 0, "a decoded image is not empty");
  fuzz::require(static_cast<int64_t>(pixels) <= engine::kMaxImagePixels, "size cap");
  fuzz::require(image->pixels.size() == pixels, "one grey value per pixel");
  fuzz::require(image->alpha.empty() || image->alpha.size() == pixels, "one alpha per pixel");
  return 0;
}
