#include "sim/physics.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/walls.hpp"

namespace relayfleet::sim {
namespace {

// Collision categories: walls collide with everything, robots with walls and, when asked, with
// each other.
constexpr std::uint16_t kWallBit = 0x0001;
constexpr std::uint16_t kRobotBit = 0x0002;
// A resting robot with collisions on weighs this many times its normal mass.
constexpr float kRestingMassFactor = 1000.0f;
// Box2D keeps a skin of b2_polygonRadius around chain edges; the extra millimetres keep a robot
// centre on the workspace boundary out of contact.
constexpr double kWallSkin = 0.02;  // m
static_assert(b2_polygonRadius > kContactSkin - 1e-6 && b2_polygonRadius < kContactSkin + 1e-6,
              "sim/walls.hpp's kContactSkin is Box2D's chain skin");
// m: Box2D refuses chain vertices closer than b2_linearSlop; closer ones are merged.
constexpr float kMinChainEdge = 2.0f * b2_linearSlop;

b2Vec2 to_b2(Vec2 p) { return {static_cast<float>(p.x), static_cast<float>(p.y)}; }

double signed_area(const std::vector<Vec2>& poly) {
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * a;
}

/// The solid's outline as a Box2D loop: vertices closer than kMinChainEdge to the previous one
/// dropped, counter-clockwise as given, so that robots outside it collide (Box2D chains collide
/// on the right side of their edges).
std::vector<b2Vec2> solid_loop(const std::vector<Vec2>& polygon, std::size_t index) {
  std::vector<b2Vec2> loop;
  for (const Vec2& p : polygon) {
    const b2Vec2 q = to_b2(p);
    if (loop.empty() || b2Distance(loop.back(), q) > kMinChainEdge) loop.push_back(q);
  }
  while (loop.size() > 1 && b2Distance(loop.back(), loop.front()) <= kMinChainEdge) loop.pop_back();
  if (loop.size() < 3) {
    throw std::invalid_argument("solid " + std::to_string(index) +
                                " has fewer than 3 vertices at least 1 cm apart");
  }
  return loop;
}

/// Buffers the robot-solid contacts that begin in a step (read after it). Touching edges are
/// counted per robot and solid, and a contact counts only when the robot touched none of the
/// solid's edges at the end of the step before: sliding from one edge of a solid round a corner
/// to the next (Box2D may end the one before it begins the other) is one contact.
class ContactLog : public b2ContactListener {
 public:
  explicit ContactLog(std::size_t robots) : touching_(robots) {}

  void BeginContact(b2Contact* contact) override {
    int robot = -1;
    int solid = -1;
    if (!classify(contact, &robot, &solid)) return;
    Touch& t = touch(robot, solid);
    if (++t.edges != 1 || t.before || t.reported) return;
    t.reported = true;
    b2WorldManifold m;
    contact->GetWorldManifold(&m);
    began_.push_back(
        {robot, solid, {static_cast<double>(m.points[0].x), static_cast<double>(m.points[0].y)}});
  }

  void EndContact(b2Contact* contact) override {
    int robot = -1;
    int solid = -1;
    if (classify(contact, &robot, &solid)) --touch(robot, solid).edges;
  }

  /// Starts a step: forgets what began in the last one.
  void clear() { began_.clear(); }
  /// Ends a step: what began in it, by robot then solid; notes who touches what now.
  void finish_step() {
    std::sort(began_.begin(), began_.end(), [](const WallContact& a, const WallContact& b) {
      return a.robot != b.robot ? a.robot < b.robot : a.solid < b.solid;
    });
    for (const WallContact& c : began_) touched_.push_back(c.robot);
    // Only robots that touched something may have changed.
    std::sort(touched_.begin(), touched_.end());
    touched_.erase(std::unique(touched_.begin(), touched_.end()), touched_.end());
    std::vector<int> still;
    for (const int r : touched_) {
      bool any = false;
      for (Touch& t : touching_[static_cast<std::size_t>(r)]) {
        t.before = t.edges > 0;
        t.reported = false;
        any = any || t.before;
      }
      if (any) still.push_back(r);
    }
    touched_ = std::move(still);
  }
  const std::vector<WallContact>& began() const { return began_; }

 private:
  struct Touch {
    int solid = -1;
    int edges = 0;          // edges of the solid the robot touches now
    bool before = false;    // it touched the solid at the end of the last step
    bool reported = false;  // its contact was reported in this step
  };

