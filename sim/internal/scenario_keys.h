// The one table of scalar scenario keys: path, field, type, allowed range, unit, meaning.
// The loader, `--set`, the YAML writer, Validate(), run.json and scenarios/README.md all
// read it, so they cannot drift apart. Structured keys (obstacles, bounds, body polygon,
// planner blocks) are handled beside it in scenario_io.cpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sim/scenario.h"

namespace depbench::sim::internal {

// Bounds on the structured values beside the scalar table (obstacles, bounds, body
// polygon), chosen so that Box2D, which keeps every position, size and angle in float,
// never sees a value it asserts on or rounds away; scenarios/README.md gives each reason
// (generated from ExtentRules()).

/// Largest |x| or |y| of any world point (start, goal, bounds, obstacle points), m.
inline constexpr double kMaxWorldCoordinate = 1000.0;
/// Largest |x| or |y| of a robot-frame point (body polygon, LiDAR mount, castors), m.
inline constexpr double kMaxRobotCoordinate = 10.0;
/// Largest |angle| of a heading or rotation, rad: one turn either way.
inline constexpr double kMaxAngle = 6.283185307179586;
/// Smallest obstacle size (box edge, circle radius, wall thickness), m: Box2D's polygon skin.
inline constexpr double kMinObstacleSize = 0.01;
/// Largest box edge (the world's width), circle radius and wall thickness, m.
inline constexpr double kMaxBoxEdge = 2.0 * kMaxWorldCoordinate;
inline constexpr double kMaxCircleRadius = kMaxWorldCoordinate;
inline constexpr double kMaxWallThickness = 100.0;
/// A polygon (obstacle or body) fits in a square of this side, m.
inline constexpr double kMaxPolygonSpan = 100.0;
/// Every polygon vertex lies at least this far from the line through its neighbours, m.
inline constexpr double kMinVertexOffset = 0.001;
/// Smallest polygon area, m^2.
inline constexpr double kMinPolygonArea = 1e-4;

/// One bound on a structured value, for the README.
struct ExtentRule {
  std::string what;     // "obstacle and bounds points [x, y]"
  std::string allowed;  // "each coordinate in [-1000, 1000] m"
  std::string why;
};
const std::vector<ExtentRule>& ExtentRules();

/// World points, obstacle sizes and polygon shapes within the bounds above: false with
/// "world.obstacles[2].center[0]: must be in [-1000, 1000] m (the world extent), got 1e+06".
bool CheckWorldExtents(const Scenario& s, std::string* error);

/// Shape checks that need valid convex polygons (call after they are checked): obstacle and
/// body polygons Box2D can build in float, the body polygon within the robot-frame extent,
/// the axle and both castors inside the body outline.
bool CheckBodyAndShapes(const Scenario& s, std::string* error);

/// Where a key's value lives in a Scenario.
using FieldRef = std::variant<double*, int*, std::uint64_t*, bool*, std::string*, DriveModel*,
                              LidarCaster*, std::optional<double>*,
                              planners::recovery::RecoveryMode*, planners::guide::GuideMode*>;

struct Field {
  const char* path;               // "lidar.beams", as in the file
  FieldRef (*ref)(Scenario&);     // the field it binds
  // Allowed interval for numbers (ignored for other types); +-inf when open-ended.
  double lo;
  double hi;
  bool lo_open;
  bool hi_open;
  const char* unit;               // "m", "s", "rad", "Hz", "rad/s", "kg", "N" or ""
  const char* doc;                // meaning, and why the default when the paper is silent
};

/// Every scalar key, in file order (sections as in scenarios/README.md).
const std::vector<Field>& Fields();

/// The field with this path, or nullptr.
const Field* FindField(std::string_view path);

/// Read access for const scenarios (the table's accessors take a mutable one).
FieldRef ConstRef(const Field& field, const Scenario& s);

/// "an integer in [1, 10000]", "a number > 0 m", "true or false", "traction or ideal"...
std::string AllowedText(const Field& field);

/// Range check of one field's current value: false with
/// "lidar.beams: must be an integer in [1, 10000], got 0".
bool CheckField(const Field& field, const Scenario& s, std::string* error);

/// Shortest text that reads back to the same double ("0.005", "1e+20", "-0").
std::string FormatNumber(double value);

/// A point as YAML flow text, "[1.5, -2]", and a list of them, "[[0, 0], [1, 0]]".
std::string PointText(const Vec2& p);
std::string PointsText(const std::vector<Vec2>& pts);

/// The field's value as YAML text; "" for an absent optional.
std::string ValueText(const Field& field, const Scenario& s);

/// False with "<path>: unknown planner 'dpe' (did you mean 'dep'? known: direct, dep)"
/// when `name` is not in planners::AllPlanners().
bool CheckPlannerName(const std::string& name, const std::string& path, std::string* error);

/// The planner exists and has a parameter `key` that accepts `*value` (its type and range),
/// which becomes the field's own type (a whole number for a distance becomes a double):
/// false with "planners.<name>.<key>: <what is wrong>".
bool CheckPlannerParam(const std::string& name, const std::string& key,
                       planners::ParamValue* value, std::string* error);

/// The planner's config accepts `params` (each field, then its cross-field rules), checked on
/// the config alone (no planner is built): false with "planners.<name>.<key>: ...".
bool CheckPlannerParams(const std::string& name, const planners::ParamMap& params,
                        std::string* error);

}  // namespace depbench::sim::internal
