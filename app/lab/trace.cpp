#include "app/lab/trace.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "engine/geom/geometry.h"
#include "rl/obs_index.h"

namespace lab {

void TraceCounts::add(const TraceCounts& o) {
  decisions += o.decisions;
  turns += o.turns;
  unseen += o.unseen;
  rare += o.rare;
  ties += o.ties;
  open += o.open;
  openTurns += o.openTurns;
  taskOverrides += o.taskOverrides;
  revisits += o.revisits;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

Tracer::Tracer(const Session& session, std::ostream* csv) : session_(session), csv_(csv) {
  const rl::Schema& schema = session.agent().schema();
  for (int d : schema.structureDims)
    for (const char* name : {"R9", "R10", "R11", "R12", "R13"})
      if (schema.names[static_cast<size_t>(d)] == name) nearDims_.push_back(d);
  if (csv_)
    *csv_ << "start,step,x,y,theta_deg,action,duration,q_forward,q_left,q_right,qs_forward,"
             "qs_left,qs_right,ties,visits,structure,colors,revisit,outcome\n";
}

EvalStepFn Tracer::callback() {
  return [this](const EvalStep& s) { onStep(s); };
}

namespace {

// The values of dims as one digit string ("0110…"; ⊥ as '_', values above 9 as letters).
std::string digits(const rl::Observation& o, const std::vector<int>& dims) {
  std::string out;
  for (int d : dims) {
    const int v = o.v[static_cast<size_t>(d)];
    out += v < 0 ? '_' : v < 10 ? static_cast<char>('0' + v) : static_cast<char>('a' + v - 10);
  }
  return out;
}

// Cell and heading bin of a pose, packed into one key.
uint64_t cellKey(const engine::Pose& p) {
  const auto cx = static_cast<int64_t>(std::floor(p.x / kRevisitCell));
  const auto cy = static_cast<int64_t>(std::floor(p.y / kRevisitCell));
  const double deg = engine::radToDeg(engine::wrapAngle(p.theta)) + 180.0;
  const auto h = static_cast<int64_t>(std::floor(deg / kRevisitHeadingDeg));
  return (static_cast<uint64_t>(cx & 0xFFFFF) << 40) | (static_cast<uint64_t>(cy & 0xFFFFF) << 20) |
         static_cast<uint64_t>(h & 0xFFFFF);
}

}  // namespace

void Tracer::onStep(const EvalStep& s) {
  const rl::Agent& agent = session_.agent();
  const rl::Schema& schema = agent.schema();
  const rl::Observation& o = *s.observation;
  const int n = agent.numActions();
  double q[rl::kMaxActions] = {};
  agent.qValues(o, q);
  // The structure part theta_S[ssd(o)] (TSTC); zero for other methods and unseen structures.
  double qs[rl::kMaxActions] = {};
  if (agent.method() == rl::Method::kTstc) {
    const int32_t sid = agent.encoder().structures().find(rl::projectDims(o, schema.structureDims));
    if (sid >= 0) {
      const double* w = agent.table().row(rl::featureId(1, static_cast<uint32_t>(sid)));
      std::copy(w, w + n, qs);
    }
  }
  const double best = *std::max_element(q, q + n);
  const int ties = static_cast<int>(std::count(q, q + n, best));
  const uint64_t visits = agent.visits(o);
  const int structureBest = static_cast<int>(std::max_element(qs, qs + n) - qs);
  bool open = !nearDims_.empty();
  for (int d : nearDims_) open = open && o.v[static_cast<size_t>(d)] == 0;

  if (s.step == 0) {
    episode_ = TraceCounts{};
    cells_.clear();
    shortest_ = session_.evaluator().shortestPathToGoal(s.before);
    travelled_ = 0.0;
  }
  travelled_ += s.travelled;
  const bool revisit = !cells_.insert(cellKey(s.before)).second;
  const bool turn = s.action != 0;
  TraceCounts& c = episode_;
  ++c.decisions;
  c.turns += turn;
  c.unseen += visits == 0;
  c.rare += visits > 0 && visits < kRareVisits;
  c.ties += ties > 1;
  c.open += open;
  c.openTurns += open && turn;
  c.taskOverrides += agent.method() == rl::Method::kTstc && s.action != structureBest;
  c.revisits += revisit;

  const char* outcome = s.goal ? "goal" : s.collision ? "collision" : s.timeout ? "timeout" : "";
  if (csv_) {
    char buf[320];
    std::snprintf(buf, sizeof buf, "%zu,%d,%.3f,%.3f,%.1f,%d,%d", s.start, s.step, s.before.x,
                  s.before.y, engine::radToDeg(s.before.theta), s.action, s.duration);
    *csv_ << buf;
    for (int a = 0; a < 3; ++a) {
      std::snprintf(buf, sizeof buf, ",%.4f", a < n ? q[a] : 0.0);
      *csv_ << buf;
    }
    for (int a = 0; a < 3; ++a) {
      std::snprintf(buf, sizeof buf, ",%.4f", a < n ? qs[a] : 0.0);
      *csv_ << buf;
    }
    *csv_ << ',' << ties << ',' << visits << ',' << digits(o, schema.structureDims) << ','
          << digits(o, schema.taskDims) << ',' << (revisit ? 1 : 0) << ',' << outcome << '\n';
  }
  if (*outcome) {
    ++summary_.episodes;
    summary_.all.add(c);
    if (s.goal) {
      ++summary_.successes;
      summary_.successful.add(c);
      // Rated as EvalRecord::meanPathRatio rates it (no ratio for a start inside the goal).
      if (shortest_ > 0.0 && std::isfinite(shortest_))
        summary_.pathRatios.push_back(travelled_ / shortest_);
    }
  }
}

}  // namespace lab