  // Robot bodies carry robot + 1 as user data, solid fixtures solid + 1; the boundary wall 0.
  static bool classify(b2Contact* contact, int* robot, int* solid) {
    b2Fixture* f[2] = {contact->GetFixtureA(), contact->GetFixtureB()};
    for (int i = 0; i < 2; ++i) {
      b2Fixture* r = f[i];
      b2Fixture* w = f[1 - i];
      if (r->GetBody()->GetType() != b2_dynamicBody || w->GetBody()->GetType() != b2_staticBody) {
        continue;
      }
      if (w->GetUserData().pointer == 0) return false;
      *robot = static_cast<int>(r->GetBody()->GetUserData().pointer) - 1;
      *solid = static_cast<int>(w->GetUserData().pointer) - 1;
      return true;
    }
    return false;
  }

  Touch& touch(int robot, int solid) {
    std::vector<Touch>& list = touching_[static_cast<std::size_t>(robot)];
    for (Touch& t : list) {
      if (t.solid == solid) return t;
    }
    list.push_back({solid, 0, false, false});
    return list.back();
  }

  std::vector<std::vector<Touch>> touching_;  // per robot, the solids it has touched
  std::vector<int> touched_;                  // robots touching a solid at the end of the last step
  std::vector<WallContact> began_;
};

}  // namespace

std::vector<Vec2> grow_convex_polygon(const std::vector<Vec2>& polygon, double margin) {
  std::vector<Vec2> ccw = polygon;
  if (signed_area(ccw) < 0.0) std::reverse(ccw.begin(), ccw.end());
  const std::size_t n = ccw.size();
  // Outward unit normal of edge i (from vertex i to i + 1); for a counter-clockwise polygon it
  // points to the right of the edge.
  std::vector<Vec2> normal(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = ccw[(i + 1) % n] - ccw[i];
    const double len = norm(e);
    normal[i] = len > 0.0 ? Vec2{e.y / len, -e.x / len} : Vec2{};
  }
  std::vector<Vec2> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = normal[(i + n - 1) % n];
    const Vec2 b = normal[i];
    // The two offset edges meet at v + margin (a + b) / (1 + a.b); 1 + a.b > 0 for a convex turn.
    const double denom = 1.0 + dot(a, b);
    out.push_back(denom > 1e-9 ? ccw[i] + (margin / denom) * (a + b) : ccw[i] + margin * b);
  }
  return out;
}

struct Physics::Impl {
  std::unique_ptr<ContactLog> contacts;  // with solids only; outlives the world it listens to
  b2World world{b2Vec2(0.0f, 0.0f)};
  std::vector<b2Body*> bodies;
  std::vector<char> resting;
  PhysicsOptions options;
  float normal_mass = 0.0f;
  double step_seconds = 0.0;  // s of wall-clock time inside b2World::Step
  std::vector<char> awake_before;  // per robot, scratch for awake_in_step
  std::vector<int> awake;          // see awake_in_step()
  std::vector<WallContact> no_contacts;
};

