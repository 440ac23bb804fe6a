// The native map format rlpr-map v1 (JSON, docs/map-format.md): parse, load, write, save.
//
// Reader decisions (docs/map-format.md, "What a reader refuses"): a v1 reader accepts exactly v1,
// so unknown keys at any level are errors (a typo such as "colour" must not be dropped silently;
// later versions will bump "version"). Duplicate keys are errors. "name", "units" (must be "m"),
// "palette", "landmarks", "starts" and "robot" are optional; a wall's "color" defaults to 0.
// Integers (version, colours, ids, RGB) must be written as integers. The file holds no angles.
#pragma once

#include <optional>
#include <string>

#include "engine/map/map.h"

namespace engine {

/// Options for reading a map.
struct MapReadOptions {
  bool requireGoal = true;  ///< false: accept a map without goals (imported or being edited)
};

/// Parses rlpr-map v1 text. On failure returns nullopt and sets `error` to
/// "<sourceName>: <json path>: <what>" (e.g. "maps/x.json: walls[3].b: expected [x, y]"), or for
/// JSON syntax errors "<sourceName>:<line>:<column>: <what>".
std::optional<Map> parseMap(const std::string& text, const std::string& sourceName,
                            std::string& error, const MapReadOptions& options = {});

/// Reads and parses a map file; a map without a name gets the file's stem.
std::optional<Map> loadMap(const std::string& path, std::string& error,
                           const MapReadOptions& options = {});

/// The canonical text of a map: keys in the order of docs/map-format.md, 2-space indentation, one
/// wall, landmark or region per line, numbers in the shortest form that reads back exactly.
/// Non-finite numbers (not representable in JSON) are written as null.
std::string mapToJson(const Map& map);

/// Writes mapToJson(map) to `path` atomically; refuses maps holding non-finite numbers.
bool saveMap(const Map& map, const std::string& path, std::string& error);

}  // namespace engine
