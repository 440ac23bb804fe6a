// One action (docs/simulation.md): turn to the new heading (a disc turning in place touches nothing
// new), then move straight. The move is resolved by Box2D: the body gets the velocity distance / dt
// and the world is stepped once per maxSubStep metres (Box2D caps a step's translation at 2 m);
// continuous collision (TOI) stops the disc at the first wall, so no step tunnels.
// "Collision" is decided exactly, in double precision: the disc swept along the straight path
// touches a wall (centre distance < radius). Box2D reports contact only beyond its skin and TOI
// slop (1.5 cm), which would miss grazes; the exact test never does. On a free path the pose
// advances exactly in double precision (Box2D's float position differs by rounding only); on a
// collision it is where Box2D's CCD stopped the disc.
// After a free move only the disc's proxy in Box2D's broad phase is moved (what SetTransform
// does to the tree, without its sine and cosine and the second bounding box); the body itself
// is placed when Box2D steps it. Box2D's tree, and with it the order in which contacts are made,
// has the same history as with the body placed after every move.
#include "engine/sim/world.h"

#include <box2d/box2d.h>

#include <cassert>
#include <cmath>

#include "base/random.h"
#include "engine/sim/wall_rays.h"

namespace engine {

namespace {

// Fixture user data: 0 = the robot, wall index + 1 for walls.
constexpr uintptr_t kRobotTag = 0;

// Ray a + t·dir against segment [p, q]; true with t >= 0 if they meet (not parallel).
bool raySegment(const Vec2& origin, const Vec2& dir, const Vec2& p, const Vec2& q, double& t) {
  Vec2 e = q - p;
  double denom = cross(dir, e);
  if (std::abs(denom) < 1e-15 * e.norm()) return false;
  Vec2 w = p - origin;
  t = cross(w, e) / denom;
  return t >= 0.0;
}

// Keeps the nearest wall hit; Box2D reports fixtures in arbitrary order.
class NearestHit : public b2RayCastCallback {
 public:
  NearestHit(const Map& map, const Vec2& origin, const Vec2& dir)
      : map_(map), origin_(origin), dir_(dir) {}
  /// The part [from, to] of the ray being cast (Box2D fractions are relative to it).
  void setPiece(double from, double to) {
    from_ = from;
    length_ = to - from;
  }

  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    uintptr_t tag = fixture->GetUserData().pointer;
    if (tag == kRobotTag) return -1.0f;
    int wall = static_cast<int>(tag - 1);
    // Refine Box2D's float fraction to an exact double distance along the ray.
    const Wall& w = map_.walls[static_cast<size_t>(wall)];
    double t = 0.0;
    if (!raySegment(origin_, dir_, w.a, w.b, t))
      t = from_ + static_cast<double>(fraction) * length_;
    if (wall_ < 0 || t < distance_) {
      distance_ = t;
      wall_ = wall;
    }
    return fraction;
  }
  int wall() const { return wall_; }
  double distance() const { return distance_; }

 private:
  const Map& map_;
  Vec2 origin_, dir_;
  double from_ = 0.0, length_ = 0.0;
  int wall_ = -1;
  double distance_ = 0.0;
};

b2Vec2 toB2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }

// FNV-1a over raw bytes.
void hashBytes(uint64_t& h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ull;
  }
}

}  // namespace

struct World::Impl {
  Map map;
  MotionConfig motion;
  double radius = 0.2;
  b2World physics{b2Vec2(0.0f, 0.0f)};
  b2Body* robot = nullptr;
  Pose pose;
  Vec2 headingDir = Vec2(1.0, 0.0);  // (cos, sin) of pose.theta
  SpatialGrid walls;
  WallRays rays;
  SpatialGrid landmarks;
  float discRadius = 0.0f;  // the Box2D disc's radius (robot radius less the edges' skin)
  int robotProxy = -1;      // the disc's proxy id in the broad phase
};

namespace {

// Finds the broad-phase proxy of a fixture (Box2D keeps the ids private to the fixture).
struct ProxyFinder {
  const b2BroadPhase* broadPhase = nullptr;
  const b2Fixture* fixture = nullptr;
  int proxy = -1;
  bool QueryCallback(int32 id) {
    const auto* p = static_cast<const b2FixtureProxy*>(broadPhase->GetUserData(id));
    if (p->fixture == fixture) proxy = id;
    return true;
  }
};

// The broad phase of the world (a member of the non-const world, reached through Box2D's
// read-only accessor).
b2BroadPhase& broadPhaseOf(b2World& world) {
  return const_cast<b2BroadPhase&>(world.GetContactManager().m_broadPhase);
}

}  // namespace

