#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include "sim/internal/drive.h"
#include "sim/internal/hash.h"
#include "sim/internal/lidar.h"
#include "sim/internal/movers.h"
#include "sim/internal/odometry.h"
#include "sim/internal/ray_caster.h"
#include "sim/internal/world_builder.h"

namespace depbench::sim {
namespace {

using internal::MassProperties;

void Require(bool ok, const std::string& key, const std::string& what) {
  if (!ok) throw std::invalid_argument("simulation: " + key + ": " + what);
}

// What the model itself cannot work with. Scenario::Validate refuses all of this (and more)
// with file positions first; this is the backstop for scenarios built in code.
void CheckModel(const Scenario& s) {
  const double dt = s.physics.dt;
  Require(std::isfinite(dt) && dt > 0.0, "physics.dt", "must be a positive number of seconds");
  Require(s.physics.velocity_iterations >= 1 && s.physics.position_iterations >= 1,
          "physics.velocity_iterations/position_iterations", "must be at least 1");
  const RobotConfig& r = s.robot;
  Require(r.geometry.wheel_radius > 0.0, "robot.wheel_radius", "must be positive metres");
  Require(r.geometry.axle_track > 0.0, "robot.axle_track", "must be positive metres");
  Require(r.mass > 0.0, "robot.mass", "must be positive kilograms");
  Require(r.drive_load_fraction > 0.0 && r.drive_load_fraction <= 1.0,
          "robot.drive_load_fraction", "must be in (0, 1]");
  Require(r.wheel_max_speed >= 0.0, "robot.wheel_max_speed", "must be >= 0 rad/s");
  Require(r.wheel_max_accel > 0.0, "robot.wheel_max_accel", "must be > 0 rad/s^2");
  Require(r.wheel_max_force >= 0.0 && r.wheel_friction >= 0.0 && r.castor_rolling_resistance >= 0.0,
          "robot.wheel_max_force/wheel_friction/castor_rolling_resistance", "must be >= 0");
  const LidarConfig& l = s.lidar;
  Require(l.beams >= 1, "lidar.beams", "must be at least 1");
  Require(l.rate_hz > 0.0, "lidar.rate_hz", "must be positive");
  Require(l.range_min >= 0.0 && l.range_max > l.range_min, "lidar.range_max",
          "must exceed range_min >= 0");
  Require(l.noise_a >= 0.0 && l.noise_b >= 0.0, "lidar.noise_a/noise_b", "must be >= 0");
  Require(l.dropout >= 0.0 && l.dropout <= 1.0, "lidar.dropout", "must be in [0, 1]");
  const OdometryConfig& o = s.odometry;
  Require(o.ticks_per_rev >= 1, "odometry.ticks_per_rev", "must be at least 1");
  Require(o.tick_noise >= 0.0 && o.tick_noise <= 1.0, "odometry.tick_noise", "must be in [0, 1]");
  // One update per physics step at most: a faster rate would see no new ticks.
  Require(o.rate_hz > 0.0 && o.rate_hz <= (1.0 + 1e-9) / dt, "odometry.rate_hz",
          "must be positive and at most the physics rate 1/dt");
  Require(!o.wheel_radius || *o.wheel_radius > 0.0, "odometry.wheel_radius", "must be positive metres");
  Require(!o.axle_track || *o.axle_track > 0.0, "odometry.axle_track", "must be positive metres");
}

b2Vec2 ToB2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }

// Counts the robot's touching contacts (each obstacle fixture it touches is one), and per
// moving obstacle the touches and how the last one began.
class ContactCounter final : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override {
    if (!Involves(contact)) return;
    ++touching_;
    b2WorldManifold wm;
    contact->GetWorldManifold(&wm);
    const int n = contact->GetManifold()->pointCount;
    Vec2 sum = Vec2::Zero();
    for (int i = 0; i < n; ++i) {
      sum += Vec2(static_cast<double>(wm.points[i].x), static_cast<double>(wm.points[i].y));
    }
    if (n > 0) last_begin_point_ = sum / n;
    const bool robot_is_a = contact->GetFixtureA()->GetBody() == robot_;
    const b2Body* other = robot_is_a ? contact->GetFixtureB()->GetBody()
                                     : contact->GetFixtureA()->GetBody();
    const int k = internal::MoverWorld::IndexOf(other);
    if (k < 0 || k >= static_cast<int>(mover_touching_.size())) return;
    ++mover_touching_[static_cast<std::size_t>(k)];
    // Velocities as the step that found the touch began: the robot's from the last step,
    // the mover's as set for this one. wm.normal points from A to B.
    const b2Vec2 normal = robot_is_a ? wm.normal : -wm.normal;
    const b2Vec2 at(static_cast<float>(last_begin_point_.x()),
                    static_cast<float>(last_begin_point_.y()));
    MoverContact& c = mover_begin_[static_cast<std::size_t>(k)];
    c.mover = k;
    c.point = last_begin_point_;
    c.robot_speed = static_cast<double>(b2Dot(robot_->GetLinearVelocityFromWorldPoint(at), normal));
    c.mover_speed = -static_cast<double>(b2Dot(other->GetLinearVelocity(), normal));
    c.robot_struck = c.robot_speed >= c.mover_speed;
  }
  void EndContact(b2Contact* contact) override {
    if (!Involves(contact)) return;
    --touching_;
    const b2Body* a = contact->GetFixtureA()->GetBody();
    const b2Body* other = a == robot_ ? contact->GetFixtureB()->GetBody() : a;
    const int k = internal::MoverWorld::IndexOf(other);
    if (k >= 0 && k < static_cast<int>(mover_touching_.size())) {
      --mover_touching_[static_cast<std::size_t>(k)];
    }
  }
  void set_robot(const b2Body* robot, int movers) {
    robot_ = robot;
    mover_touching_.assign(static_cast<std::size_t>(movers), 0);
    mover_begin_.assign(static_cast<std::size_t>(movers), MoverContact{});
  }
  int touching() const { return touching_; }
  const Vec2& last_begin_point() const { return last_begin_point_; }
  bool touching_mover(int k) const { return mover_touching_[static_cast<std::size_t>(k)] > 0; }
  const MoverContact& mover_begin(int k) const { return mover_begin_[static_cast<std::size_t>(k)]; }

