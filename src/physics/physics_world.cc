#include "physics/physics_world.h"

#include <box2d/box2d.h>

#include <cmath>
#include <map>
#include <utility>

namespace dynav {
namespace {

constexpr float kObstacleDensity = 1.0f;
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

// Counts the robot sensor's contacts with obstacles.
class RobotContactCounter : public b2ContactListener {
 public:
  explicit RobotContactCounter(const b2Body* robot) : robot_(robot) {}
  void BeginContact(b2Contact* contact) override {
    if (InvolvesRobot(contact)) ++touching_;
  }
  void EndContact(b2Contact* contact) override {
    if (InvolvesRobot(contact)) --touching_;
  }
  int touching() const { return touching_; }

 private:
  bool InvolvesRobot(b2Contact* contact) const {
    return contact->GetFixtureA()->GetBody() == robot_ ||
           contact->GetFixtureB()->GetBody() == robot_;
  }
  const b2Body* robot_;
  int touching_ = 0;
};

b2Vec2 ToB2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }
Vec2 FromB2(const b2Vec2& v) { return Vec2(v.x, v.y); }

}  // namespace

struct PhysicsWorld::Impl {
  b2World world{b2Vec2(0.0f, 0.0f)};
  std::vector<b2Body*> obstacles;
  b2Body* robot = nullptr;
  std::unique_ptr<RobotContactCounter> contacts;
  int static_blocks = 0;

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

  void AddStaticCells(const ArenaDef& arena) {
    const std::vector<CellRect> rects = MergeBlockedCells(arena);
    if (rects.empty()) return;
    b2BodyDef def;
    b2Body* body = world.CreateBody(&def);
    for (const CellRect& r : rects) {
      b2PolygonShape box;
      const float half_w = 0.5f * (r.x1 - r.x0), half_h = 0.5f * (r.y1 - r.y0);
      box.SetAsBox(half_w, half_h, b2Vec2(r.x0 + half_w, r.y0 + half_h), 0.0f);
      b2FixtureDef fixture;
      fixture.shape = &box;
      fixture.friction = 0.0f;
      body->CreateFixture(&fixture);
    }
    static_blocks = static_cast<int>(rects.size());
  }

  void AddObstacle(const ObstacleSpec& spec) {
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
    body->CreateFixture(&fixture);
    obstacles.push_back(body);
  }

  void AddRobot(const RobotDef& def_robot) {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    def.position = ToB2(CellCentre(def_robot.start));
    def.allowSleep = false;
    robot = world.CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(def_robot.radius);
    b2FixtureDef fixture;
    fixture.shape = &circle;
    // A sensor: obstacles pass through it, so the robot senses without
    // pushing (a solid kinematic body would pump energy into them).
    fixture.isSensor = true;
    robot->CreateFixture(&fixture);
    contacts = std::make_unique<RobotContactCounter>(robot);
    world.SetContactListener(contacts.get());
  }
};

PhysicsWorld::PhysicsWorld(const WorldDef& world, const std::vector<ObstacleSpec>& obstacles)
    : impl_(std::make_unique<Impl>()) {
  impl_->AddWalls(world.arena.width, world.arena.height);
  impl_->AddStaticCells(world.arena);
  for (const ObstacleSpec& spec : obstacles) impl_->AddObstacle(spec);
  impl_->AddRobot(world.robot);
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

void PhysicsWorld::SetRobot(const Vec2& position, const Vec2& velocity) {
  impl_->robot->SetTransform(ToB2(position), 0.0f);
  impl_->robot->SetLinearVelocity(ToB2(velocity));
}

Vec2 PhysicsWorld::robot_position() const { return FromB2(impl_->robot->GetPosition()); }

void PhysicsWorld::Step(double dt) {
  impl_->world.Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);
}

bool PhysicsWorld::RobotTouchingObstacle() const { return impl_->contacts->touching() > 0; }

double PhysicsWorld::ObstacleKineticEnergy() const {
  double energy = 0.0;
  for (const b2Body* body : impl_->obstacles) {
    const b2Vec2 v = body->GetLinearVelocity();
    energy += 0.5 * body->GetMass() * (static_cast<double>(v.x) * v.x + static_cast<double>(v.y) * v.y);
  }
  return energy;
}

int PhysicsWorld::static_block_count() const { return impl_->static_blocks; }

std::vector<CellRect> MergeBlockedCells(const ArenaDef& arena) {
  std::vector<CellRect> done;
  if (arena.blocked.empty()) return done;
  // Rectangles still growing upwards, keyed by their run [x0, x1).
  std::map<std::pair<int, int>, CellRect> open;
  for (int y = 0; y <= arena.height; ++y) {
    std::map<std::pair<int, int>, CellRect> next;
    for (int x = 0; y < arena.height && x < arena.width;) {
      if (!arena.IsBlocked(Cell{x, y})) {
        ++x;
        continue;
      }
      int end = x;
      while (end < arena.width && arena.IsBlocked(Cell{end, y})) ++end;
      const auto key = std::make_pair(x, end);
      auto grown = open.find(key);
      if (grown != open.end()) {
        CellRect r = grown->second;
        r.y1 = y + 1;
        next.emplace(key, r);
        open.erase(grown);
      } else {
        next.emplace(key, CellRect{x, y, end, y + 1});
      }
      x = end;
    }
    for (const auto& [key, rect] : open) done.push_back(rect);
    open = std::move(next);
  }
  return done;
}

}  // namespace dynav
