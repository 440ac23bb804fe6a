// Shared helpers of the GL tests: one headless EGL context and renderer per test binary, and
// golden-image comparison with a stated tolerance.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/render/draw_list.h"
#include "engine/render/renderer.h"

namespace engine::test {

/// The binary's renderer on an EGL surfaceless context (created on first use), or nullptr
/// with the reason in error.
Renderer* sharedRenderer(std::string& error);

/// Renders list into a width x height image (top row first) with the shared renderer.
std::vector<uint8_t> renderImage(const DrawList& list, const Camera& camera, const Color& clear,
                                 int width, int height);

/// Compares an image with tests/engine/render/golden/<name>.png. On failure saves
/// <name>.actual.png and <name>.diff.png under <build>/test-output/render/ and returns a message;
/// with RLPR_UPDATE_GOLDEN=1 rewrites the golden instead. Empty string: the images agree.
std::string checkGolden(const std::string& name, const std::vector<uint8_t>& rgba, int width,
                        int height, int maxTolerance, double meanTolerance);

/// Sum of one channel (0 r .. 3 a) over a box of the image, in units of full intensity.
double channelSum(const std::vector<uint8_t>& rgba, int width, int channel, int x0, int y0, int x1,
                  int y1);

}  // namespace engine::test
