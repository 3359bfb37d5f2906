#include "physics/physics_world.h"

#include <box2d/box2d.h>

#include <cmath>
#include <vector>

#include "physics/static_outline.h"

namespace dynav {
namespace {

constexpr float kObstacleDensity = 1.0f;
// Box2D collision filter bits: static geometry has Box2D's default category 1.
constexpr uint16 kStaticCategory = 0x0001;
constexpr uint16 kAgentCategory = 0x0002;
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;
// Skin of the static outline, units. Box2D lets a contact sink b2_linearSlop
// (0.005) into a shape's skin and stops a time-of-impact step 3 slops inside
// it; with a skin of 4 slops no disk reaches the cells themselves (the
// default skin of 2 slops let disks sink 0.006 into them).
constexpr float kStaticSkin = 4.0f * b2_linearSlop;

double BodyEnergy(const b2Body* body) {
  const b2Vec2 v = body->GetLinearVelocity();
  return 0.5 * body->GetMass() * (static_cast<double>(v.x) * v.x + static_cast<double>(v.y) * v.y);
}

b2Vec2 ToB2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }
Vec2 FromB2(const b2Vec2& v) { return Vec2(v.x, v.y); }

}  // namespace

struct PhysicsWorld::Impl {
  b2World world{b2Vec2(0.0f, 0.0f)};
  std::vector<b2Body*> obstacles;
  std::vector<b2Vec2> velocities_before;  // scratch for Step
  double energy = 0.0;                    // the obstacles' kinetic energy at the start
  double corrected = 0.0;                 // sum of |energy restored| / energy
  double projection_tolerance = 0.0;

  void AddWalls(int width, int height) {
    b2BodyDef def;
    b2Body* walls = world.CreateBody(&def);
    const b2Vec2 corners[4] = {b2Vec2(0, 0), b2Vec2(width, 0), b2Vec2(width, height),
                               b2Vec2(0, height)};
    for (int i = 0; i < 4; ++i) {
      b2EdgeShape edge;
      edge.SetTwoSided(corners[i], corners[(i + 1) % 4]);
      b2FixtureDef fixture;
      fixture.shape = &edge;
      fixture.friction = 0.0f;
      walls->CreateFixture(&fixture);
    }
  }

  // The outline of blocked cells and arena border as one-sided chain loops:
  // a flat face is one edge whatever cells it spans, and Box2D's ghost
  // vertices let a disk slide past the loop's corners, so no seam can snag it
  // (merged rectangles did: disks grazing a seam lost up to 99% of their speed).
  void AddStaticOutlines(const ArenaDef& arena) {
    // Disabled until the skins are set: the broad phase sizes a fixture's box
    // when its body is enabled, and CreateFixture's copy of a chain resets
    // the skin to Box2D's default.
    b2BodyDef def;
    def.enabled = false;
    b2Body* body = world.CreateBody(&def);
    const std::vector<std::vector<GridCorner>> loops = TraceStaticOutlines(arena);
    for (const std::vector<GridCorner>& loop : loops) {
      std::vector<b2Vec2> vertices;
      for (const GridCorner& c : loop) vertices.emplace_back(static_cast<float>(c.x), static_cast<float>(c.y));
      // Box2D wants the solid side on the left of each chain edge, as traced.
      b2ChainShape chain;
      chain.CreateLoop(vertices.data(), static_cast<int32>(vertices.size()));
      b2FixtureDef fixture;
      fixture.shape = &chain;
      fixture.friction = 0.0f;
      body->CreateFixture(&fixture)->GetShape()->m_radius = kStaticSkin;
    }
    body->SetEnabled(true);
  }

