#include "rl/table_io.h"

#include <bit>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "rl/byte_io.h"
#include "rl/encoder.h"

namespace rl {

// Friend of Agent: the loader restores its tables.
struct AgentFileAccess {
  static Encoder& encoder(Agent& a) { return a.encoder_; }
  static LinearQ& table(Agent& a) { return a.q_; }
  static void setEpisodes(Agent& a, int episodes) {
    a.episodes_ = episodes;
    a.epsilon_ = scheduledEpsilon(a.config_.epsilonSchedule, a.config_.epsilon, episodes);
  }
};

namespace {

constexpr char kMagic[8] = {'R', 'L', 'P', 'R', 'T', 'A', 'B', '\x1a'};
constexpr size_t kHeaderBytes = sizeof(kMagic) + 4 + 8;  // magic, format version, file size
constexpr size_t kChecksumBytes = 8;

uint64_t fnv1a(const char* p, size_t n) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<uint8_t>(p[i]);
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string join(const std::vector<int>& v) {
  std::string s = "{";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) s += ',';
    s += std::to_string(v[i]);
  }
  s += '}';
  return s;
}

void writeSchema(ByteWriter& w, const Schema& s) {
  w.u32(static_cast<uint32_t>(s.names.size()));
  for (size_t i = 0; i < s.names.size(); ++i) {
    w.str(s.names[i]);
    w.i32(i < s.maxValues.size() ? s.maxValues[i] : 0);
  }
  w.ints(s.taskDims);
  w.ints(s.structureDims);
  w.u32(static_cast<uint32_t>(s.continuousNames.size()));
  for (const std::string& n : s.continuousNames) w.str(n);
}

Schema readSchema(ByteReader& r) {
  Schema s;
  const uint32_t dims = r.u32("schema dimension count");
  if (dims > static_cast<uint32_t>(kMaxDims)) r.fail("schema: too many dimensions");
  for (uint32_t i = 0; i < dims && r.error.empty(); ++i) {
    s.names.push_back(r.str("schema dimension name"));
    s.maxValues.push_back(r.i32("schema max value"));
  }
  s.taskDims = r.ints("schema taskDims");
  s.structureDims = r.ints("schema structureDims");
  const uint32_t nc = r.u32("schema continuous count");
  if (nc > static_cast<uint32_t>(kMaxContinuous)) r.fail("schema: too many continuous dimensions");
  for (uint32_t i = 0; i < nc && r.error.empty(); ++i)
    s.continuousNames.push_back(r.str("schema continuous name"));
  return s;
}

// Reads a name of `table` into `out`; an unknown name fails the reader naming `what`.
template <class E>
void readNamed(ByteReader& r, const std::vector<Named<E>>& table, const char* what, E& out) {
  const std::string name = r.str(what);
  if (r.error.empty() && !parseNamed(table, name, out))
    r.fail(std::string(what) + ": unknown name '" + name + "'");
}

void writeConfig(ByteWriter& w, const AgentConfig& c) {
  w.str(methodName(c.method));
  w.str(learnerName(c.learner));
  for (double x : {c.alpha, c.gamma, c.lambda, c.epsilon, c.q0, c.traceCutoff}) w.f64(x);
  w.f64(c.advantage);
  w.f64(c.structureStep);
  w.str(nameOf(epsilonKindNames(), c.epsilonSchedule.kind));
  w.f64(c.epsilonSchedule.floor);
  w.i32(c.epsilonSchedule.episodes);
  w.f64(c.epsilonSchedule.rate);
  w.i32(c.tiles.numTilings);
  for (double x : c.tiles.widths) w.f64(x);
  for (double x : c.tiles.periods) w.f64(x);
  w.i32(c.tiles.log2Size);
}