Physics::Physics(const std::vector<Vec2>& workspace, const std::vector<Vec2>& starts,
                 const PhysicsOptions& options, const std::vector<std::vector<Vec2>>& solids)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  // Robots move a fraction of their radius per step: no tunnelling, so no continuous collision.
  impl_->world.SetContinuousPhysics(false);

  // Box2D chains collide on the right side of their edges only, so the loop that keeps robots
  // inside runs clockwise.
  std::vector<Vec2> wall = grow_convex_polygon(workspace, options.robot_radius + kWallSkin);
  std::reverse(wall.begin(), wall.end());
  std::vector<b2Vec2> loop;
  for (const Vec2& p : wall) {
    const b2Vec2 q = to_b2(p);
    if (loop.empty() || b2Distance(loop.back(), q) > 10.0f * b2_linearSlop) loop.push_back(q);
  }
  while (loop.size() > 1 && b2Distance(loop.back(), loop.front()) <= 10.0f * b2_linearSlop) {
    loop.pop_back();
  }
  assert(loop.size() >= 3);
  b2BodyDef wall_def;
  b2Body* wall_body = impl_->world.CreateBody(&wall_def);
  b2ChainShape chain;
  chain.CreateLoop(loop.data(), static_cast<int32>(loop.size()));
  b2FixtureDef wall_fixture;
  wall_fixture.shape = &chain;
  wall_fixture.filter.categoryBits = kWallBit;
  wall_fixture.filter.maskBits = kWallBit | kRobotBit;
  wall_body->CreateFixture(&wall_fixture);

  // The solids: one loop fixture each on the same static body, tagged with its index + 1.
  for (std::size_t i = 0; i < solids.size(); ++i) {
    const std::vector<b2Vec2> outline = solid_loop(solids[i], i);
    b2ChainShape solid_chain;
    solid_chain.CreateLoop(outline.data(), static_cast<int32>(outline.size()));
    b2FixtureDef solid_fixture = wall_fixture;
    solid_fixture.shape = &solid_chain;
    solid_fixture.userData.pointer = static_cast<uintptr_t>(i + 1);
    wall_body->CreateFixture(&solid_fixture);
  }
  if (!solids.empty()) {
    impl_->contacts = std::make_unique<ContactLog>(starts.size());
    impl_->world.SetContactListener(impl_->contacts.get());
  }

  b2CircleShape circle;
  circle.m_radius = static_cast<float>(options.robot_radius);
  b2FixtureDef robot_fixture;
  robot_fixture.shape = &circle;
  robot_fixture.density = 1.0f;
  robot_fixture.friction = 0.0f;
  robot_fixture.filter.categoryBits = kRobotBit;
  robot_fixture.filter.maskBits = options.robot_collisions ? (kWallBit | kRobotBit) : kWallBit;
  for (const Vec2& start : starts) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.fixedRotation = true;
    def.position = to_b2(start);
    def.userData.pointer = static_cast<uintptr_t>(impl_->bodies.size() + 1);
    b2Body* body = impl_->world.CreateBody(&def);
    body->CreateFixture(&robot_fixture);
    impl_->bodies.push_back(body);
  }
  impl_->resting.assign(starts.size(), 0);
  if (!impl_->bodies.empty()) impl_->normal_mass = impl_->bodies.front()->GetMass();
}

Physics::~Physics() = default;

int Physics::robots() const { return static_cast<int>(impl_->bodies.size()); }

void Physics::set_velocity(int robot, Vec2 velocity) {
  impl_->bodies[robot]->SetLinearVelocity(to_b2(velocity));
}

Vec2 Physics::position(int robot) const {
  const b2Vec2& p = impl_->bodies[robot]->GetPosition();
  return {static_cast<double>(p.x), static_cast<double>(p.y)};
}

void Physics::set_resting(int robot, bool resting) {
  b2Body* body = impl_->bodies[robot];
  if (impl_->options.robot_collisions && (impl_->resting[robot] != 0) != resting) {
    if (resting) {
      b2MassData heavy;
      heavy.mass = impl_->normal_mass * kRestingMassFactor;
      heavy.center = b2Vec2(0.0f, 0.0f);
      heavy.I = 0.0f;
      body->SetMassData(&heavy);
    } else {
      body->ResetMassData();
    }
  }
  impl_->resting[robot] = resting ? 1 : 0;
  if (resting) {
    // SetAwake(false) also clears velocity and forces.
    body->SetAwake(false);
  } else {
    body->SetAwake(true);
  }
}

bool Physics::resting(int robot) const { return impl_->resting[robot] != 0; }

void Physics::step(double dt) {
  const std::size_t n = impl_->bodies.size();
  if (impl_->options.robot_collisions) {
    impl_->awake_before.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const bool awake = impl_->bodies[i]->IsAwake();
      impl_->awake_before[i] = awake ? 1 : 0;
      // A robot woken by a contact must not keep the velocity the contact gave it.
      if (impl_->resting[i] != 0 && awake) impl_->bodies[i]->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    }
  }
  if (impl_->contacts) impl_->contacts->clear();
  const auto t0 = std::chrono::steady_clock::now();
  impl_->world.Step(static_cast<float>(dt), impl_->options.velocity_iterations,
                    impl_->options.position_iterations);
  impl_->step_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (impl_->contacts) impl_->contacts->finish_step();
  if (impl_->options.robot_collisions) {
    impl_->awake.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (impl_->awake_before[i] != 0 || impl_->bodies[i]->IsAwake()) {
        impl_->awake.push_back(static_cast<int>(i));
      }
    }
  }
}

const std::vector<int>& Physics::awake_in_step() const { return impl_->awake; }

const std::vector<WallContact>& Physics::wall_contacts() const {
  return impl_->contacts ? impl_->contacts->began() : impl_->no_contacts;
}

double Physics::step_seconds() const { return impl_->step_seconds; }

}  // namespace relayfleet::sim
