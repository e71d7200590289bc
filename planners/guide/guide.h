// The global guide shared by every planner (docs/guide.md), in the manner of move_base's and
// Nav2's global planner: the scans' returns are marked into an occupancy grid in the odometry
// frame, a shortest path to the goal is planned over it (A*, free and unknown cells, the body
// inflated), and the planner is handed a carrot on that path instead of the goal. The local
// planner still does all the avoidance; the grid only remembers the dead ends it has seen.
// Pure C++ over the planner's own input (odometry and scan).
#pragma once

#include <cstdint>
#include <vector>

#include "planners/guide/guide_config.h"
#include "planners/planner.h"

namespace depbench::planners::guide {

class Guide {
 public:
  explicit Guide(const GuideConfig& config);

  /// Forgets the grid, the path and the counts.
  void Reset();

  /// One planning cycle: marks the scan, replans when due, and returns the goal the planner
  /// should steer to (in.goal itself with mode kNone, without a path, or within lookahead of
  /// the goal along the path; else the carrot). in.goal is the real goal.
  Pose2 Step(const PlannerInput& in);

  /// The grid window: the box of `start` and `goal` grown by window_margin. False (and the
  /// layer does nothing) when it would exceed kMaxCells. Step() calls it on its first cycle.
  bool Begin(const Vec2& start, const Vec2& goal);
  /// Marks the cell holding `p` (odometry frame) occupied, as a return hit three times.
  void MarkPoint(const Vec2& p);
  /// True when the cell holding `p` is occupied (false outside the window).
  bool Occupied(const Vec2& p) const;
  /// Plans from `from` to `goal` with this inflation radius (metres); false when no path
  /// exists (path() is then empty).
  bool Replan(const Vec2& from, const Vec2& goal, double inflation_radius);
  /// The carrot for a robot at `here`: the path point `lookahead` metres of path ahead of the
  /// path point nearest `here`, heading along the path; `goal` when the path is empty or
  /// ends within lookahead.
  Pose2 Carrot(const Vec2& here, const Pose2& goal);

  /// The last path, robot first, the goal last (cell centres between); empty without one.
  const std::vector<Vec2>& path() const { return path_; }
  const GuideCounts& counts() const { return counts_; }
  const GuideConfig& config() const { return config_; }

  /// Largest grid (cells) a window may have: 4 million, 64 MB of search state at most (a
  /// 200 m square at 0.1 m); a longer run gets the real goal.
  static constexpr std::int64_t kMaxCells = 4'000'000;

 private:
  int CellOf(const Vec2& p) const;  // -1 outside the window
  Vec2 Centre(int cell) const;
  void MarkScan(const PlannerInput& in);
  void ClearRay(const Vec2& from, const Vec2& dir, double length);  // one pass per cell
  void DistanceTransform();

  GuideConfig config_;
  GuideCounts counts_;
  bool begun_ = false;
  bool enabled_ = false;
  Vec2 origin_ = Vec2::Zero();  // lower-left corner of cell 0
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> score_;  // hit score per cell (occupied at kOccupied or more)
  std::vector<std::int32_t> dist_;   // chamfer distance to the nearest occupied cell, cells x 10
  std::vector<std::int32_t> g_;      // A* cost so far
  std::vector<std::int32_t> parent_;
  std::vector<std::uint8_t> closed_;
  std::vector<std::uint64_t> open_;  // heap of (f << 32 | cell)
  std::vector<int> touched_;         // cells whose g_ was set in this search
  std::vector<int> hits_;            // this scan's hit cells, marked after its passes
  std::vector<Vec2> path_;
  std::size_t path_index_ = 0;       // nearest path point last cycle
  double next_replan_ = 0.0;
  bool force_replan_ = true;
};

}  // namespace depbench::planners::guide