World::World(const Map& map, const MotionConfig& motion) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.map = map;
  m.motion = motion;
  m.radius = map.robot.radius;
  // Box2D edges carry a skin of b2_polygonRadius; the disc is smaller by it, so the shapes
  // touch at centre distance = robot radius.
  assert(m.radius > 2.0 * static_cast<double>(b2_polygonRadius));
  assert(motion.dt > 0.0 && motion.maxSubStep > 0.0);

  // Static walls: one body, one two-sided edge per map wall.
  b2BodyDef wallDef;
  b2Body* wallBody = m.physics.CreateBody(&wallDef);
  std::vector<Box> wallBoxes;
  wallBoxes.reserve(map.walls.size());
  for (size_t i = 0; i < map.walls.size(); ++i) {
    const Wall& w = map.walls[i];
    wallBoxes.push_back({w.a.cwiseMin(w.b), w.a.cwiseMax(w.b)});
    if ((w.b - w.a).squaredNorm() <= 0.0) continue;
    b2EdgeShape edge;
    edge.SetTwoSided(toB2(w.a), toB2(w.b));
    b2FixtureDef fd;
    fd.shape = &edge;
    fd.userData.pointer = static_cast<uintptr_t>(i) + 1;
    wallBody->CreateFixture(&fd);
  }
  m.walls = SpatialGrid(wallBoxes);
  m.rays = WallRays(map.walls);
  std::vector<Box> landmarkBoxes;
  landmarkBoxes.reserve(map.landmarks.size());
  for (const PointLandmark& l : map.landmarks) landmarkBoxes.push_back({l.pos, l.pos});
  m.landmarks = SpatialGrid(landmarkBoxes);

  // The robot: a dynamic disc with continuous collision, no rotation dynamics, never asleep.
  b2BodyDef rd;
  rd.type = b2_dynamicBody;
  rd.bullet = true;
  rd.fixedRotation = true;
  rd.allowSleep = false;
  m.robot = m.physics.CreateBody(&rd);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(m.radius) - b2_polygonRadius;
  b2FixtureDef fd;
  fd.shape = &disc;
  fd.density = 1.0f;
  fd.userData.pointer = kRobotTag;
  const b2Fixture* robotFixture = m.robot->CreateFixture(&fd);
  m.discRadius = disc.m_radius;
  ProxyFinder finder;
  finder.broadPhase = &broadPhaseOf(m.physics);
  finder.fixture = robotFixture;
  b2AABB all;
  all.lowerBound = b2Vec2(-b2_maxFloat, -b2_maxFloat);
  all.upperBound = b2Vec2(b2_maxFloat, b2_maxFloat);
  finder.broadPhase->Query(&finder, all);
  assert(finder.proxy >= 0);
  m.robotProxy = finder.proxy;
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::setPose(const Pose& pose) {
  Impl& m = *impl_;
  m.pose = {pose.x, pose.y, wrapAngle(pose.theta)};
  m.headingDir = Vec2(std::cos(m.pose.theta), std::sin(m.pose.theta));
  m.robot->SetTransform(b2Vec2(static_cast<float>(pose.x), static_cast<float>(pose.y)),
                        static_cast<float>(m.pose.theta));
  m.robot->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
}

Pose World::pose() const { return impl_->pose; }

const Vec2& World::headingDir() const { return impl_->headingDir; }

bool World::poseCollides(const Pose& pose) const {
  const Impl& m = *impl_;
  Vec2 p(pose.x, pose.y), r(m.radius, m.radius);
  bool hit = false;
  m.walls.forEachNear(p - r, p + r, [&](int i) {
    const Wall& w = m.map.walls[static_cast<size_t>(i)];
    if (!hit && distancePointSegment(p, w.a, w.b) < m.radius) hit = true;
  });
  return hit;
}

bool World::pathCollides(const Vec2& from, const Vec2& to) const {
  const Impl& m = *impl_;
  Vec2 r(m.radius, m.radius);
  bool hit = false;
  m.walls.forEachNear(from.cwiseMin(to) - r, from.cwiseMax(to) + r, [&](int i) {
    const Wall& w = m.map.walls[static_cast<size_t>(i)];
    if (!hit && distanceSegmentSegment(from, to, w.a, w.b) < m.radius) hit = true;
  });
  return hit;
}

void executedMotion(const MotionConfig& motion, int action, std::mt19937_64& rng, double& turn,
                    double& distance) {
  assert(action >= 0 && action < kNumActions);
  turn = 0.0;
  distance = motion.forward;
  if (action == kActionLeft || action == kActionRight) {
    turn = degToRad(action == kActionLeft ? motion.turnDeg : -motion.turnDeg);
    distance = motion.turnForward;
  }
  if (motion.zeta > 0.0) {
    const double ud = base::uniformReal(rng, -motion.zeta, motion.zeta);
    const double ua = base::uniformReal(rng, -motion.zeta, motion.zeta);
    distance *= 1.0 + ud;
    turn *= 1.0 + ua;
  }
}

StepResult World::step(int action, std::mt19937_64& rng) {
  double turn = 0.0, distance = 0.0;
  executedMotion(impl_->motion, action, rng, turn, distance);
  return move(turn, distance);
}

