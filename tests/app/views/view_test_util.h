// Shared pieces of the view tests: a small hand-built office, a session on it with a
// hand-filled agent, one headless renderer per test binary, and golden-image comparison.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/lab/session.h"
#include "app/lab/views/offscreen.h"
#include "engine/map/map.h"

namespace lab::views::test {

/// An 8 x 5 m office: two rooms joined by a 1 m doorway, coloured walls, one point landmark,
/// a start region in the west room and a goal disc in the east room.
engine::Map smallOffice();

/// The configuration of the test sessions (fixed seed, few test starts).
TrainConfig testConfig();

/// A session on smallOffice() (asserts success).
std::unique_ptr<Session> makeSession(const TrainConfig& config = testConfig());

/// Fills the session's agent by hand: at poses on a 0.25 m grid and 12 headings, Q(ω, a) =
/// 50 − 5·(distance to the goal) + 10·cos(direction of a − bearing of the goal), minus 40 if a
/// heads for a wall closer than 0.35 m to the point half a metre ahead. Poses with
/// x > 4.5 and y > 3.5 (the north-east corner) are left out, so they stay unknown.
void fillAgentByHand(Session& session);

/// The binary's headless renderer resized to width x height (created on first use; null with
/// the reason in error).
Offscreen* sharedScreen(int width, int height, std::string& error);

/// Compares an image with tests/app/views/golden/<name>.png. On failure saves <name>.actual.png
/// and <name>.diff.png under <build>/test-output/views/ and returns a message; with
/// RLPR_UPDATE_GOLDEN=1 rewrites the golden instead. Empty string: the images agree.
std::string checkGolden(const std::string& name, const std::vector<uint8_t>& rgba, int width,
                        int height, int maxTolerance, double meanTolerance);

}  // namespace lab::views::test
