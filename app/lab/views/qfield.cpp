#include "app/lab/views/qfield.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "app/lab/views/map_view.h"
#include "engine/map/free_space.h"
#include "engine/sim/world.h"
#include "rl/apsst.h"

namespace lab::views {

using engine::Vec2;

double actionDirection(const QField& field, const QCell& cell) {
  if (cell.action == engine::kActionLeft) return cell.heading + field.turn;
  if (cell.action == engine::kActionRight) return cell.heading - field.turn;
  return cell.heading;
}

namespace {

// True iff the robot disc at p touches a wall (as World::poseCollides: distance < radius).
bool discCollides(const engine::Map& map, const Vec2& p, double radius) {
  for (const engine::Wall& w : map.walls)
    if (engine::distancePointSegment(p, w.a, w.b) < radius) return true;
  return false;
}

// max Q, greedy action (lowest on ties) and whether it is tied, from Q(ω, ·).
void greedy(const double* q, int n, double& maxQ, int& action, bool& tie) {
  action = 0;
  maxQ = q[0];
  tie = false;
  for (int a = 1; a < n; ++a) {
    if (q[a] > maxQ) {
      maxQ = q[a];
      action = a;
      tie = false;
    } else if (q[a] == maxQ) {
      tie = true;
    }
  }
}

}  // namespace

namespace {

// Samples one free cell at p: the observation at each heading tried, the best visited one
// (highest max Q), and the APSST statistics of its structure.
void sampleCell(const Session& session, const QFieldConfig& config,
                const rl::ApsstResult& apsst, const Vec2& p, QCell& c) {
  const rl::Agent& agent = session.agent();
  int headings = config.bestHeading ? std::max(1, config.headings) : 1;
  std::array<double, rl::kMaxActions> q{};
  engine::Percept percept;
  rl::Observation obs, chosen;
  c.kind = CellKind::kUnknown;
  for (int h = 0; h < headings; ++h) {
    double theta = config.bestHeading ? 2.0 * engine::kPi * h / headings
                                      : engine::degToRad(config.headingDeg);
    session.perception().observeAt(engine::Pose{p.x(), p.y(), theta}, percept, obs);
    if (h == 0) {
      chosen = obs;
      c.heading = engine::wrapAngle(theta);
    }
    if (!agent.known(obs)) continue;
    agent.qValues(obs, q.data());
    double m;
    int a;
    bool tie;
    greedy(q.data(), agent.numActions(), m, a, tie);
    // The best heading is the one with the highest max Q among visited observations.
    if (c.kind != CellKind::kKnown || m > c.maxQ) {
      c.kind = CellKind::kKnown;
      c.maxQ = m;
      c.action = a;
      c.tie = tie;
      c.heading = engine::wrapAngle(theta);
      chosen = obs;
    }
  }
  if (c.kind == CellKind::kUnknown) {
    // Unvisited: the initial values (drawn hatched, not coloured).
    agent.qValues(chosen, q.data());
    greedy(q.data(), agent.numActions(), c.maxQ, c.action, c.tie);
  }
  if (const rl::StructureStats* s = apsst.lookup(chosen)) {
    c.structureKnown = true;
    c.conf = s->conf;
    c.samples = s->samples;
    c.cert = rl::certainty(*s, *config.sitsa);
  }
}

// Extremes and the colour-map percentiles of max Q over the known cells (nearest rank).
void summarise(QField& field) {
  std::vector<double> values;
  for (const QCell& c : field.cells)
    if (c.kind == CellKind::kKnown) values.push_back(c.maxQ);
    else if (c.kind == CellKind::kUnknown) ++field.unknown;
  field.known = static_cast<int>(values.size());
  if (values.empty()) return;
  std::sort(values.begin(), values.end());
  auto rank = [&](double share) {
    return values[std::min(values.size() - 1,
                           static_cast<size_t>(share * static_cast<double>(values.size() - 1)))];
  };
  double p = std::clamp(field.config.colorPercentile, 0.0, 49.0) / 100.0;
  field.qMin = values.front();
  field.qMax = values.back();
  field.colorLow = rank(p);
  field.colorHigh = rank(1.0 - p);
}

}  // namespace

void sampleQField(const Session& session, const QFieldConfig& config, QField& field) {
  const engine::Map& map = session.map();
  field = QField{};
  field.config = config;
  field.config.cell = config.cell > 0.0 ? config.cell : 0.25;
  if (!field.config.sitsa) field.config.sitsa = session.config().sitsa;
  field.turn = engine::degToRad(session.config().motion.turnDeg);
  double cell = field.config.cell;
  Vec2 lo, hi;
  mapBounds(map, lo, hi);
  field.origin = lo;
  field.cols = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)));
  field.rows = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)));
  field.cells.assign(static_cast<size_t>(field.cols) * static_cast<size_t>(field.rows), QCell{});

  double radius = map.robot.radius;
  // A free-space grid finer than the field: it only decides reachability from the goals.
  engine::FreeSpace free(map, std::min(0.05, 0.5 * cell), radius);
  rl::ApsstResult apsst = rl::sitsaStatistics(session.agent(), *field.config.sitsa);
  field.hasStructure = !apsst.structures.empty();
  for (int j = 0; j < field.rows; ++j)
    for (int i = 0; i < field.cols; ++i) {
      QCell& c = field.cells[static_cast<size_t>(i + j * field.cols)];
      Vec2 p = field.center(i, j);
      if (discCollides(map, p, radius)) continue;  // kBlocked
      if (!free.isFree(p))
        c.kind = CellKind::kUnreachable;
      else
        sampleCell(session, field.config, apsst, p, c);
    }
  summarise(field);
}

const QField& QFieldCache::get(const Session& session, const QFieldConfig& config) {
  const rl::Agent& agent = session.agent();
  const QFieldConfig& c = field_.config;
  bool same = valid_ && session_ == &session && agent_ == &agent &&
              agentEpisodes_ == agent.episodes() &&
              agentObservations_ == agent.distinctObservations() && c.cell == config.cell &&
              c.bestHeading == config.bestHeading && c.headings == config.headings &&
              c.headingDeg == config.headingDeg &&
              c.sitsa == config.sitsa.value_or(session.config().sitsa) &&
              c.colorPercentile == config.colorPercentile;
  if (!same) {
    sampleQField(session, config, field_);
    valid_ = true;
    session_ = &session;
    agent_ = &agent;
    agentEpisodes_ = agent.episodes();
    agentObservations_ = agent.distinctObservations();
    ++samplings_;
  }
  return field_;
}

}  // namespace lab::views