  void AddObstacle(const ObstacleSpec& spec, bool agent) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = ToB2(spec.position);
    def.linearVelocity = ToB2(spec.velocity);
    def.allowSleep = false;
    def.fixedRotation = true;  // frictionless disks never spin
    def.linearDamping = 0.0f;
    b2Body* body = world.CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(spec.radius);
    b2FixtureDef fixture;
    fixture.shape = &circle;
    fixture.density = kObstacleDensity;
    fixture.friction = 0.0f;
    fixture.restitution = 1.0f;
    // Box2D bounces only above this closing speed (default 1): slow obstacles
    // would stop dead on walls.
    fixture.restitutionThreshold = 0.0f;
    if (agent) {
      // Agents stop at walls rather than bounce (their steering turns them),
      // and pass through each other in the physics: ORCA or the social
      // force alone keeps them apart, as in the models' own simulators.
      fixture.restitution = 0.0f;
      fixture.filter.categoryBits = kAgentCategory;
      fixture.filter.maskBits = kStaticCategory;
    }
    body->CreateFixture(&fixture);
    obstacles.push_back(body);
  }
};

PhysicsWorld::PhysicsWorld(const WorldDef& world, const std::vector<ObstacleSpec>& obstacles,
                           double projection_tolerance)
    : impl_(std::make_unique<Impl>()) {
  impl_->projection_tolerance = projection_tolerance;
  // Open arenas keep their four two-sided walls; on a map the border is part
  // of the static outline.
  if (world.arena.blocked.empty()) {
    impl_->AddWalls(world.arena.width, world.arena.height);
  } else {
    impl_->AddStaticOutlines(world.arena);
  }
  for (const ObstacleSpec& spec : obstacles) impl_->AddObstacle(spec, world.obstacles.IsCrowd());
  impl_->energy = ObstacleKineticEnergy();
}

PhysicsWorld::~PhysicsWorld() = default;

int PhysicsWorld::obstacle_count() const { return static_cast<int>(impl_->obstacles.size()); }

void PhysicsWorld::GetObstacles(std::vector<ObstacleState>* out) const {
  out->resize(impl_->obstacles.size());
  for (size_t i = 0; i < impl_->obstacles.size(); ++i) {
    const b2Body* body = impl_->obstacles[i];
    ObstacleState& s = (*out)[i];
    s.position = FromB2(body->GetPosition());
    s.velocity = FromB2(body->GetLinearVelocity());
    s.radius = body->GetFixtureList()->GetShape()->m_radius;
  }
}

void PhysicsWorld::Step(double dt) {
  Impl& m = *impl_;
  m.velocities_before.resize(m.obstacles.size());
  for (size_t i = 0; i < m.obstacles.size(); ++i) m.velocities_before[i] = m.obstacles[i]->GetLinearVelocity();
  m.world.Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);
  // Infinity: never project (a crowd starts at rest, energy 0, and infinity
  // times 0 is no tolerance at all).
  if (std::isinf(m.projection_tolerance)) return;
  const double now = ObstacleKineticEnergy();
  if (std::abs(now - m.energy) <= m.projection_tolerance * m.energy) return;
  // Restore the energy on the obstacles whose velocity this step changed
  // (the contacts' participants): scaling their velocities by one factor is
  // the nearest point of the energy-conserving set in the mass-weighted norm.
  double touched = 0.0;
  for (size_t i = 0; i < m.obstacles.size(); ++i) {
    const b2Body* body = m.obstacles[i];
    if (body->GetLinearVelocity() != m.velocities_before[i]) touched += BodyEnergy(body);
  }
  const bool all = touched <= 0.0 || now - touched >= m.energy;
  if (all) touched = now;
  if (touched <= 0.0) return;
  const float scale = static_cast<float>(std::sqrt((m.energy - (now - touched)) / touched));
  for (size_t i = 0; i < m.obstacles.size(); ++i) {
    b2Body* body = m.obstacles[i];
    if (all || body->GetLinearVelocity() != m.velocities_before[i])
      body->SetLinearVelocity(scale * body->GetLinearVelocity());
  }
  m.corrected += std::abs(now - m.energy) / m.energy;
}

void PhysicsWorld::SetVelocities(const std::vector<Vec2>& velocities) {
  for (size_t i = 0; i < impl_->obstacles.size(); ++i) impl_->obstacles[i]->SetLinearVelocity(ToB2(velocities[i]));
}

double PhysicsWorld::EnergyCorrected() const { return impl_->corrected; }

double PhysicsWorld::ObstacleKineticEnergy() const {
  double energy = 0.0;
  for (const b2Body* body : impl_->obstacles) energy += BodyEnergy(body);
  return energy;
}

}  // namespace dynav
