// Observers ψ: percept -> observation (book §6.2-6.4, §7.2; docs/method.md). le-RLPR, RLPR alone,
// task space (colour views) alone, point landmarks with RLPR, and the metric (x, y, θ) baseline.
#pragma once

#include <array>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "rl/names.h"
#include "rl/observation.h"
#include "rl/percept.h"
#include "rl/rlpr.h"

namespace rl {

/// Most landmark colours C an observer accepts (rlpr-map palettes hold at most 15).
inline constexpr int kMaxColors = 15;

/// Settings of every observer (defaults of docs/method.md).
struct ObserverConfig {
  RlprConfig rlpr;                             ///< structure space ψ_S
  int colors = 7;                              ///< C: landmark colours 1..C, 0 = none
  int views = 7;                               ///< n: colour views c_1..c_n
  double viewFirst = -std::numbers::pi / 2.0;  ///< β_1, radians CCW from heading (c_1 right)
  double viewStep = std::numbers::pi / 6.0;    ///< β_{i+1} − β_i, radians
  int sectors = 4;                             ///< point-landmark sectors L_i
  int lMax = 1;                                ///< landmarks kept per sector, nearest first
};

/// A region of the RLPR grid as the views draw it, robot frame.
struct RegionShape {
  std::vector<Vec2> polygon;  ///< convex, counter-clockwise, cut at the RLPR range
  bool occupied = false;      ///< τ̄̄ (or τ̄̄′) of the region
  int count = 0;              ///< τ̄: segments overlapping the region
  std::string label;          ///< "R1" .. "R13"
};

/// One colour view c_i as drawn: its direction and value.
struct ColorRay {
  double angle = 0.0;  ///< β_i, radians CCW from heading
  int color = 0;       ///< c_i, 0 = plain wall or nothing
};

/// One landmark sector L_i: the bearings [from, to) it covers, radians CCW from heading.
struct LandmarkSector {
  double from = 0.0;
  double to = 0.0;
};

/// A landmark an observer selected into a sector slot.
struct SelectedLandmark {
  int sector = 0;  ///< 0-based sector index
  int slot = 0;    ///< 0-based rank within the sector (nearest first)
  Landmark landmark;
};

/// What the views draw for an observer, in the robot frame.
struct ObserverGeometry {
  double rlprRange = 0.0;  ///< radius the regions are cut at, metres (0 without RLPR)
  std::vector<RegionShape> regions;
  std::vector<ColorRay> rays;
  std::vector<LandmarkSector> sectors;
  std::vector<SelectedLandmark> landmarks;

  /// Empties all lists.
  void clear();
};

/// The parts of a percept an observer reads, so that sensing can skip the rest.
struct PerceptNeeds {
  double segmentRange = 0.0;  ///< walls are read within this distance of the robot, m (0: none)
  bool colors = false;        ///< colour views c_1..c_n
  bool landmarks = false;     ///< point landmarks
};

/// An observation function ψ. observe() runs per step and neither allocates nor fails.
class Observer {
 public:
  virtual ~Observer();
  /// Schema of the observations (names, p^max, tsd, ssd).
  virtual const Schema& schema() const = 0;
  /// ψ(percept) into out. Allocation-free.
  virtual void observe(const Percept& percept, Observation& out) const = 0;
  /// What the views draw for this percept (may allocate).
  virtual void geometry(const Percept& percept, ObserverGeometry& out) const = 0;
  /// Factory name: "le-rlpr", "rlpr", "task-space", "point-landmarks", "metric".
  virtual std::string name() const = 0;
  /// What observe() reads of a percept (the absolute pose is always there).
  virtual PerceptNeeds needs() const = 0;
};

/// ψ_S only: the RLPR bits (dims "R1".."R13", fewer for the variants); all structure space.
class RlprObserver : public Observer {
 public:
  explicit RlprObserver(const RlprConfig& config);
  const Schema& schema() const override { return schema_; }
  void observe(const Percept& percept, Observation& out) const override;
  void geometry(const Percept& percept, ObserverGeometry& out) const override;
  std::string name() const override { return "rlpr"; }
  PerceptNeeds needs() const override;