AgentConfig readConfig(ByteReader& r, uint32_t format) {
  AgentConfig c;
  readNamed(r, methodNames(), "method", c.method);
  readNamed(r, learnerNames(), "learner", c.learner);
  for (double* x : {&c.alpha, &c.gamma, &c.lambda, &c.epsilon, &c.q0, &c.traceCutoff})
    *x = r.f64("learning parameters");
  if (format >= 2) {
    c.advantage = r.f64("advantage");
    c.structureStep = r.f64("structure step");
  }
  readNamed(r, epsilonKindNames(), "epsilon schedule", c.epsilonSchedule.kind);
  c.epsilonSchedule.floor = r.f64("epsilon schedule");
  c.epsilonSchedule.episodes = r.i32("epsilon schedule");
  c.epsilonSchedule.rate = r.f64("epsilon schedule");
  c.tiles.numTilings = r.i32("tile config");
  for (double& x : c.tiles.widths) x = r.f64("tile config");
  for (double& x : c.tiles.periods) x = r.f64("tile config");
  c.tiles.log2Size = r.i32("tile config");
  return c;
}

bool readWholeFile(const std::string& path, std::string& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    error = path + (std::filesystem::exists(path, ec) ? ": cannot be read" : ": no such file");
    return false;
  }
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) {
    error = path + ": read error";
    return false;
  }
  return true;
}

// Checks magic, format version, size and checksum; on success r covers the checked payload.
bool checkEnvelope(const std::string& bytes, ByteReader& r, uint32_t& format) {
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    const bool prefix = !bytes.empty() && bytes.size() < sizeof(kMagic) &&
                        std::memcmp(bytes.data(), kMagic, bytes.size()) == 0;
    r.error = prefix ? "truncated: " + std::to_string(bytes.size()) + " bytes, no complete header"
                     : "not an rlpr-lab table file (bad magic)";
    return false;
  }
  r.end = bytes.size();
  r.pos = sizeof(kMagic);
  if (bytes.size() < kHeaderBytes + kChecksumBytes) {
    r.error = "truncated: " + std::to_string(bytes.size()) + " bytes, no complete header";
    return false;
  }
  format = r.u32("format version");
  if (format < 1 || format > kTableFormatVersion) {
    r.error = "unsupported table format version " + std::to_string(format) +
              " (this build reads 1 to " + std::to_string(kTableFormatVersion) + ")";
    return false;
  }
  const uint64_t size = r.u64("file size");
  if (bytes.size() < size) {
    r.error =
        "truncated: " + std::to_string(bytes.size()) + " of " + std::to_string(size) + " bytes";
    return false;
  }
  if (bytes.size() > size) {
    r.error = std::to_string(bytes.size() - size) + " unexpected bytes after the end of the table";
    return false;
  }
  r.end = bytes.size() - kChecksumBytes;
  ByteReader tail{bytes, r.end, bytes.size(), {}};
  if (tail.u64("checksum") != fnv1a(bytes.data(), r.end)) {
    r.error = "checksum mismatch: the file is corrupted";
    return false;
  }
  return true;
}

// Restores blocks 1 and 0 and the tile rows into a freshly constructed agent.
bool readTables(ByteReader& r, Agent& agent) {
  Encoder& enc = AgentFileAccess::encoder(agent);
  LinearQ& q = AgentFileAccess::table(agent);
  const int na = agent.numActions();
  const auto rowBytes = static_cast<size_t>(na) * 8;
  const uint64_t structures = r.count("structure rows", 4 + rowBytes);
  const auto ssdSize = static_cast<int>(agent.schema().structureDims.size());
  for (uint64_t i = 0; i < structures && r.error.empty(); ++i) {
    const Observation s = r.obs("structure descriptor");
    if (!r.error.empty()) break;
    if (s.n != ssdSize) return r.fail("structure descriptor of wrong length");
    if (featureRow(enc.structureRow(s, q)) != i) return r.fail("duplicate structure descriptor");
  }
  for (uint64_t i = 0; i < structures && r.error.empty(); ++i)
    r.row(q.row(featureId(1, static_cast<uint32_t>(i))), na, "structure weights");
  const uint64_t exact = r.count("exact observations", 12 + rowBytes);
  // Grid keys are cells: one dimension per continuous one.
  const bool grid = agent.method() == Method::kGrid;
  const auto dims =
      static_cast<int>(grid ? agent.schema().continuousNames.size() : agent.schema().names.size());
  for (uint64_t i = 0; i < exact && r.error.empty(); ++i) {
    const Observation o = r.obs("observation");
    const uint64_t visits = r.u64("visit count");
    if (!r.error.empty()) break;
    if (o.n != dims || hashedTiles(agent.method())) return r.fail("observation of wrong length");
    if (featureRow(enc.restoreExact(o, visits, q)) != i) return r.fail("duplicate observation");
  }
  for (uint64_t i = 0; i < exact && r.error.empty(); ++i)
    r.row(q.row(featureId(0, static_cast<uint32_t>(i))), na, "observation weights");
  const uint64_t tiles = r.count("tile rows", 12 + rowBytes);
  for (uint64_t i = 0; i < tiles && r.error.empty(); ++i) {
    const uint32_t row = r.u32("tile row");
    const uint64_t visits = r.u64("tile visits");
    if (!r.error.empty()) break;
    if (!hashedTiles(agent.method()) || row >= q.rows(0)) return r.fail("tile row out of range");
    enc.restoreTileVisits(row, visits);
    r.row(q.row(featureId(0, row)), na, "tile weights");
  }
  if (r.error.empty() && r.pos != r.end) return r.fail("unexpected data after the tables");
  return r.error.empty();
}

}  // namespace

