// Autosave of the open map: while the document has unsaved edits, its map is written every few
// seconds (atomically, engine::saveMap) to a file of its own in the user's configuration folder
// (CONFIG/autosave/STEM-HASH.json, HASH of the map's absolute path; untitled.json for a map that
// has no file yet). Saving the document, or choosing to discard its edits, removes the file; a
// crash leaves it, and the next time the map is opened the editor offers to recover it.
#pragma once

#include <optional>
#include <string>

#include "engine/map/map.h"

namespace gui {

class Document;

/// Autosave settings (our choice).
struct AutosaveConfig {
  double seconds = 20.0;  ///< at most this long between an edit and its autosave, > 0
};

/// A recoverable autosave.
struct AutosaveFound {
  engine::Map map;   ///< the autosaved map
  std::string file;  ///< the autosave file
  std::string when;  ///< its time of writing, local time "YYYY-MM-DD HH:MM"
};

/// The autosave files of one editor.
class Autosave {
 public:
  /// Autosaves in `dir`/autosave ("" = none are written).
  explicit Autosave(const std::string& dir, const AutosaveConfig& config = {});

  /// The autosave file of the map at `mapPath` ("" = untitled); "" if autosave is off.
  std::string fileFor(const std::string& mapPath) const;
  /// Called every frame at time `now` (seconds): writes the document's map once it has unsaved
  /// edits not yet autosaved and `seconds` have passed since the last write; removes the
  /// autosave once the document has none (saved, undone to the saved state, another map).
  /// False with a message if a write failed.
  bool tick(const Document& doc, double now, std::string& error);
  /// Removes the autosave of `mapPath` (its edits were discarded on purpose).
  void discard(const std::string& mapPath);
  /// The autosave of `mapPath` if there is one whose map differs from `current`; one that
  /// cannot be read is reported in `error` (and left where it is).
  std::optional<AutosaveFound> find(const std::string& mapPath, const engine::Map& current,
                                    std::string& error) const;

 private:
  std::string dir_;
  AutosaveConfig config_;
  std::string written_;           // the map path whose autosave exists ("" = untitled)
  bool haveWritten_ = false;      // an autosave of written_ exists
  uint64_t writtenRevision_ = 0;  // the document revision it holds
  double lastWrite_ = -1e300;
};

}  // namespace gui
