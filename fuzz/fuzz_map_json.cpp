// libFuzzer target: rlpr-map JSON (engine::parseMap) and the checks run on what it accepts.
// Properties: never a crash; an accepted map passes through mapToJson and parses back to the
// same text; checkMap on an accepted map never crashes.
#include <cstddef>
#include <cstdint>

#include "engine/map/map_check.h"
#include "engine/map/map_io.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::asString(data, size);
  std::string error;
  const engine::MapReadOptions options{.requireGoal = false};
  std::optional<engine::Map> map = engine::parseMap(text, "fuzz.json", error, options);
  if (!map) {
    fuzz::require(error.rfind("fuzz.json", 0) == 0, "a map error names the source", error);
    return 0;
  }
  const std::string canonical = engine::mapToJson(*map);
  std::string again;
  std::optional<engine::Map> back = engine::parseMap(canonical, "canonical.json", again, options);
  fuzz::require(back.has_value(), "the canonical text of an accepted map parses", again);
  fuzz::require(engine::mapToJson(*back) == canonical, "the canonical text round-trips", canonical);
  // The spatial checks rasterise the map: a small cell budget keeps one input fast whatever the
  // map's extent (a wall end moved 9 km away once took 10 s under the sanitizers with the
  // default budget); the grid code is the same at any budget.
  engine::MapCheckConfig check;
  check.resolution = 0.25;
  check.maxCells = std::size_t{1} << 16;
  (void)engine::checkMap(*map, check);
  return 0;
}