std::string serializeAgent(const Agent& agent, const std::string& version) {
  ByteWriter w;
  w.b.append(kMagic, sizeof(kMagic));
  w.u32(kTableFormatVersion);
  w.u64(0);  // file size, patched below
  w.str(version);
  writeSchema(w, agent.schema());
  writeConfig(w, agent.config());
  const int na = agent.numActions();
  w.i32(na);
  w.i32(agent.episodes());
  const Encoder& enc = agent.encoder();
  const LinearQ& q = agent.table();
  // Block 1 (structure rows) first, so that loading re-creates them with the same rows.
  w.u64(enc.structures().size());
  for (size_t i = 0; i < enc.structures().size(); ++i) w.obs(enc.structures().at(i));
  for (size_t i = 0; i < enc.structures().size(); ++i)
    w.row(q.row(featureId(1, static_cast<uint32_t>(i))), na);
  w.u64(enc.exact().size());
  for (size_t i = 0; i < enc.exact().size(); ++i) {
    w.obs(enc.exact().at(i));
    w.u64(enc.visitsAt(i));
  }
  for (size_t i = 0; i < enc.exact().size(); ++i)
    w.row(q.row(featureId(0, static_cast<uint32_t>(i))), na);
  // Tiles: only touched rows (untouched rows still hold the initial weight).
  const size_t tileRows = hashedTiles(agent.method()) ? q.rows(0) : 0;
  w.u64(hashedTiles(agent.method()) ? enc.distinct() : 0);
  for (size_t i = 0; i < tileRows; ++i) {
    if (enc.visitsAt(i) == 0) continue;
    w.u32(static_cast<uint32_t>(i));
    w.u64(enc.visitsAt(i));
    w.row(q.row(featureId(0, static_cast<uint32_t>(i))), na);
  }
  const uint64_t size = w.b.size() + kChecksumBytes;
  for (int i = 0; i < 8; ++i)
    w.b[sizeof(kMagic) + 4 + static_cast<size_t>(i)] = static_cast<char>((size >> (8 * i)) & 0xff);
  w.u64(fnv1a(w.b.data(), w.b.size()));
  return std::move(w.b);
}

std::string schemaDifference(const Schema& a, const Schema& e) {
  if (a.names.size() != e.names.size())
    return "schema has " + std::to_string(a.names.size()) + " dimensions, expected " +
           std::to_string(e.names.size());
  for (size_t i = 0; i < a.names.size(); ++i) {
    if (a.names[i] != e.names[i])
      return "dimension " + std::to_string(i) + " is named '" + a.names[i] + "', expected '" +
             e.names[i] + "'";
    const int am = i < a.maxValues.size() ? a.maxValues[i] : 0;
    const int em = i < e.maxValues.size() ? e.maxValues[i] : 0;
    if (am != em)
      return "dimension " + std::to_string(i) + " ('" + a.names[i] + "') has max value " +
             std::to_string(am) + ", expected " + std::to_string(em);
  }
  if (a.taskDims != e.taskDims)
    return "task dimensions " + join(a.taskDims) + ", expected " + join(e.taskDims);
  if (a.structureDims != e.structureDims)
    return "structure dimensions " + join(a.structureDims) + ", expected " + join(e.structureDims);
  if (a.continuousNames != e.continuousNames)
    return "continuous dimensions differ (" + std::to_string(a.continuousNames.size()) +
           " stored, " + std::to_string(e.continuousNames.size()) + " expected)";
  return {};
}

