// Perception (book §6.2; docs/method.md): egocentric wall segments (ground truth or extracted from
// a laser scan), colour views c_1..c_n, point landmarks, and the noise σ (colours) and ρ
// (segments).
#pragma once

#include <random>

#include "engine/sim/percept.h"
#include "engine/sim/world.h"

namespace engine {

/// Which wall parts are reported.
enum class Visibility {
  kVisible,  ///< only the parts visible from the robot centre (occlusion by other walls)
  kAll,      ///< every wall within range, ignoring occlusion
};

/// Where the segments come from.
enum class SensorSource {
  kGroundTruth,  ///< the map walls
  kLaser,        ///< lines extracted from a simulated laser scan (book §7.5)
};

/// Split-and-merge line extraction from a laser scan (book §7.5).
struct LineExtractionConfig {
  double splitThreshold = 0.03;  ///< split a run of points when one lies farther from its chord, m
  int minPoints = 5;             ///< a line needs at least this many scan points
  double minLength = 0.1;        ///< shorter extracted lines are dropped, metres
  double mergeTolerance = 0.04;  ///< merge neighbours whose joint fit has all points within, m
  double breakAngleDeg = 5.0;    ///< adaptive break point: a gap between neighbouring points
                                 ///< wider than a wall seen at this incidence splits the scan
  double breakNoiseFactor = 3.0; ///< ... plus this many range-noise std devs
  double cornerJoin = 0.15;      ///< neighbouring lines meet at their intersection if it is
                                 ///< within this (plus their gap) of both ends, metres
  double cornerMinAngleDeg = 20.0;  ///< ... if they differ in direction by at least this
};

/// All sensor parameters (defaults of docs/method.md).
struct SensorConfig {
  double range = 10.0;          ///< d_max: colour views, landmarks and laser, metres
  double segmentRange = 10.0;   ///< walls are reported clipped to this disc, metres
  Visibility visibility = Visibility::kVisible;      ///< which wall parts are reported
  SensorSource source = SensorSource::kGroundTruth;  ///< map walls or laser-extracted lines
  double minSegmentLength = 1e-6;  ///< visible pieces shorter than this are dropped, metres

  int numColorRays = 7;         ///< n colour views
  double firstColorDeg = -90.0; ///< β_1, degrees from the heading (CCW positive)
  double colorStepDeg = 30.0;   ///< β_{i+1} - β_i, degrees
  bool colorAllRound = false;   ///< true: the n views are spread evenly over 360° from β_1
  bool pointLandmarks = true;   ///< sense point landmarks (off when nothing reads them)

  int laserBeams = 360;         ///< beams evenly over 360°, the first pointing backwards
  double laserRangeNoise = 0.0; ///< Gaussian range noise std dev, metres
  LineExtractionConfig lines;   ///< laser line extraction

  double sigma = 0.0;    ///< σ: each colour view / landmark colour replaced with this probability
  double rho = 0.0;      ///< ρ: segment endpoints moved by up to ρ·length
  double rhoSplit = 1.0; ///< split probability per segment: min(1, rhoSplit·ρ), at a random point
};

/// Angle β_i (radians, CCW from the heading) of colour view i = 0..n-1.
double colorRayAngle(const SensorConfig& config, int i);

/// Senses at the world's current robot pose into `out` (cleared first). Egocentric: x forward,
/// y left. Reuses out's buffers: no allocation once they have grown. Laser ranges are stored in
/// out.laser (beam k at angle -π + 2πk/beams; +infinity = no return within range) only in
/// laser mode.
void sense(const World& world, const SensorConfig& config, std::mt19937_64& rng, Percept& out);

/// Senses at `pose` (the robot is not moved; the robot's own disc is never seen).
void senseAt(const World& world, const Pose& pose, const SensorConfig& config,
             std::mt19937_64& rng, Percept& out);

}  // namespace engine
