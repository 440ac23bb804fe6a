// Encoders: observation -> active features (rl/features.h), growing the table for new
// observations. plain = one feature, the exact observation's dense id (block 0); tstc (book
// 5.3) = that plus the id of its structure descriptor ssd(omega) (block 1), so
// Q(omega, a) = theta_F[omega, a] + theta_S[ssd(omega), a]; tiles = hashed tile coding of the
// continuous part (block 0, fixed size); acmac = the same tiles, Q their mean (averager CMAC);
// grid = one dense row per cell of an (x, y, theta) grid, no generalisation. plain and tstc
// ignore the continuous part.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rl/features.h"
#include "rl/linear_q.h"
#include "rl/obs_index.h"
#include "rl/observation.h"
#include "rl/names.h"
#include "rl/tile_coding.h"

namespace rl {

/// The value-function representation of an agent.
enum class Method { kPlain, kTstc, kTiles, kAcmac, kGrid };
/// The method names (tstc, plain, tiles, acmac, grid), in documentation order.
const std::vector<Named<Method>>& methodNames();

/// True for the hashed tile codings of the continuous part (tiles, acmac).
inline bool hashedTiles(Method m) { return m == Method::kTiles || m == Method::kAcmac; }
/// True for the methods on the continuous (x, y, theta) part (tiles, acmac, grid): they have
/// no structure space and store no observations of the discrete observers.
inline bool metricMethod(Method m) { return hashedTiles(m) || m == Method::kGrid; }

/// The grid cell of a continuous point as a discrete observation: v[i] = floor(c[i] / width_i)
/// (wrapped dims reduced to [0, period) first), clamped to the int16 range; n = nc, nc = 0.
Observation gridCell(const TileConfig& cells, const Observation& o);

/// Maps observations to features and keeps the observations seen and their visit counts.
/// Block 1 holds structure rows: learned theta_S for tstc; for plain, seeded structure values
/// (APSST) that only initialise new exact rows and are not learned.
class Encoder {
 public:
  /// An encoder for observations of `schema`.
  Encoder(Method method, const Schema& schema, const TileConfig& tiles);
  /// The representation.
  Method method() const { return method_; }
  /// Sizes q's blocks for this method (tiles: the whole hashed table).
  void initTable(LinearQ& q) const;
  /// The key o is stored under: its grid cell (grid), else o itself.
  Observation keyOf(const Observation& o) const;
  /// Features of o for learning: a new exact observation (or tstc structure) gets a new row.
  void encode(const Observation& o, LinearQ& q, FeatureVec& out);
  /// Features of o without changing anything. Rows not yet in the table are left out and
  /// represented by their initial weight in out.bias (plain: by the seeded structure row).
  void lookup(const Observation& o, const LinearQ& q, FeatureVec& out) const;
  /// Counts a visit of the observation whose learning features are f.
  void countVisit(const FeatureVec& f);

  /// True iff o's exact observation (grid: cell; tiles: every tile of o) has been visited.
  bool known(const Observation& o) const;
  /// Visits of o's exact observation (tiles: the fewest visits among o's tiles).
  uint64_t visits(const Observation& o) const;
  /// Distinct exact observations seen (tiles: distinct tiles touched).
  size_t distinct() const;
  /// The exact observations (plain, tstc; grid: the cells; empty for tiles, acmac).
  const ObsIndex& exact() const { return exact_; }
  /// Visits of exact observation i (tiles: of tile row i).
  uint64_t visitsAt(size_t i) const { return visits_[i]; }
  /// Structure rows (block 1): the structure descriptors they stand for.
  const ObsIndex& structures() const { return structure_; }
  /// Block-1 row of exact observation i's structure, or -1 (plain without a seeded row).
  int32_t structureOf(size_t i) const { return structureOf_[i]; }

  /// Adds (or finds) the block-1 row of structure descriptor s and returns its feature id.
  uint32_t structureRow(const Observation& s, LinearQ& q);
  /// Forgets every exact observation and resets block 0 (TSTC ad hoc transfer).
  void resetExact(LinearQ& q);
  /// Restores an exact observation, given as its key (keyOf), with its visits (table files);
  /// returns its feature id.
  uint32_t restoreExact(const Observation& key, uint64_t visits, LinearQ& q);
  /// Restores the visit count of tile row i (table files).
  void restoreTileVisits(size_t i, uint64_t visits);

 private:
  // Features of the exact observation `key` (plain, tstc, grid), adding its rows if new.
  void encodeExact(const Observation& key, LinearQ& q, FeatureVec& out);

  Method method_;
  std::vector<int> ssd_;
  TileConfig tiles_;
  ObsIndex exact_;
  ObsIndex structure_;
  std::vector<uint64_t> visits_;      // per exact id (tiles: per tile row)
  std::vector<int32_t> structureOf_;  // per exact id: block-1 row or -1
  size_t touchedTiles_ = 0;
};

}  // namespace rl