StepResult World::move(double turn, double distance) {
  Impl& m = *impl_;
  StepResult result;
  result.before = m.pose;
  // Turn in place, then the straight move along the new heading.
  double heading = wrapAngle(m.pose.theta + turn);
  Vec2 dir(std::cos(heading), std::sin(heading));
  Vec2 from(m.pose.x, m.pose.y);
  Vec2 to = from + distance * dir;
  m.headingDir = dir;
  result.collision = pathCollides(from, to);

  if (result.collision) {
    // Box2D resolves the contact: velocity over dt, in sub-steps of at most maxSubStep metres;
    // the disc stops where the physics stops it. A free move needs no physics: it ends at `to`.
    int subSteps =
        std::max(1, static_cast<int>(std::ceil(std::abs(distance) / m.motion.maxSubStep)));
    float h = static_cast<float>(m.motion.dt / subSteps);
    Vec2 v = (distance / m.motion.dt) * dir;
    m.robot->SetTransform(toB2(from), static_cast<float>(heading));
    m.robot->SetLinearVelocity(toB2(v));
    for (int k = 0; k < subSteps; ++k)
      m.physics.Step(h, m.motion.velocityIterations, m.motion.positionIterations);
    m.robot->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    b2Vec2 p = m.robot->GetPosition();
    m.pose = {static_cast<double>(p.x), static_cast<double>(p.y), heading};
    m.robot->SetTransform(p, static_cast<float>(heading));
  } else {
    m.pose = {to.x(), to.y(), heading};
    // What SetTransform would do to the tree: the disc's box at the new position (the disc's
    // centre is the body's origin, so the rotation adds zeros), moved with no displacement.
    // The tree is left as it was when the box still lies in the proxy's fattened box, else the
    // proxy is re-inserted and queued for the next step's pair search, as before.
    const b2Vec2 c = toB2(to);
    const float r = m.discRadius;
    b2AABB box;
    box.lowerBound = b2Vec2(c.x - r, c.y - r);
    box.upperBound = b2Vec2(c.x + r, c.y + r);
    broadPhaseOf(m.physics).MoveProxy(m.robotProxy, box, b2Vec2(0.0f, 0.0f));
  }
  result.after = m.pose;
  return result;
}

RayHit World::castRay(const Vec2& origin, double angle, double range) const {
  return castRay(origin, Vec2(std::cos(angle), std::sin(angle)), range);
}

RayHit World::castRay(const Vec2& origin, const Vec2& dir, double range) const {
  const Impl& m = *impl_;
  RayHit hit;
  hit.distance = range;
  if (!(range > 0.0)) return hit;
  // Decided exactly where Box2D's float ray cast is sure to agree (almost every ray); Box2D
  // decides the rest, so the results are always those of Box2D's ray cast.
  int wall = -1;
  double distance = 0.0;
  if (!m.rays.cast(origin, dir, range, wall, distance)) {
    NearestHit cb(m.map, origin, dir);
    cb.setPiece(0.0, range);
    m.physics.RayCast(&cb, toB2(origin), toB2(origin + range * dir));
    // Box2D clips in float; the exact distance decides at the range limit.
    if (cb.wall() < 0 || cb.distance() > range) return hit;
    wall = cb.wall();
    distance = cb.distance();
  }
  if (wall < 0) return hit;
  hit.hit = true;
  hit.wall = wall;
  hit.distance = distance;
  hit.point = origin + hit.distance * dir;
  return hit;
}

bool World::lineOfSight(const Vec2& from, const Vec2& to) const {
  const Impl& m = *impl_;
  // Stop just short of `to`, so that a wall through the target does not hide it.
  const Vec2 end = from + (to - from) * (1.0 - 1e-9);
  return !m.walls.anyAlong(from, end, [&](int i) {
    const Wall& w = m.map.walls[static_cast<size_t>(i)];
    return segmentsIntersect(from, end, w.a, w.b);
  });
}

uint64_t World::stateHash() const {
  const Impl& m = *impl_;
  uint64_t h = 0xcbf29ce484222325ull;
  double pose[3] = {m.pose.x, m.pose.y, m.pose.theta};
  hashBytes(h, pose, sizeof(pose));
  // The disc's position in Box2D: the body's after a collision or a placement, the proxy's
  // after a free move (the body is placed there when it is next stepped).
  b2Vec2 p = toB2(Vec2(m.pose.x, m.pose.y));
  float body[2] = {p.x, p.y};
  hashBytes(h, body, sizeof(body));
  return h;
}

const Map& World::map() const { return impl_->map; }
const MotionConfig& World::motion() const { return impl_->motion; }
double World::radius() const { return impl_->radius; }
const SpatialGrid& World::wallIndex() const { return impl_->walls; }
const SpatialGrid& World::landmarkIndex() const { return impl_->landmarks; }

}  // namespace engine