std::unique_ptr<Agent> loadAgent(const std::string& path, const Schema& expected,
                                 const std::string& expectedVersion, std::string& error) {
  std::string bytes;
  if (!readWholeFile(path, bytes, error)) return nullptr;
  return parseAgent(bytes, path, expected, expectedVersion, error);
}

std::unique_ptr<Agent> parseAgent(const std::string& bytes, const std::string& source,
                                  const Schema& expected, const std::string& expectedVersion,
                                  std::string& error) {
  ByteReader r{bytes, 0, 0, {}};
  auto failed = [&](const std::string& what) {
    error = source + ": " + what;
    return nullptr;
  };
  uint32_t format = 0;
  if (!checkEnvelope(bytes, r, format)) return failed(r.error);
  const std::string version = r.str("rlpr-lab version");
  const Schema schema = readSchema(r);
  const AgentConfig config = readConfig(r, format);
  const int numActions = r.i32("numActions");
  const int episodes = r.i32("episodes");
  if (!r.error.empty()) return failed(r.error);
  if (std::string d = schemaDifference(schema, expected); !d.empty())
    return failed("schema differs from the expected one: " + d);
  if (!expectedVersion.empty() && version != expectedVersion)
    return failed("written by rlpr-lab " + version + ", this is " + expectedVersion);
  if (std::string e = validateAgentConfig(config, schema, numActions); !e.empty())
    return failed("stored configuration is invalid: " + e);
  if (episodes < 0) return failed("negative episode count");
  auto agent = std::make_unique<Agent>(schema, numActions, config);
  if (!readTables(r, *agent)) return failed(r.error);
  AgentFileAccess::setEpisodes(*agent, episodes);
  return agent;
}

namespace {

void appendNumber(std::string& s, double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x);
  s.append(buf, res.ptr);
}

void appendValues(std::string& s, const double* q, int n, uint64_t visits) {
  int greedy = 0;
  for (int a = 0; a < n; ++a) {
    s += ',';
    appendNumber(s, q[a]);
    if (q[a] > q[greedy]) greedy = a;
  }
  s += ',';
  s += std::to_string(visits);
  s += ',';
  s += std::to_string(greedy);
  s += '\n';
}

}  // namespace

std::string agentCsv(const Agent& agent) {
  const int na = agent.numActions();
  std::string s;
  const bool tiles = hashedTiles(agent.method());
  if (tiles) {
    s = "tile";
  } else if (agent.method() == Method::kGrid) {
    for (size_t i = 0; i < agent.schema().continuousNames.size(); ++i)
      s += (i ? "," : "") + agent.schema().continuousNames[i] + "_cell";
  } else {
    for (size_t i = 0; i < agent.schema().names.size(); ++i) {
      if (i) s += ',';
      s += agent.schema().names[i];
    }
  }
  for (int a = 0; a < na; ++a) s += ",q_" + std::to_string(a);
  s += ",visits,greedy\n";
  double q[kMaxActions];
  if (tiles) {
    const LinearQ& t = agent.table();
    for (size_t i = 0; i < t.rows(0); ++i) {
      if (agent.encoder().visitsAt(i) == 0) continue;
      s += std::to_string(i);
      appendValues(s, t.row(featureId(0, static_cast<uint32_t>(i))), na,
                   agent.encoder().visitsAt(i));
    }
  } else {
    for (size_t i = 0; i < agent.learnedCount(); ++i) {
      const Observation& o = agent.learnedObservation(i);
      for (int d = 0; d < o.n; ++d) {
        if (d) s += ',';
        s += std::to_string(o.v[static_cast<size_t>(d)]);
      }
      agent.learnedQValues(i, q);
      appendValues(s, q, na, agent.learnedVisits(i));
    }
  }
  return s;
}

}  // namespace rl
