#include "planners/guide/guide.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "planners/scan_points.h"

namespace depbench::planners::guide {
namespace {

// Hit scores (GuideConfig::clear_beams): a return adds kHit, a beam passing through takes 1,
// capped at kMaxScore, so a cell seen three times needs five passes to clear.
constexpr std::uint8_t kHit = 2;
constexpr std::uint8_t kOccupied = 2;
constexpr std::uint8_t kMaxScore = 6;
// Chamfer weights: a straight step 10, a diagonal 14 (10 sqrt 2 rounded), in tenths of a cell.
constexpr std::int32_t kStraight = 10;
constexpr std::int32_t kDiagonal = 14;
constexpr std::int32_t kFar = std::numeric_limits<std::int32_t>::max() / 2;
// Cell cost factor in tenths: 10 in the open, up to 40 at the inflation edge.
constexpr std::int32_t kBaseCost = 10;
constexpr std::int32_t kEdgeExtra = 30;
// A robot this far off its path (metres) replans at once.
constexpr double kOffPath = 1.0;

bool Fail(std::string* error, const char* message) {
  if (error) *error = message;
  return false;
}

bool In(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

const char* ToString(GuideMode mode) {
  switch (mode) {
    case GuideMode::kNone: return "none";
    case GuideMode::kGrid: return "grid";
  }
  return "none";
}

bool ParseGuideMode(const std::string& text, GuideMode* mode) {
  for (const GuideMode m : {GuideMode::kNone, GuideMode::kGrid}) {
    if (text == ToString(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

bool GuideConfig::Validate(std::string* error) const {
  if (!In(cell_size, 0.02, 1.0)) return Fail(error, "guide.cell_size: must be in [0.02, 1] m");
  if (!In(inflation_margin, 0.0, 2.0)) {
    return Fail(error, "guide.inflation_margin: must be in [0, 2] m");
  }
  if (!In(cost_distance, 0.0, 5.0)) return Fail(error, "guide.cost_distance: must be in [0, 5] m");
  if (!In(lookahead, 0.1, 20.0)) return Fail(error, "guide.lookahead: must be in [0.1, 20] m");
  if (!In(replan_period, 0.0, 60.0)) {
    return Fail(error, "guide.replan_period: must be in [0, 60] s");
  }
  if (!In(window_margin, 0.0, 100.0)) {
    return Fail(error, "guide.window_margin: must be in [0, 100] m");
  }
  if (!In(mark_range, 0.1, 100.0)) return Fail(error, "guide.mark_range: must be in [0.1, 100] m");
  return true;
}

Guide::Guide(const GuideConfig& config) : config_(config) {}

void Guide::Reset() {
  counts_ = GuideCounts{};
  begun_ = enabled_ = false;
  width_ = height_ = 0;
  score_.clear();
  path_.clear();
  path_index_ = 0;
  next_replan_ = 0.0;
  force_replan_ = true;
}

bool Guide::Begin(const Vec2& start, const Vec2& goal) {
  begun_ = true;
  enabled_ = false;
  const double m = config_.window_margin;
  const Vec2 lo = start.cwiseMin(goal) - Vec2(m, m);
  const Vec2 hi = start.cwiseMax(goal) + Vec2(m, m);
  const double w = std::ceil((hi.x() - lo.x()) / config_.cell_size);
  const double h = std::ceil((hi.y() - lo.y()) / config_.cell_size);
  if (!(w >= 1.0 && h >= 1.0 && w * h <= static_cast<double>(kMaxCells))) return false;
  origin_ = lo;
  width_ = static_cast<int>(w);
  height_ = static_cast<int>(h);
  const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  score_.assign(n, 0);
  dist_.assign(n, kFar);
  g_.assign(n, kFar);
  parent_.assign(n, -1);
  closed_.assign(n, 0);
  enabled_ = true;
  return true;
}

int Guide::CellOf(const Vec2& p) const {
  const double fx = std::floor((p.x() - origin_.x()) / config_.cell_size);
  const double fy = std::floor((p.y() - origin_.y()) / config_.cell_size);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return -1;
  return static_cast<int>(fy) * width_ + static_cast<int>(fx);
}

Vec2 Guide::Centre(int cell) const {
  return origin_ + config_.cell_size * Vec2((cell % width_) + 0.5, (cell / width_) + 0.5);
}

void Guide::MarkPoint(const Vec2& p) {
  if (!enabled_) return;
  const int c = CellOf(p);
  if (c >= 0) score_[static_cast<std::size_t>(c)] = kMaxScore;
}

bool Guide::Occupied(const Vec2& p) const {
  if (!enabled_) return false;
  const int c = CellOf(p);
  return c >= 0 && score_[static_cast<std::size_t>(c)] >= kOccupied;
}

void Guide::MarkScan(const PlannerInput& in) {
  const Scan& scan = in.scan;
  const Pose2 sensor = Compose(in.pose, in.robot.lidar_mount);
  const std::size_t n = scan.size();
  const bool implied = scan.angles.size() != n;
  const double reach = std::min(config_.mark_range, scan.range_max);
  const double step = 0.5 * config_.cell_size;
  // Passes first, then hits: a scan's own returns win over its own passes. The hit cells
  // wait in hits_ until every beam has cleared its way.
  hits_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const double a = implied ? 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n)
                             : scan.angles[i];
    if (!std::isfinite(a)) continue;
    const bool hit = IsReturn(scan, i);
    const double r = hit ? scan.ranges[i] : reach;
    const Vec2 dir(std::cos(sensor.theta + a), std::sin(sensor.theta + a));
    if (config_.clear_beams) {
      // Up to half a cell short of the return, so the cell it is in is not passed.
      const double end = std::min(r, reach) - (hit ? step : 0.0);
      if (end > 0.0) ClearRay(sensor.position(), dir, end);
    }
    if (!hit || r > reach) continue;
    const int c = CellOf(sensor.position() + r * dir);
    if (c >= 0) hits_.push_back(c);
  }
  for (const int c : hits_) {
    std::uint8_t& s = score_[static_cast<std::size_t>(c)];
    s = static_cast<std::uint8_t>(std::min<int>(s + kHit, kMaxScore));
  }
}

void Guide::ClearRay(const Vec2& from, const Vec2& dir, double length) {
  // Every cell the segment enters, once (a grid traversal in cell units: t is metres / cell).
  const double inv = 1.0 / config_.cell_size;
  const double gx = (from.x() - origin_.x()) * inv;
  const double gy = (from.y() - origin_.y()) * inv;
  const double t_end = length * inv;
  int ix = static_cast<int>(std::floor(gx));
  int iy = static_cast<int>(std::floor(gy));
  const int sx = dir.x() > 0.0 ? 1 : -1;
  const int sy = dir.y() > 0.0 ? 1 : -1;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const double dx = std::fabs(dir.x()), dy = std::fabs(dir.y());
  double next_x = dx > 0.0 ? ((sx > 0 ? ix + 1 - gx : gx - ix) / dx) : kNever;
  double next_y = dy > 0.0 ? ((sy > 0 ? iy + 1 - gy : gy - iy) / dy) : kNever;
  const double step_x = dx > 0.0 ? 1.0 / dx : kNever;
  const double step_y = dy > 0.0 ? 1.0 / dy : kNever;
  for (;;) {
    if (ix >= 0 && iy >= 0 && ix < width_ && iy < height_) {
      std::uint8_t& s = score_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) +
                               static_cast<std::size_t>(ix)];
      if (s > 0) --s;
    }
    if (next_x <= next_y) {
      if (next_x > t_end) break;
      ix += sx;
      next_x += step_x;
    } else {
      if (next_y > t_end) break;
      iy += sy;
      next_y += step_y;
    }
  }
}

void Guide::DistanceTransform() {
  const int w = width_;
  const int h = height_;
  for (std::size_t c = 0; c < score_.size(); ++c) dist_[c] = score_[c] >= kOccupied ? 0 : kFar;
  auto relax = [&](int c, int x, int y, int dx, int dy, std::int32_t cost) {
    const int nx = x + dx, ny = y + dy;
    if (nx < 0 || ny < 0 || nx >= w || ny >= h) return;
    const std::int32_t d = dist_[static_cast<std::size_t>(ny * w + nx)] + cost;
    std::int32_t& here = dist_[static_cast<std::size_t>(c)];
    if (d < here) here = d;
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int c = y * w + x;
      relax(c, x, y, -1, 0, kStraight);
      relax(c, x, y, 0, -1, kStraight);
      relax(c, x, y, -1, -1, kDiagonal);
      relax(c, x, y, 1, -1, kDiagonal);
    }
  }
  for (int y = h - 1; y >= 0; --y) {
    for (int x = w - 1; x >= 0; --x) {
      const int c = y * w + x;
      relax(c, x, y, 1, 0, kStraight);
      relax(c, x, y, 0, 1, kStraight);
      relax(c, x, y, 1, 1, kDiagonal);
      relax(c, x, y, -1, 1, kDiagonal);
    }
  }
}

bool Guide::Replan(const Vec2& from, const Vec2& goal, double inflation_radius) {
  ++counts_.replans;
  path_.clear();
  path_index_ = 0;
  const int start = enabled_ ? CellOf(from) : -1;
  const int target = enabled_ ? CellOf(goal) : -1;
  if (start < 0 || target < 0) {
    ++counts_.no_path;
    return false;
  }
  DistanceTransform();
  const double cell = config_.cell_size;
  // Distances in tenths of a cell (the chamfer's unit).
  const double lethal = 10.0 * inflation_radius / cell;
  const double soft = 10.0 * config_.cost_distance / cell;
  auto is_lethal = [&](int c) { return dist_[static_cast<std::size_t>(c)] < lethal; };
  const int gx = target % width_, gy = target / width_;
  // Lethal cells within one inflation radius of the goal may be entered: a goal near a wall
  // stays reachable (the carrot is the goal itself for the last lookahead metres anyway).
  const double goal_zone = inflation_radius / cell;
  auto near_goal = [&](int x, int y) {
    return std::hypot(x - gx, y - gy) <= goal_zone;
  };
  auto factor = [&](int c) -> std::int32_t {
    const double d = dist_[static_cast<std::size_t>(c)];
    if (soft <= 0.0 || d >= lethal + soft) return kBaseCost;
    const double f = std::max(0.0, 1.0 - (d - lethal) / soft);
    return kBaseCost + static_cast<std::int32_t>(std::lround(kEdgeExtra * std::min(1.0, f)));
  };
  auto heuristic = [&](int x, int y) -> std::int64_t {
    const int dx = std::abs(x - gx), dy = std::abs(y - gy);
    return static_cast<std::int64_t>(kBaseCost) *
           (kStraight * std::max(dx, dy) + (kDiagonal - kStraight) * std::min(dx, dy));
  };
  for (const int c : touched_) {
    g_[static_cast<std::size_t>(c)] = kFar;
    parent_[static_cast<std::size_t>(c)] = -1;
    closed_[static_cast<std::size_t>(c)] = 0;
  }
  touched_.clear();
  open_.clear();
  auto push = [&](int c, std::int64_t f) {
    open_.push_back((static_cast<std::uint64_t>(f) << 32) | static_cast<std::uint32_t>(c));
    std::push_heap(open_.begin(), open_.end(), std::greater<>());
  };
  g_[static_cast<std::size_t>(start)] = 0;
  touched_.push_back(start);
  push(start, heuristic(start % width_, start / width_));
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  int expanded = 0;
  bool found = false;
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), std::greater<>());
    const int c = static_cast<int>(open_.back() & 0xffffffffu);
    open_.pop_back();
    if (closed_[static_cast<std::size_t>(c)]) continue;
    closed_[static_cast<std::size_t>(c)] = 1;
    ++expanded;
    if (c == target) {
      found = true;
      break;
    }
    const int x = c % width_, y = c / width_;
    const bool here_lethal = is_lethal(c);
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
      const int nc = ny * width_ + nx;
      if (closed_[static_cast<std::size_t>(nc)]) continue;
      if (score_[static_cast<std::size_t>(nc)] >= kOccupied && !near_goal(nx, ny)) continue;
      if (is_lethal(nc) && !near_goal(nx, ny)) {
        // Only a robot already inside the inflation may cross it, and only outwards.
        if (!here_lethal || dist_[static_cast<std::size_t>(nc)] < dist_[static_cast<std::size_t>(c)]) {
          continue;
        }
      }
      const std::int32_t step = k < 4 ? kStraight : kDiagonal;
      const std::int64_t g = g_[static_cast<std::size_t>(c)] + step * factor(nc);
      if (g >= g_[static_cast<std::size_t>(nc)]) continue;
      if (g_[static_cast<std::size_t>(nc)] == kFar) touched_.push_back(nc);
      g_[static_cast<std::size_t>(nc)] = static_cast<std::int32_t>(g);
      parent_[static_cast<std::size_t>(nc)] = c;
      push(nc, g + heuristic(nx, ny));
    }
  }
  counts_.max_expanded = std::max(counts_.max_expanded, expanded);
  if (!found) {
    ++counts_.no_path;
    return false;
  }
  for (int c = target; c >= 0; c = parent_[static_cast<std::size_t>(c)]) path_.push_back(Centre(c));
  std::reverse(path_.begin(), path_.end());
  path_.front() = from;
  if (path_.size() == 1) path_.push_back(goal);
  path_.back() = goal;
  return true;
}

