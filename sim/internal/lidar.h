// The RPLIDAR-A1-like scanner (docs/simulator.md, "LiDAR").
#pragma once

#include <cstdint>
#include <vector>

#include <box2d/box2d.h>

#include "planners/scan.h"
#include "sim/internal/ray_caster.h"
#include "sim/rng.h"
#include "sim/scenario.h"

namespace depbench::sim::internal {

/// Casts the beams of consecutive revolutions as simulated time passes. Revolution k spans
/// [k T, (k + 1) T) with T = 1 / rate_hz. Rotating: beam i of revolution k is taken at
/// (k + (i + 0.5) / N) T, the middle of its 1/N share of the turn. Not rotating: all beams of
/// revolution k at (k + 1) T. Two scan buffers: beams fill one while the other holds the
/// last complete revolution; they swap when a revolution completes (no allocation).
class Lidar {
 public:
  /// `caster` finds each beam's nearest hit; it must outlive the Lidar.
  Lidar(const LidarConfig& config, const Pose2& mount, std::uint64_t seed, RayCaster* caster);

  /// Casts every beam due in (t0, t1], each from the sensor pose at its own time: the
  /// robot pose is interpolated linearly between `robot0` at t0 and `robot1` at t1 (theta
  /// unwrapped, as Box2D keeps it), which is exact to first order in the step.
  void Advance(double t0, const Pose2& robot0, double t1, const Pose2& robot1);
  /// The same, given cos and sin of robot0.theta (the simulator has them for the step).
  void Advance(double t0, const Pose2& robot0, double t1, const Pose2& robot1, double cos0,
               double sin0);

  bool scan_ready() const { return ready_; }
  const planners::Scan& Take() {
    ready_ = false;
    return published_;
  }
  const planners::Scan& latest() const { return published_; }

  /// The range one beam reports from sensor position `from` along unit `direction` (world
  /// frame), noise and dropout included; kNoReturn for nothing in range.
  double Cast(const b2Vec2& from, double dir_x, double dir_y);

 private:
  double BeamTime(std::int64_t beam) const;
  // The far end of a beam from `from` along unit (dir_x, dir_y): range_max away, in float.
  b2Vec2 RayEnd(const b2Vec2& from, double dir_x, double dir_y) const;
  // The range reported for a cast's result along the float segment `d` the caster used:
  // dropout and noise drawn here, in beam order; kNoReturn for nothing in range.
  double Measure(bool hit, float fraction, const b2Vec2& d);
  // rad: the largest turn within one step that Advance rotates by series (the first
  // omitted terms, phi^10 / 10! and phi^11 / 11!, are under 3e-20 there); a 200 Hz step
  // turns by under 0.02 rad below 4 rad/s.
  static constexpr double kSeriesTurn = 0.05;

  LidarConfig config_;
  Pose2 mount_;
  RayCaster* caster_;
  Rng range_rng_;
  Rng dropout_rng_;
  std::int64_t next_beam_ = 0;  // beams cast since t = 0 (revolution = next_beam_ / N)
  int beam_in_turn_ = 0;        // next_beam_ mod N, counted (no division per beam)
  double beam_period_;          // s, T / N
  bool fov_;                    // lidar.angle_min/max given: beams over that sector only
  double increment_;            // rad between beams with a field of view, else 0
  std::vector<double> dir_x_;   // beam directions in the robot frame (mount yaw included)
  std::vector<double> dir_y_;
  planners::Scan building_;
  planners::Scan published_;
  bool ready_ = false;
};

}  // namespace depbench::sim::internal