 private:
  bool Involves(b2Contact* c) const {
    return c->GetFixtureA()->GetBody() == robot_ || c->GetFixtureB()->GetBody() == robot_;
  }
  const b2Body* robot_ = nullptr;
  int touching_ = 0;
  Vec2 last_begin_point_ = Vec2::Zero();
  std::vector<int> mover_touching_;
  std::vector<MoverContact> mover_begin_;
};

// Lower bound, metres, on the distance between anything inside AABB `a` and anything inside
// AABB `b` (0 when they overlap).
double AabbGap(const b2AABB& a, const b2AABB& b) {
  const double dx = std::max({0.0, static_cast<double>(b.lowerBound.x - a.upperBound.x),
                              static_cast<double>(a.lowerBound.x - b.upperBound.x)});
  const double dy = std::max({0.0, static_cast<double>(b.lowerBound.y - a.upperBound.y),
                              static_cast<double>(a.lowerBound.y - b.upperBound.y)});
  return std::sqrt(dx * dx + dy * dy);
}

// A fixture child the broad phase reported, with the lower bound on its distance.
struct ClearanceCandidate {
  const b2Fixture* fixture;
  int child;
  double gap;  // m, AabbGap of the body's and the child's tight AABBs
};

// Collects the obstacle fixtures the broad phase reports near the body, with their AABB gaps.
class CandidateCollector final : public b2QueryCallback {
 public:
  CandidateCollector(const b2Body* robot, const b2AABB& body_box,
                     std::vector<ClearanceCandidate>* out)
      : robot_(robot), body_box_(body_box), out_(out) {}
  bool ReportFixture(b2Fixture* fixture) override {
    // The robot itself, and the moving obstacles (Simulation::MoverDistance measures those).
    if (fixture->GetBody()->GetType() != b2_staticBody) return true;
    // A chain reports once per child proxy, but the callback is not told which: take all
    // its children the first time.
    for (const ClearanceCandidate& c : *out_) {
      if (c.fixture == fixture) return true;
    }
    const int children = fixture->GetShape()->GetChildCount();
    for (int child = 0; child < children; ++child) {
      out_->push_back({fixture, child, AabbGap(body_box_, fixture->GetAABB(child))});
    }
    return true;
  }

 private:
  const b2Body* robot_;
  b2AABB body_box_;
  std::vector<ClearanceCandidate>* out_;
};

