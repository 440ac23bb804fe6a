// Whole-grid operations on row-major masks (cell = x + y * width) shared by the occupancy-grid
// import and the automatic landmarks: exact Euclidean distance transforms and connected
// components.
#pragma once

#include <cstdint>
#include <vector>

namespace engine {

/// Squared distance of "no target cell at all".
inline constexpr double kGridFar = 1e20;

/// Squared Euclidean distance (cells²) from every cell to the nearest cell with target[c] != 0,
/// kGridFar if there is none (Felzenszwalb & Huttenlocher 2012, "Distance transforms of sampled
/// functions": two passes of exact 1-D transforms).
std::vector<double> squaredDistance(const std::vector<uint8_t>& target, int width, int height);

/// Connected components of the cells with mask[c] != 0: 4-connected, or 8-connected if `eight`.
/// Returns the component per cell (-1 outside the mask), numbered in order of their first cell;
/// `sizes` gets the cells per component.
std::vector<int> components(const std::vector<uint8_t>& mask, int width, int height, bool eight,
                            std::vector<int>& sizes);

}  // namespace engine
