#include "sim/internal/lidar.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace depbench::sim::internal {
Lidar::Lidar(const LidarConfig& config, const Pose2& mount, std::uint64_t seed, RayCaster* caster)
    : config_(config),
      mount_(mount),
      caster_(caster),
      range_rng_(StreamSeed(seed, static_cast<std::uint64_t>(Stream::kLidarRange))),
      dropout_rng_(StreamSeed(seed, static_cast<std::uint64_t>(Stream::kLidarDropout))),
      beam_period_(1.0 / (config.rate_hz * config.beams)),
      fov_(config.angle_min.has_value() && config.angle_max.has_value() && config.beams >= 2),
      increment_(fov_ ? (*config.angle_max - *config.angle_min) / (config.beams - 1) : 0.0) {
  const std::size_t n = static_cast<std::size_t>(config.beams);
  for (planners::Scan* scan : {&building_, &published_}) {
    scan->ranges.assign(n, planners::kNoReturn);
    scan->angles.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      scan->angles[i] = fov_ ? planners::WrapAngle(*config.angle_min + static_cast<double>(i) * increment_)
                             : planners::WrapAngle(2.0 * std::numbers::pi * static_cast<double>(i) /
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
  if (fov_ && config_.rotating) {
    // The head turns once per revolution; beam k of the field of view is taken when it
    // points the middle of its increment past angle_min (the turn starts at angle_min).
    const std::int64_t revolution = beam / config_.beams;
    const double k = static_cast<double>(beam % config_.beams);
    return (static_cast<double>(revolution) + (k + 0.5) * increment_ / (2.0 * std::numbers::pi)) /
           config_.rate_hz;
  }
  if (config_.rotating) return (static_cast<double>(beam) + 0.5) * beam_period_;
  const std::int64_t revolution = beam / config_.beams;
  return static_cast<double>((revolution + 1) * config_.beams) * beam_period_;
}

b2Vec2 Lidar::RayEnd(const b2Vec2& from, double dir_x, double dir_y) const {
  return b2Vec2(from.x + static_cast<float>(config_.range_max * dir_x),
                from.y + static_cast<float>(config_.range_max * dir_y));
}

double Lidar::Cast(const b2Vec2& from, double dir_x, double dir_y) {
  const b2Vec2 to = RayEnd(from, dir_x, dir_y);
  float fraction = 1.0f;
  const bool hit = caster_->Cast(from, to, &fraction);
  return Measure(hit, fraction, to - from);
}

double Lidar::Measure(bool hit, float fraction, const b2Vec2& d) {
  // Draw the dropout for every beam so that the dropout stream does not depend on what
  // the beams hit.
  const bool dropped = config_.dropout > 0.0 && dropout_rng_.Uniform() < config_.dropout;
  if (!hit || dropped) return planners::kNoReturn;
  double range = static_cast<double>(fraction) * static_cast<double>(d.Length());
  const double sigma = config_.noise_a + config_.noise_b * range;
  if (sigma > 0.0) range += sigma * range_rng_.Normal();
  // The sensor reports nothing for a measured range outside its limits.
  if (range < config_.range_min || range > config_.range_max) return planners::kNoReturn;
  return range;
}

void Lidar::Advance(double t0, const Pose2& robot0, double t1, const Pose2& robot1) {
  Advance(t0, robot0, t1, robot1, std::cos(robot0.theta), std::sin(robot0.theta));
}

void Lidar::Advance(double t0, const Pose2& robot0, double t1, const Pose2& robot1, double c0,
                    double s0) {
  const int n = config_.beams;
  const double span = t1 - t0;
  const double turn = robot1.theta - robot0.theta;
  // The beams due in this step, a batch at a time: first every beam's time, origin and
  // direction (independent of each other, so the CPU overlaps them), then the casts in order.
  constexpr int kBatch = 32;
  RayCaster::Ray batch[kBatch];
  bool hit[kBatch];
  float fraction[kBatch];
  for (;;) {
    int due = 0;
    for (int i = beam_in_turn_; due < kBatch; ++due) {
      const double t = BeamTime(next_beam_ + due);
      if (t > t1 + 1e-9 * span) break;
      const double s = span > 0.0 ? std::clamp((t - t0) / span, 0.0, 1.0) : 1.0;
      const double x = robot0.x + s * (robot1.x - robot0.x);
      const double y = robot0.y + s * (robot1.y - robot0.y);
      // The heading at the beam's time, theta0 + s turn, as the start heading turned by
      // phi = s turn, with cos and sin of phi by their series to phi^8 and phi^9 (the
      // remainders are under 3e-20 for |phi| <= kSeriesTurn). This agrees with cos and sin of
      // the interpolated heading to a unit or two in the last place of a double (1e-16), far
      // below the float resolution of the ray Box2D is given, so the casts see the same
      // floats (lidar_heading_test). Larger turns (a tumbling body) call cos and sin.
      const double phi = s * turn;
      double c, sn;
      if (std::fabs(phi) <= kSeriesTurn) {
        const double p2 = phi * phi;
        const double cos_phi =
            1.0 - p2 * (0.5 - p2 * (1.0 / 24.0 - p2 * (1.0 / 720.0 - p2 * (1.0 / 40320.0))));
        const double sin_phi =
            phi * (1.0 - p2 * (1.0 / 6.0 - p2 * (1.0 / 120.0 -
                                                 p2 * (1.0 / 5040.0 - p2 * (1.0 / 362880.0)))));
        c = c0 * cos_phi - s0 * sin_phi;
        sn = s0 * cos_phi + c0 * sin_phi;
      } else {
        const double theta = robot0.theta + phi;
        c = std::cos(theta);
        sn = std::sin(theta);
      }
      const std::size_t k = static_cast<std::size_t>(i);
      const b2Vec2 from(static_cast<float>(x + c * mount_.x - sn * mount_.y),
                        static_cast<float>(y + sn * mount_.x + c * mount_.y));
      batch[due] = {t, from, RayEnd(from, c * dir_x_[k] - sn * dir_y_[k], sn * dir_x_[k] + c * dir_y_[k])};
      if (++i == n) i = 0;
    }
    // Moving obstacles are cast where they are at each beam's own time.
    caster_->CastBatch(batch, due, hit, fraction);
    for (int b = 0; b < due; ++b) {
      const RayCaster::Ray& beam = batch[b];
      building_.ranges[static_cast<std::size_t>(beam_in_turn_)] =
          Measure(hit[b], fraction[b], beam.p2 - beam.p1);
      ++next_beam_;
      if (++beam_in_turn_ == n) {  // revolution complete: publish it
        beam_in_turn_ = 0;
        building_.stamp_s = beam.t;
        std::swap(building_, published_);
        ready_ = true;
      }
    }
    if (due < kBatch) break;
  }
}

}  // namespace depbench::sim::internal
