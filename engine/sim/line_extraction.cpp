// Split-and-merge (book §7.5): the scan is cut into clusters at break points (missing returns,
// depth jumps); each cluster is split recursively at the point farthest from the chord of its
// ends until every run lies within the split threshold; neighbouring runs whose joint
// least-squares fit stays within the merge tolerance are merged; each run becomes the part of its
// fitted line between the projections of its first and last points; neighbouring lines that
// meet at a corner are joined at their intersection.
#include "engine/sim/line_extraction.h"

#include <cmath>

namespace engine {

LineFit fitLine(const std::vector<Vec2>& points, int first, int last) {
  const int n = static_cast<int>(points.size());
  auto at = [&](int v) -> const Vec2& { return points[static_cast<size_t>(v % n)]; };
  LineFit fit;
  const int count = last - first + 1;
  Vec2 c = Vec2::Zero();
  for (int v = first; v <= last; ++v) c += at(v);
  c /= static_cast<double>(count);
  // Orthogonal regression: the principal axis of the scatter matrix.
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (int v = first; v <= last; ++v) {
    Vec2 d = at(v) - c;
    sxx += d.x() * d.x();
    sxy += d.x() * d.y();
    syy += d.y() * d.y();
  }
  double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  fit.centroid = c;
  fit.direction = Vec2(std::cos(angle), std::sin(angle));
  Vec2 normal(-fit.direction.y(), fit.direction.x());
  for (int v = first; v <= last; ++v)
    fit.maxResidual = std::max(fit.maxResidual, std::abs(normal.dot(at(v) - c)));
  return fit;
}

namespace {

class Extractor {
 public:
  Extractor(const std::vector<Vec2>& points, double step, double noise,
            const LineExtractionConfig& config, std::vector<SeenSegment>& out)
      : points_(points), n_(static_cast<int>(points.size())), step_(step), noise_(noise),
        config_(config), out_(out) {}

  void run(bool cyclic) {
    if (n_ < 2) return;
    bool seam = false;
    if (cyclic) {
      // Start right after a break so that no cluster straddles the end of the array.
      int b = 0;
      while (b < n_ && !breakAfter(b)) ++b;
      if (b < n_) start_ = (b + 1) % n_;
      // No break at all: the scan is one closed polyline. Start at its farthest point, which is
      // a vertex (range is convex along a straight wall), so the seam falls on a corner.
      seam = (b == n_);
      if (seam) {
        for (int k = 1; k < n_; ++k)
          if (points_[static_cast<size_t>(k)].squaredNorm() >
              points_[static_cast<size_t>(start_)].squaredNorm())
            start_ = k;
      }
    }
    int first = 0;
    for (int v = 0; v < n_; ++v) {
      if (v == n_ - 1 || breakAfter(v)) {
        cluster(first, v, seam);
        first = v + 1;
      }
    }
  }

 private:
  const Vec2& at(int v) const { return points_[static_cast<size_t>((start_ + v) % n_)]; }
  int beam(int v) const { return start_ + v; }

  // Adaptive break point between virtual indices v and v + 1.
  bool breakAfter(int v) const {
    const Vec2& p = at(v);
    const Vec2& q = at(v + 1);
    if (!p.allFinite() || !q.allFinite()) return true;
    double lambda = degToRad(config_.breakAngleDeg);
    if (lambda <= step_) return false;
    double r = std::min(p.norm(), q.norm());
    double dMax =
        r * std::sin(step_) / std::sin(lambda - step_) + config_.breakNoiseFactor * noise_;
    return (q - p).norm() > dMax;
  }

  // One run of neighbouring returns [i, j]; `seam`: it is the whole cyclic scan.
  void cluster(int i, int j, bool seam) {
    if (!at(i).allFinite() || j - i + 1 < config_.minPoints) return;
    pendI_ = -1;
    firstI_ = -1;
    clusterOut_ = out_.size();
    split(i, j);
    flush();
    if (seam) mergeSeam();
    joinCorners(seam);
  }