// Exact distance (GJK, b2Distance, on the exact shapes) from the robot's true body polygon to
// one obstacle child, 0 when touching.
double BodyDistance(const b2Body* robot, const b2DistanceProxy& body, const b2Fixture& fixture,
                    int child, const std::vector<internal::ObstacleShape>& shapes) {
  const b2Shape* shape = fixture.GetShape();
  b2DistanceInput in;
  in.proxyA = body;
  in.proxyB.Set(shape, child);
  in.transformA = robot->GetTransform();
  in.transformB = fixture.GetBody()->GetTransform();
  // Skins are a Box2D artefact, not geometry: measure the polygons' cores, and take a
  // circle's true radius off by hand (a static circle's fixture carries kCircleSkin).
  in.useRadii = false;
  b2SimplexCache cache;
  cache.count = 0;
  b2DistanceOutput out;
  b2Distance(&out, &cache, &in);
  double d = static_cast<double>(out.distance);
  if (shape->GetType() == b2Shape::e_circle) {
    d -= static_cast<double>(internal::IsObstacleFixture(fixture) ? internal::ShapeOf(fixture, shapes).circle.m_radius
                                      : shape->m_radius);
  }
  return std::max(0.0, d);
}

// A candidate whose AABB gap exceeds the nearest distance found so far by more than this
// (metres) cannot be nearer, and is not measured. The AABBs hold the exact shapes (and the
// polygons' 1 cm skins besides), so the gap is a true lower bound; the margin only covers
// GJK's float rounding (~1e-6 m at the coordinates of a scenario), which could otherwise put
// a measured distance a hair below its own bound. The minimum is the same as measuring all.
constexpr double kGapMargin = 1e-3;

}  // namespace

struct Simulation::Impl {
  Impl(const Scenario& s, std::uint64_t seed)
      : scenario((CheckModel(s), s)),
        world(b2Vec2(0.0f, 0.0f)),
        mass(internal::RobotMassProperties(s.robot)),
        traction(s.robot, mass),
        odometry(s.odometry, s.robot.geometry, s.start, seed),
        body_shape(internal::MakePolygonShape(BodyPolygon(s.robot), "robot.body_polygon")) {
    world.SetContactListener(&contacts_listener);
    world.SetAllowSleeping(false);  // a resting robot must still feel its motors

    b2BodyDef ground_def;
    obstacle_shapes = internal::AddObstacles(world.CreateBody(&ground_def), s.world);

    robot = internal::AddRobotBody(&world, s);
    // Box2D's own mass data would put the centre of mass at the polygon's centroid; the
    // loads put it near the axle (world_builder.h), and I is the plate's about that point.
    b2MassData md;
    md.mass = static_cast<float>(mass.mass);
    md.center = ToB2(mass.center);
    md.I = static_cast<float>(mass.inertia + mass.mass * mass.center.squaredNorm());
    robot->SetMassData(&md);
    contacts_listener.set_robot(robot, static_cast<int>(s.world.movers.size()));

    caster = internal::MakeCaster(s.lidar.caster, &world, robot, &obstacle_shapes);
    if (!s.world.movers.empty()) {
      movers.emplace(s, &world, robot);
      caster = internal::WithMovers(std::move(caster), &*movers);
      was_touching_mover.assign(s.world.movers.size(), false);
      contacts.movers.reserve(16);
    }
    lidar.emplace(s.lidar, s.robot.geometry.lidar_mount, seed, caster.get());
    body_proxy.Set(&body_shape, 0);
    candidates.reserve(16);
  }

  // Robot frame pose with Box2D's unwrapped angle (for interpolation within a step).
  Pose2 RawPose() const {
    const b2Vec2 p = robot->GetPosition();
    return {static_cast<double>(p.x), static_cast<double>(p.y),
            static_cast<double>(robot->GetAngle())};
  }
  double Time() const { return static_cast<double>(steps) * scenario.physics.dt; }

  const Scenario& scenario;
  ContactCounter contacts_listener;  // declared before the world: outlives it
  b2World world;
  b2Body* robot = nullptr;
  std::vector<internal::ObstacleShape> obstacle_shapes;  // the static fixtures' true shapes
  std::optional<internal::MoverWorld> movers;  // when the scenario has moving obstacles
  std::unique_ptr<internal::RayCaster> caster;
  MassProperties mass;
  internal::TractionDrive traction;
  internal::Odometry odometry;
  std::optional<internal::Lidar> lidar;  // needs the world and the robot body first
  b2PolygonShape body_shape;             // the true body polygon (clearance)
  b2DistanceProxy body_proxy;            // of body_shape, for GJK
  // Clearance's scratch list, kept so that the step loop does not allocate once warm.
  mutable std::vector<ClearanceCandidate> candidates;
  WheelState wheels;
  ContactStats contacts;
  bool was_touching = false;
  std::vector<bool> was_touching_mover;
  std::vector<Vec2> body_local = BodyPolygon(scenario.robot);  // the true body, robot frame
  std::int64_t steps = 0;
};

