#include "rl/encoder.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace rl {

const std::vector<Named<Method>>& methodNames() {
  static const std::vector<Named<Method>> kNames = {{Method::kTstc, "tstc"},
                                                    {Method::kPlain, "plain"},
                                                    {Method::kTiles, "tiles"},
                                                    {Method::kAcmac, "acmac"},
                                                    {Method::kGrid, "grid"}};
  return kNames;
}

Observation gridCell(const TileConfig& cells, const Observation& o) {
  Observation key;
  key.n = o.nc;
  for (int i = 0; i < o.nc; ++i) {
    const auto d = static_cast<size_t>(i);
    double v = o.c[d];
    const double period = cells.periods[d];
    if (period > 0.0) {
      v = std::fmod(v, period);
      if (v < 0.0) v += period;
    }
    double cell = std::floor(v / cells.widths[d]);
    // A wrapped value that rounds up to the period belongs to cell 0.
    if (period > 0.0 && cell >= std::round(period / cells.widths[d])) cell = 0.0;
    constexpr double kLo = std::numeric_limits<int16_t>::min();
    constexpr double kHi = std::numeric_limits<int16_t>::max();
    key.v[d] = static_cast<int16_t>(std::isnan(cell) ? 0.0 : std::clamp(cell, kLo, kHi));
  }
  return key;
}

Encoder::Encoder(Method method, const Schema& schema, const TileConfig& tiles)
    : method_(method), ssd_(schema.structureDims), tiles_(tiles) {
  if (hashedTiles(method_)) visits_.assign(size_t{1} << tiles_.log2Size, 0);
}

void Encoder::initTable(LinearQ& q) const {
  q.resetBlock(0, hashedTiles(method_) ? size_t{1} << tiles_.log2Size : 0);
  q.resetBlock(1, 0);
}

Observation Encoder::keyOf(const Observation& o) const {
  return method_ == Method::kGrid ? gridCell(tiles_, o) : o;
}

void Encoder::encode(const Observation& o, LinearQ& q, FeatureVec& out) {
  out.count = 0;
  out.bias = 0.0;
  out.scale = 1.0;
  if (hashedTiles(method_)) {
    out.count = tileIndices(tiles_, o.c.data(), o.nc, out.id.data());
    if (method_ == Method::kAcmac) out.scale = 1.0 / out.count;
    return;
  }
  if (method_ == Method::kGrid) {
    encodeExact(gridCell(tiles_, o), q, out);
    return;
  }
  encodeExact(o, q, out);
}

void Encoder::encodeExact(const Observation& key, LinearQ& q, FeatureVec& out) {
  bool isNew = false;
  const int32_t id = exact_.insert(key, &isNew);
  if (isNew) {
    const uint32_t f = q.addRow(0);
    assert(featureRow(f) == static_cast<uint32_t>(id));
    visits_.push_back(0);
    // tstc: the structure row always exists; plain: only a seeded (APSST) one; grid: none.
    int32_t sid = -1;
    if (method_ == Method::kTstc) {
      sid = static_cast<int32_t>(featureRow(structureRow(projectDims(key, ssd_), q)));
    } else if (method_ == Method::kPlain) {
      sid = structure_.find(projectDims(key, ssd_));
      if (sid >= 0) {
        const double* seed = q.row(featureId(1, static_cast<uint32_t>(sid)));
        double* w = q.row(f);
        for (int a = 0; a < q.numActions(); ++a) w[a] += seed[a];
      }
    }
    structureOf_.push_back(sid);
  }
  out.push(featureId(0, static_cast<uint32_t>(id)));
  if (method_ == Method::kTstc)
    out.push(featureId(1, static_cast<uint32_t>(structureOf_[static_cast<size_t>(id)])));
}

void Encoder::lookup(const Observation& o, const LinearQ& q, FeatureVec& out) const {
  out.count = 0;
  out.bias = 0.0;
  out.scale = 1.0;
  if (hashedTiles(method_)) {
    out.count = tileIndices(tiles_, o.c.data(), o.nc, out.id.data());
    if (method_ == Method::kAcmac) out.scale = 1.0 / out.count;
    return;
  }
  const Observation key = keyOf(o);
  const int32_t id = exact_.find(key);
  if (id >= 0) {
    out.push(featureId(0, static_cast<uint32_t>(id)));
    if (method_ == Method::kTstc)
      out.push(featureId(1, static_cast<uint32_t>(structureOf_[static_cast<size_t>(id)])));
    return;
  }
  // Unseen: what a new row would start with.
  out.bias = q.initialWeight(0);
  if (method_ == Method::kGrid) return;
  const int32_t sid = structure_.find(projectDims(key, ssd_));
  if (sid >= 0) {
    out.push(featureId(1, static_cast<uint32_t>(sid)));
  } else if (method_ == Method::kTstc) {
    out.bias += q.initialWeight(1);
  }
}

void Encoder::countVisit(const FeatureVec& f) {
  if (!hashedTiles(method_)) {
    ++visits_[featureRow(f.id[0])];
    return;
  }
  for (int k = 0; k < f.count; ++k) {
    uint64_t& v = visits_[featureRow(f.id[static_cast<size_t>(k)])];
    if (v++ == 0) ++touchedTiles_;
  }
}

bool Encoder::known(const Observation& o) const { return visits(o) > 0; }

uint64_t Encoder::visits(const Observation& o) const {
  if (!hashedTiles(method_)) {
    const int32_t id = exact_.find(keyOf(o));
    return id < 0 ? 0 : visits_[static_cast<size_t>(id)];
  }
  std::array<uint32_t, kMaxActiveFeatures> ids{};
  const int n = tileIndices(tiles_, o.c.data(), o.nc, ids.data());
  uint64_t fewest = std::numeric_limits<uint64_t>::max();
  for (int k = 0; k < n; ++k) fewest = std::min(fewest, visits_[ids[static_cast<size_t>(k)]]);
  return fewest;
}

size_t Encoder::distinct() const { return hashedTiles(method_) ? touchedTiles_ : exact_.size(); }

uint32_t Encoder::structureRow(const Observation& s, LinearQ& q) {
  bool isNew = false;
  const int32_t sid = structure_.insert(s, &isNew);
  if (isNew) {
    const uint32_t f = q.addRow(1);
    assert(featureRow(f) == static_cast<uint32_t>(sid));
    (void)f;
  }
  return featureId(1, static_cast<uint32_t>(sid));
}

void Encoder::resetExact(LinearQ& q) {
  exact_.clear();
  structureOf_.clear();
  if (hashedTiles(method_)) {
    std::fill(visits_.begin(), visits_.end(), 0);
    touchedTiles_ = 0;
    q.resetBlock(0, visits_.size());
  } else {
    visits_.clear();
    q.resetBlock(0, 0);
  }
}

uint32_t Encoder::restoreExact(const Observation& key, uint64_t visits, LinearQ& q) {
  FeatureVec f;
  encodeExact(key, q, f);
  visits_[featureRow(f.id[0])] = visits;
  return f.id[0];
}

void Encoder::restoreTileVisits(size_t i, uint64_t visits) {
  if (visits_[i] == 0 && visits > 0) ++touchedTiles_;
  visits_[i] = visits;
}

}  // namespace rl