 private:
  RlprConfig config_;
  RlprGrid grid_;
  Schema schema_;
  std::vector<std::vector<Vec2>> polygons_;
};

/// ψ_T only, the task-space-only baseline (7.2.5): colour views c_1..c_n (dims "c1".."cn",
/// values 0..C). Missing views read 0, extra ones are ignored.
class ColorViewObserver : public Observer {
 public:
  explicit ColorViewObserver(const ObserverConfig& config);
  const Schema& schema() const override { return schema_; }
  void observe(const Percept& percept, Observation& out) const override;
  void geometry(const Percept& percept, ObserverGeometry& out) const override;
  std::string name() const override { return "task-space"; }
  PerceptNeeds needs() const override;

 private:
  ObserverConfig config_;
  Schema schema_;
};

/// le-RLPR (6.4): ψ = (c_1..c_n, RLPR bits); tsd = the colour dims, ssd = the RLPR dims.
class LeRlprObserver : public Observer {
 public:
  explicit LeRlprObserver(const ObserverConfig& config);
  const Schema& schema() const override { return schema_; }
  void observe(const Percept& percept, Observation& out) const override;
  void geometry(const Percept& percept, ObserverGeometry& out) const override;
  std::string name() const override { return "le-rlpr"; }
  PerceptNeeds needs() const override;

 private:
  ObserverConfig config_;
  RlprGrid grid_;
  Schema schema_;
  std::vector<std::vector<Vec2>> polygons_;
};

/// Point landmarks (6.2.3) with RLPR as structure space. The plane around the robot is split
/// into S sectors of equal width; sector L_1 is centred on the heading and the others follow
/// counter-clockwise (S = 4: front, left, back, right). A bearing on a border belongs to the
/// sector counter-clockwise of it. Each sector holds the colours (1..C) of its l_max nearest
/// landmarks, nearest first (ties: lower id first), 0 for an empty slot. Colours, not ids: they
/// share the alphabet and the noise σ of the colour views and keep p^max = C independent of
/// the map. Dims "L1".."LS" for l_max = 1, else "L1.1", "L1.2", …; then the RLPR dims.
class PointLandmarkObserver : public Observer {
 public:
  explicit PointLandmarkObserver(const ObserverConfig& config);
  const Schema& schema() const override { return schema_; }
  void observe(const Percept& percept, Observation& out) const override;
  void geometry(const Percept& percept, ObserverGeometry& out) const override;
  std::string name() const override { return "point-landmarks"; }
  PerceptNeeds needs() const override;
  /// Sector index 0..S−1 of a bearing (radians CCW from heading, any range).
  int sectorOf(double bearing) const;

 private:
  // Landmarks chosen per sector slot (index sector * lMax + slot), nearest first.
  struct Selection {
    std::array<const Landmark*, kMaxDims> slot{};
  };
  void select(const Percept& percept, Selection& sel) const;

  ObserverConfig config_;
  RlprGrid grid_;
  Schema schema_;
  std::vector<std::vector<Vec2>> polygons_;
};

/// The "original MDP" baseline: continuous (x, y, θ) of the absolute pose in c (nc = 3, n = 0).
class MetricObserver : public Observer {
 public:
  MetricObserver();
  const Schema& schema() const override { return schema_; }
  void observe(const Percept& percept, Observation& out) const override;
  void geometry(const Percept& percept, ObserverGeometry& out) const override;
  std::string name() const override { return "metric"; }
  PerceptNeeds needs() const override;

 private:
  Schema schema_;
};

/// The observers a run can perceive with (a configuration's repr).
enum class ObserverKind { kLeRlpr, kRlpr, kTaskSpace, kPointLandmarks, kMetric };

/// Name table of the observers, in documentation order.
const std::vector<Named<ObserverKind>>& observerKindNames();

/// The name of an observer (observerKindNames()).
inline const char* observerName(ObserverKind kind) { return nameOf(observerKindNames(), kind); }

/// The observer names makeObserver accepts, in documentation order.
const std::vector<std::string>& observerNames();

/// Checks an observer config; returns "" or a message naming the offending field.
std::string validateObserverConfig(ObserverKind kind, const ObserverConfig& config);

/// Builds the observer of `kind`. On an invalid config returns nullptr and sets error.
std::unique_ptr<Observer> makeObserver(ObserverKind kind, const ObserverConfig& config,
                                       std::string& error);

/// Builds the observer called `name` (see observerNames()). On an unknown name or an invalid
/// config returns nullptr and sets error (an unknown name lists the valid ones).
std::unique_ptr<Observer> makeObserver(const std::string& name, const ObserverConfig& config,
                                       std::string& error);

}  // namespace rl
