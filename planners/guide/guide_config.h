// The global guide's configuration and counts (docs/guide.md): plain data, so scenario and
// record headers can hold them without the grid (planners/guide/guide.h).
#pragma once

#include <string>

namespace depbench::planners::guide {

/// kNone: the planner steers to the real goal (the paper's experiments). kGrid: it steers to a
/// carrot on a path planned over an occupancy grid of everything the scans have shown.
enum class GuideMode { kNone, kGrid };

/// "none", "grid".
const char* ToString(GuideMode mode);
/// Parses the names above; false for anything else.
bool ParseGuideMode(const std::string& text, GuideMode* mode);

struct GuideConfig {
  /// kNone by default: the paper's planners have no global plan, and every bundled label
  /// (golden hashes, the paper suite) runs without one; suites switch it on per label.
  GuideMode mode = GuideMode::kNone;
  /// Grid cell edge, metres. 0.1: a tenth of the barn worlds' narrowest passage (1.2 m) and
  /// an eighth of the body width, so quantisation (up to half a cell either side) cannot
  /// close a passage the body fits through; a 10 m x 26 m window is then 26 000 cells.
  double cell_size = 0.1;
  /// Added to the robot's half width to give the inflation radius, metres: a cell closer than
  /// half width + margin to a marked cell is not a place for the axle. 0.05: one LiDAR range
  /// sigma and a half cell; 0.45 m in all for our 0.8 m body, so a 1.2 m passage keeps 0.3 m
  /// of free centre line while a 0.85 m one is closed.
  double inflation_margin = 0.05;
  /// Cells within this distance beyond the inflation radius cost more to cross (up to 4x at
  /// the inflation edge, falling linearly to 1x), metres: the path keeps to the middle of a
  /// passage, as a costmap's inflation layer makes it. 0.5: about the body's half width.
  double cost_distance = 0.5;
  /// How far along the path ahead of the robot the carrot sits, metres. 0.75: about the
  /// body's front (0.65 m ahead of the axle), so the planner's own goal tests (DEP's line of
  /// sight, Sec. 3.5 (b)) see the carrot most cycles and the robot keeps to the path, while
  /// the planner still avoids what the grid does not show. Measured on the 300 barn worlds
  /// with dep (docs/guide.md): 0.75 m 300/300, 1.0 m 280, 1.25 m 252, 1.5 m 252, 2.5 m 247;
  /// a far carrot lets the planner cut the path's corners into the next pocket.
  double lookahead = 0.75;
  /// Seconds between replans. 1.0: the robot moves 0.23 m (a cell or two) in that time;
  /// between replans the carrot slides along the last path. Replanning every scan costs five
  /// to ten times as much for the same paths.
  double replan_period = 1.0;
  /// The grid covers the box of the start and the goal grown by this much on every side,
  /// metres. 5: room for a detour round a wall as long as the world is wide; cells beyond
  /// the window are not searched, which bounds each replan.
  double window_margin = 5.0;
  /// Returns farther than this from the LiDAR are not marked, and free beams clear only up
  /// to it, metres. 6: the A1's range noise and a 1 deg heading error give under 0.1 m (a
  /// cell) there.
  double mark_range = 6.0;
  /// true: cells a beam passes through lose a hit (a hit counts 2, a pass 1, a cell is
  /// occupied at 2 or more), so a moving obstacle does not leave a wall behind; false: marks
  /// stay for the run. true: static worlds lose nothing by it (a cell an obstacle is in is hit
  /// again every scan), dynamic ones need it.
  bool clear_beams = true;

  /// Every value in its range. False with "guide.NAME: what is wrong".
  bool Validate(std::string* error) const;
};

/// What the layer did over a run.
struct GuideCounts {
  int replans = 0;       // paths planned (successful or not)
  int no_path = 0;       // of which found no path: the planner got the real goal
  int carrot_cycles = 0; // planning cycles whose goal was a carrot, not the real goal
  int max_expanded = 0;  // most cells one replan expanded
};

}  // namespace depbench::planners::guide