  void split(int i, int j) {
    if (j - i + 1 < config_.minPoints) return;
    const Vec2& a = at(i);
    Vec2 d = at(j) - a;
    double len = d.norm();
    int k = -1;
    double worst = 0.0;
    for (int v = i + 1; v < j; ++v) {
      double dist = len > 0.0 ? std::abs(cross(d, at(v) - a)) / len : (at(v) - a).norm();
      if (dist > worst) {
        worst = dist;
        k = v;
      }
    }
    if (k >= 0 && worst > config_.splitThreshold) {
      split(i, k);
      split(k, j);
    } else {
      accept(i, j);
    }
  }

  // A run within the split threshold: merge with the pending one or start a new line.
  void accept(int i, int j) {
    if (pendI_ >= 0 &&
        fitLine(points_, beam(pendI_), beam(j)).maxResidual <= config_.mergeTolerance) {
      pendJ_ = j;
      return;
    }
    flush();
    pendI_ = i;
    pendJ_ = j;
  }

  void flush() {
    if (pendI_ < 0) return;
    SeenSegment s;
    if (lineOf(pendI_, pendJ_, s)) {
      if (firstI_ < 0) {
        firstI_ = pendI_;
        firstJ_ = pendJ_;
      }
      lastI_ = pendI_;
      lastJ_ = pendJ_;
      out_.push_back(s);
    }
    pendI_ = -1;
  }

  // The fitted line of [i, j] between the projections of its end points; false if too short.
  bool lineOf(int i, int j, SeenSegment& s) const {
    LineFit f = fitLine(points_, beam(i), beam(j));
    s.a = f.centroid + f.direction * f.direction.dot(at(i) - f.centroid);
    s.b = f.centroid + f.direction * f.direction.dot(at(j) - f.centroid);
    s.color = 0;
    s.wall = -1;
    return (s.b - s.a).norm() >= config_.minLength;
  }

  // A full scan without breaks: the first and the last line may be one wall cut by the seam.
  void mergeSeam() {
    size_t lines = out_.size() - clusterOut_;
    if (lines < 2 || firstI_ != 0 || lastJ_ != n_ - 1) return;
    if (fitLine(points_, beam(lastI_), beam(n_ + firstJ_)).maxResidual > config_.mergeTolerance)
      return;
    SeenSegment s;
    if (!lineOf(lastI_, n_ + firstJ_, s)) return;
    out_[clusterOut_] = s;
    out_.pop_back();
  }

  void joinCorners(bool seam) {
    size_t end = out_.size();
    for (size_t k = clusterOut_; k + 1 < end; ++k) join(out_[k], out_[k + 1]);
    if (seam && end - clusterOut_ >= 3) join(out_[end - 1], out_[clusterOut_]);
  }

  // Moves s.b and t.a to the intersection of their lines. Neighbours in a cluster are one
  // continuous polyline, so they meet at a corner between them; at grazing incidence that corner
  // may be far from both ends, hence the gap term.
  void join(SeenSegment& s, SeenSegment& t) const {
    Vec2 ds = (s.b - s.a).normalized(), dt = (t.b - t.a).normalized();
    double c = cross(ds, dt);
    if (std::abs(c) < std::sin(degToRad(config_.cornerMinAngleDeg))) return;
    Vec2 x = s.a + ds * (cross(t.a - s.a, dt) / c);
    double reach = config_.cornerJoin + (s.b - t.a).norm();
    if ((x - s.b).norm() > reach || (x - t.a).norm() > reach) return;
    s.b = x;
    t.a = x;
  }

  const std::vector<Vec2>& points_;
  int n_;
  double step_;
  double noise_;
  const LineExtractionConfig& config_;
  std::vector<SeenSegment>& out_;
  int start_ = 0;
  int pendI_ = -1, pendJ_ = -1;
  int firstI_ = -1, firstJ_ = -1;
  int lastI_ = -1, lastJ_ = -1;
  size_t clusterOut_ = 0;
};

}  // namespace

void extractLines(const std::vector<Vec2>& points, double step, double rangeNoise,
                  const LineExtractionConfig& config, bool cyclic,
                  std::vector<SeenSegment>& out) {
  Extractor(points, step, rangeNoise, config, out).run(cyclic);
}

}  // namespace engine