Simulation::Simulation(const Scenario& scenario, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(scenario, seed)) {}

Simulation::~Simulation() = default;

void Simulation::SetWheelSetpoints(const planners::WheelSpeeds& setpoints) {
  if (!std::isfinite(setpoints.left) || !std::isfinite(setpoints.right)) {
    throw std::invalid_argument("simulation: wheel set-points must be finite rad/s");
  }
  impl_->wheels.left_setpoint = setpoints.left;
  impl_->wheels.right_setpoint = setpoints.right;
}

void Simulation::Step() {
  Impl& m = *impl_;
  const Scenario& s = m.scenario;
  const double dt = s.physics.dt;
  WheelState& w = m.wheels;
  w.left_speed = internal::MotorStep(w.left_speed, w.left_setpoint, s.robot.wheel_max_speed,
                                     s.robot.wheel_max_accel, dt);
  w.right_speed = internal::MotorStep(w.right_speed, w.right_setpoint, s.robot.wheel_max_speed,
                                      s.robot.wheel_max_accel, dt);
  if (s.robot.drive == DriveModel::kTraction) {
    m.traction.Apply(m.robot, w.left_speed, w.right_speed, dt);
  } else {
    internal::SetIdealVelocity(m.robot, s.robot.geometry, w.left_speed, w.right_speed, dt);
  }
  const double t0 = m.Time();
  const Pose2 before = m.RawPose();
  if (m.movers) m.movers->Advance(t0, static_cast<double>(m.steps + 1) * dt, m.body_local);
  m.world.Step(static_cast<float>(dt), s.physics.velocity_iterations, s.physics.position_iterations);
  ++m.steps;
  const double t1 = m.Time();

  // Contact episodes: from touching nothing to touching something. Box2D reports a touch
  // during the step that finds it, so times are good to one step.
  const bool touching = m.contacts_listener.touching() > 0;
  if (touching && !m.was_touching) {
    if (m.contacts.count == 0) {
      m.contacts.first_time = t1;
      m.contacts.first_point = m.contacts_listener.last_begin_point();
    }
    ++m.contacts.count;
  }
  if (touching) m.contacts.total_time += dt;
  m.was_touching = touching;
  for (std::size_t k = 0; k < m.was_touching_mover.size(); ++k) {
    const bool now = m.contacts_listener.touching_mover(static_cast<int>(k));
    if (now && !m.was_touching_mover[k]) {
      MoverContact c = m.contacts_listener.mover_begin(static_cast<int>(k));
      c.time = t1;
      m.contacts.movers.push_back(c);
    }
    m.was_touching_mover[k] = now;
  }

  m.odometry.IntegrateWheels(w.left_speed, w.right_speed, dt);
  m.odometry.MaybeUpdate(t1);
  m.lidar->Advance(t0, before, t1, m.RawPose());
}

double Simulation::time() const { return impl_->Time(); }
std::int64_t Simulation::steps() const { return impl_->steps; }

Pose2 Simulation::true_pose() const {
  Pose2 p = impl_->RawPose();
  p.theta = planners::WrapAngle(p.theta);
  return p;
}

double Simulation::true_forward_speed() const {
  const b2Body* b = impl_->robot;
  const b2Vec2 v = b->GetLinearVelocityFromLocalPoint(b2Vec2(0.0f, 0.0f));  // axle centre
  const double a = static_cast<double>(b->GetAngle());
  return static_cast<double>(v.x) * std::cos(a) + static_cast<double>(v.y) * std::sin(a);
}

double Simulation::true_yaw_rate() const {
  return static_cast<double>(impl_->robot->GetAngularVelocity());
}

Pose2 Simulation::odometry_pose() const { return impl_->odometry.pose(); }
double Simulation::odometry_yaw_rate() const { return impl_->odometry.yaw_rate(); }
std::int64_t Simulation::left_ticks() const { return impl_->odometry.left_ticks(); }
std::int64_t Simulation::right_ticks() const { return impl_->odometry.right_ticks(); }
WheelState Simulation::wheels() const { return impl_->wheels; }
bool Simulation::scan_ready() const { return impl_->lidar->scan_ready(); }
const planners::Scan& Simulation::TakeScan() { return impl_->lidar->Take(); }
bool Simulation::in_contact() const { return impl_->was_touching; }
const ContactStats& Simulation::contacts() const { return impl_->contacts; }