Pose2 Guide::Carrot(const Vec2& here, const Pose2& goal) {
  if (path_.size() < 2) return goal;
  // The nearest path point, searched forward from last cycle's over a few lookaheads of
  // path, so a path that doubles back near the robot does not pull the carrot backwards.
  const std::size_t span =
      static_cast<std::size_t>(std::ceil(3.0 * config_.lookahead / config_.cell_size)) + 2;
  std::size_t best = path_index_;
  double best_d = (path_[best] - here).squaredNorm();
  for (std::size_t i = path_index_ + 1; i < path_.size() && i <= path_index_ + span; ++i) {
    const double d = (path_[i] - here).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  path_index_ = best;
  if (std::sqrt(best_d) > kOffPath) force_replan_ = true;
  double left = config_.lookahead;
  for (std::size_t i = best; i + 1 < path_.size(); ++i) {
    const Vec2 seg = path_[i + 1] - path_[i];
    const double len = seg.norm();
    if (len >= left && len > 0.0) {
      const Vec2 p = path_[i] + (left / len) * seg;
      return Pose2{p.x(), p.y(), std::atan2(seg.y(), seg.x())};
    }
    left -= len;
  }
  return goal;
}

Pose2 Guide::Step(const PlannerInput& in) {
  if (config_.mode == GuideMode::kNone) return in.goal;
  if (!begun_) Begin(in.pose.position(), in.goal.position());
  if (!enabled_) return in.goal;
  MarkScan(in);
  if (force_replan_ || in.time_s >= next_replan_) {
    force_replan_ = false;
    next_replan_ = in.time_s + config_.replan_period;
    Replan(in.pose.position(), in.goal.position(),
           in.robot.half_width() + config_.inflation_margin);
  }
  const Pose2 carrot = Carrot(in.pose.position(), in.goal);
  if (carrot.x != in.goal.x || carrot.y != in.goal.y) ++counts_.carrot_cycles;
  return carrot;
}

}  // namespace depbench::planners::guide
