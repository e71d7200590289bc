#include "sim/internal/lidar.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace depbench::sim::internal {
namespace {

// Keeps the closest hit: returning the fraction clips the ray there, so Box2D stops
// testing fixtures beyond it; the robot's own body is skipped (-1: ignore, go on).
class ClosestHit final : public b2RayCastCallback {
 public:
  explicit ClosestHit(const b2Body* ignore) : ignore_(ignore) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (fixture->GetBody() == ignore_) return -1.0f;
    hit_ = true;
    fraction_ = fraction;
    return fraction;
  }
  bool hit() const { return hit_; }
  float fraction() const { return fraction_; }

 private:
  const b2Body* ignore_;
  bool hit_ = false;
  float fraction_ = 1.0f;
};

}  // namespace

Lidar::Lidar(const LidarConfig& config, const Pose2& mount, std::uint64_t seed,
             const b2World* world, const b2Body* robot)
    : config_(config),
      mount_(mount),
      world_(world),
      robot_(robot),
      range_rng_(StreamSeed(seed, static_cast<std::uint64_t>(Stream::kLidarRange))),
      dropout_rng_(StreamSeed(seed, static_cast<std::uint64_t>(Stream::kLidarDropout))),
      beam_period_(1.0 / (config.rate_hz * config.beams)) {
  const std::size_t n = static_cast<std::size_t>(config.beams);
  for (planners::Scan* scan : {&building_, &published_}) {
    scan->ranges.assign(n, planners::kNoReturn);
    scan->angles.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      scan->angles[i] = planners::WrapAngle(2.0 * std::numbers::pi * static_cast<double>(i) /
                                            static_cast<double>(n));
    }
    scan->range_min = config.range_min;
    scan->range_max = config.range_max;
    scan->stamp_s = 0.0;
  }
  dir_x_.resize(n);
  dir_y_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    dir_x_[i] = std::cos(mount.theta + published_.angles[i]);
    dir_y_[i] = std::sin(mount.theta + published_.angles[i]);
  }
}

double Lidar::BeamTime(std::int64_t beam) const {
  if (config_.rotating) return (static_cast<double>(beam) + 0.5) * beam_period_;
  const std::int64_t revolution = beam / config_.beams;
  return static_cast<double>((revolution + 1) * config_.beams) * beam_period_;
}

double Lidar::Cast(const b2Vec2& from, double dir_x, double dir_y) {
  const b2Vec2 to(from.x + static_cast<float>(config_.range_max * dir_x),
                  from.y + static_cast<float>(config_.range_max * dir_y));
  ClosestHit hit(robot_);
  // Box2D asserts (aborts) on a ray of zero float length: a range_max below float
  // resolution at `from`, or a body thrown to non-finite coordinates (the runner then ends
  // the run as "error"). Such a beam sees nothing.
  const b2Vec2 seg = to - from;
  if (std::isfinite(seg.x) && std::isfinite(seg.y) && seg.LengthSquared() > 0.0f) {
    world_->RayCast(&hit, from, to);
  }
  // Draw the dropout for every beam so that the dropout stream does not depend on what
  // the beams hit.
  const bool dropped = config_.dropout > 0.0 && dropout_rng_.Uniform() < config_.dropout;
  if (!hit.hit() || dropped) return planners::kNoReturn;
  const b2Vec2 d = to - from;  // the float segment Box2D used
  double range = static_cast<double>(hit.fraction()) * static_cast<double>(d.Length());
  const double sigma = config_.noise_a + config_.noise_b * range;
  if (sigma > 0.0) range += sigma * range_rng_.Normal();
  // The sensor reports nothing for a measured range outside its limits.
  if (range < config_.range_min || range > config_.range_max) return planners::kNoReturn;
  return range;
}

void Lidar::Advance(double t0, const Pose2& robot0, double t1, const Pose2& robot1) {
  const std::int64_t n = config_.beams;
  const double span = t1 - t0;
  for (;;) {
    const double t = BeamTime(next_beam_);
    if (t > t1 + 1e-9 * span) break;
    const double s = span > 0.0 ? std::clamp((t - t0) / span, 0.0, 1.0) : 1.0;
    const double x = robot0.x + s * (robot1.x - robot0.x);
    const double y = robot0.y + s * (robot1.y - robot0.y);
    const double theta = robot0.theta + s * (robot1.theta - robot0.theta);
    const double c = std::cos(theta), sn = std::sin(theta);
    const b2Vec2 from(static_cast<float>(x + c * mount_.x - sn * mount_.y),
                      static_cast<float>(y + sn * mount_.x + c * mount_.y));
    const std::size_t i = static_cast<std::size_t>(next_beam_ % n);
    building_.ranges[i] =
        Cast(from, c * dir_x_[i] - sn * dir_y_[i], sn * dir_x_[i] + c * dir_y_[i]);
    ++next_beam_;
    if (next_beam_ % n == 0) {  // revolution complete: publish it
      building_.stamp_s = t;
      std::swap(building_, published_);
      ready_ = true;
    }
  }
}

}  // namespace depbench::sim::internal