int Simulation::mover_count() const { return impl_->movers ? impl_->movers->count() : 0; }
Vec2 Simulation::mover_position(int k) const { return impl_->movers->position(k); }
Vec2 Simulation::mover_velocity(int k) const { return impl_->movers->velocity(k); }
double Simulation::MoverDistance(int k) const {
  return impl_->movers->Distance(k, true_pose(), impl_->body_local);
}

double Simulation::Clearance(double search_radius) const {
  return Clearance(search_radius, search_radius);
}

double Simulation::Clearance(double search_radius, double upper_bound) const {
  const Impl& m = *impl_;
  b2AABB body_box;
  m.body_shape.ComputeAABB(&body_box, m.robot->GetTransform(), 0);
  // Anything within `reach` of the body has its AABB within `reach` of the body's AABB.
  const float grow = static_cast<float>(std::min(search_radius, upper_bound));
  b2AABB box = body_box;
  box.lowerBound -= b2Vec2(grow, grow);
  box.upperBound += b2Vec2(grow, grow);
  m.candidates.clear();
  CandidateCollector collect(m.robot, body_box, &m.candidates);
  m.world.QueryAABB(&collect, box);
  // Nearest bound first: the first measurement then usually rules out all the others.
  std::sort(m.candidates.begin(), m.candidates.end(),
            [](const ClearanceCandidate& a, const ClearanceCandidate& b) { return a.gap < b.gap; });
  double best = std::numeric_limits<double>::infinity();
  for (const ClearanceCandidate& c : m.candidates) {
    if (c.gap > best + kGapMargin) break;  // sorted: the rest are farther still
    best = std::min(best, BodyDistance(m.robot, m.body_proxy, *c.fixture, c.child,
                                       m.obstacle_shapes));
    if (best <= 0.0) break;  // touching: nothing can be nearer
  }
  return std::min(best, search_radius);
}

bool Simulation::StateFinite() const {
  const Impl& m = *impl_;
  const b2Vec2 v = m.robot->GetLinearVelocity();
  return planners::IsFinite(m.RawPose()) && std::isfinite(v.x) && std::isfinite(v.y) &&
         std::isfinite(m.robot->GetAngularVelocity()) && std::isfinite(m.wheels.left_speed) &&
         std::isfinite(m.wheels.right_speed) && planners::IsFinite(m.odometry.pose()) &&
         std::isfinite(m.odometry.yaw_rate());
}

std::uint64_t Simulation::StateHash() const {
  const Impl& m = *impl_;
  internal::Fnv1a h;
  h.Add(m.steps);
  const Pose2 p = m.RawPose();
  h.Add(p.x);
  h.Add(p.y);
  h.Add(p.theta);
  const b2Vec2 v = m.robot->GetLinearVelocity();
  h.Add(static_cast<double>(v.x));
  h.Add(static_cast<double>(v.y));
  h.Add(static_cast<double>(m.robot->GetAngularVelocity()));
  h.Add(m.wheels.left_setpoint);
  h.Add(m.wheels.right_setpoint);
  h.Add(m.wheels.left_speed);
  h.Add(m.wheels.right_speed);
  h.Add(m.odometry.left_ticks());
  h.Add(m.odometry.right_ticks());
  const Pose2 o = m.odometry.pose();
  h.Add(o.x);
  h.Add(o.y);
  h.Add(o.theta);
  h.Add(m.odometry.yaw_rate());
  // The last complete scan: what a planner would see next.
  const planners::Scan& scan = m.lidar->latest();
  h.Add(scan.stamp_s);
  for (double r : scan.ranges) h.Add(r);
  h.Add(static_cast<std::int64_t>(m.contacts.count));
  h.Add(m.contacts.total_time);
  if (m.movers) {  // absent from the hash of a world without movers, as it always was
    for (int k = 0; k < m.movers->count(); ++k) {
      h.Add(m.movers->position(k).x());
      h.Add(m.movers->position(k).y());
      h.Add(m.movers->velocity(k).x());
      h.Add(m.movers->velocity(k).y());
    }
    h.Add(static_cast<std::int64_t>(m.contacts.movers.size()));
  }
  return h.value();
}

}  // namespace depbench::sim
