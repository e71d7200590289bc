#include "sim/scenario_io.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "planners/registry.h"
#include "sim/internal/mover_keys.h"
#include "sim/internal/scenario_keys.h"
#include "sim/strict_yaml.h"

namespace depbench::sim {
namespace {

using internal::Field;
using internal::FieldRef;
using internal::FormatNumber;
using internal::PointsText;
using internal::PointText;

// A problem found while loading: where, and the message starting with its key path.
using LoadError = yaml::Problem;

[[noreturn]] void Throw(const YAML::Mark& mark, std::string message) {
  throw LoadError{mark, std::move(message)};
}

// A problem in another file (a map YAML), already one line with that file's position.
struct OtherFileError {
  std::string line;
};

// Keys of `world.map` inline and of a map_server map YAML file.
const std::vector<std::string> kMapFileKeys = {"image",           "resolution", "origin",
                                               "negate",          "occupied_thresh",
                                               "free_thresh",     "mode"};
// The largest map YAML file read, bytes (map_server's are a few hundred bytes).
constexpr std::size_t kMaxMapYamlBytes = 64u * 1024u;
// The largest robot file read, bytes (the bundled ones are 5 to 10 KB with their comments).
constexpr std::size_t kMaxRobotFileBytes = 256u * 1024u;

std::string Join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string Idx(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

using yaml::Describe;

YAML::Mark MarkOf(const YAML::Node& n, const YAML::Mark& fallback) {
  const YAML::Mark m = n.Mark();
  return m.is_null() ? fallback : m;
}

bool IsPlain(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "?"; }

yaml::Limits ScenarioLimits() {
  yaml::Limits l;
  l.max_bytes = kMaxScenarioBytes;
  l.max_depth = kMaxScenarioDepth;
  l.what = "scenario";
  l.expected = "a map of scenario keys, see scenarios/README.md";
  return l;
}

// ---- The loader ----------------------------------------------------------------------

// Structured keys beside the scalar table, by the map they appear in.
const std::map<std::string, std::vector<std::string>> kStructured = {
    {"", {"planners", "plot"}},
    {"plot", {"view"}},
    {"world", {"bounds", "obstacles", "movers", "map"}},
    {"robot", {"file", "body_polygon"}},
};

// Keys that must be present whenever their parent map is (file loading only).
const std::set<std::string> kRequired = {"name", "goal", "goal.x", "goal.y", "start.x",
                                         "start.y"};

const std::vector<std::string> kObstacleTypes = {"wall", "box", "circle", "polygon", "circles",
                                                  "boxes"};

/// Known keys directly below `prefix`, in file order.
std::vector<std::string> ChildKeys(const std::string& prefix) {
  std::vector<std::string> out;
  auto add = [&](const std::string& k) {
    if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  };
  const std::string lead = prefix.empty() ? "" : prefix + ".";
  for (const Field& f : internal::Fields()) {
    const std::string p = f.path;
    if (p.compare(0, lead.size(), lead) != 0) continue;
    const std::string rest = p.substr(lead.size());
    add(rest.substr(0, rest.find('.')));
  }
  if (auto it = kStructured.find(prefix); it != kStructured.end()) {
    for (const std::string& k : it->second) add(k);
  }
  return out;
}

std::string ListText(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& k : v) s += (s.empty() ? "" : ", ") + k;
  return s;
}

[[noreturn]] void UnknownKey(const YAML::Mark& mark, const std::string& path,
                             const std::string& key, const std::vector<std::string>& known) {
  Throw(mark, path + ": " + yaml::UnknownKeyText(key, known));
}

class Loader {
 public:
  Loader(Scenario* s, bool file_mode) : s_(s), file_mode_(file_mode) {}

  std::map<std::string, YAML::Mark> marks;
  /// The robot file read (`robot.file`, "" when none) and the marks of the keys it set.
  std::string robot_source;
  std::map<std::string, YAML::Mark> robot_marks;

  /// Walks map `node` at `prefix` ("" for the top level) into the scenario.
  void Map(const YAML::Node& node, const std::string& prefix, const YAML::Mark& where) {
    const std::vector<std::string> known = ChildKeys(prefix);
    if (!node.IsMap()) {
      Throw(MarkOf(node, where), (prefix.empty() ? std::string("scenario") : prefix) +
                                     ": must be a map with keys " + ListText(known) + ", got " +
                                     Describe(node));
    }
    const std::vector<std::string> seen = CheckKeys(node, prefix, where);
    if (prefix.empty()) RobotFileFirst(node, where);
    for (const auto& kv : node) {
      const YAML::Node& k = kv.first;
      const YAML::Node& v = kv.second;
      const std::string key = k.Scalar();
      const std::string path = Join(prefix, key);
      marks[path] = MarkOf(v, MarkOf(k, where));
      if (path == "robot.file") {
        continue;  // read first, by RobotFileFirst
      } else if (path == "world.bounds") {
        s_->world.bounds = MinMax(v, path, marks[path]);
      } else if (path == "plot.view") {
        s_->view = MinMax(v, path, marks[path]);
      } else if (path == "world.obstacles") {
        Obstacles(v, path, marks[path]);
      } else if (path == "world.movers") {
        Movers(v, path, marks[path]);
      } else if (path == "world.map") {
        WorldMap(v, path, marks[path]);
      } else if (path == "robot.body_polygon") {
        s_->robot.body_polygon = Points(v, path, marks[path]);
      } else if (path == "planners") {
        Planners(v, path, marks[path]);
      } else if (const Field* f = internal::FindField(path)) {
        Scalar(v, *f, marks[path]);
      } else if (std::find(known.begin(), known.end(), key) != known.end()) {
        Map(v, path, marks[path]);
      } else {
        UnknownKey(MarkOf(k, where), path, key, known);
      }
    }
    if (file_mode_) {
      for (const std::string& r : kRequired) {
        const std::size_t dot = r.rfind('.');
        const std::string parent = dot == std::string::npos ? "" : r.substr(0, dot);
        const std::string leaf = r.substr(dot == std::string::npos ? 0 : dot + 1);
        if (parent == prefix && std::find(seen.begin(), seen.end(), leaf) == seen.end()) {
          Throw(MarkOf(node, where), r + ": missing (this key is required)");
        }
      }
    }
  }

 private:
  /// The keys of map `node` in file order; rejects non-scalar and repeated keys.
  static std::vector<std::string> CheckKeys(const YAML::Node& node, const std::string& prefix,
                                            const YAML::Mark& where) {
    std::vector<std::string> keys;
    yaml::Problem p;
    if (!yaml::MapKeys(node, prefix, &keys, &p, "scenario")) {
      if (p.mark.is_null()) p.mark = where;
      throw p;
    }
    return keys;
  }

  void Scalar(const YAML::Node& v, const Field& f, const YAML::Mark& m) {
    const std::string allowed = internal::AllowedText(f);
    auto bad = [&](const std::string& got) {
      Throw(m, std::string(f.path) + ": must be " + allowed + ", got " + got);
    };
    FieldRef r = f.ref(*s_);
    std::string why;
    if (auto* d = std::get_if<double*>(&r)) {
      if (!yaml::ToNumber(v, *d, &why)) bad(why);
    } else if (auto* o = std::get_if<std::optional<double>*>(&r)) {
      double x = 0.0;
      if (!yaml::ToNumber(v, &x, &why)) bad(why);
      **o = x;
    } else if (auto* i = std::get_if<int*>(&r)) {
      std::int64_t x = 0;
      if (!yaml::ToInt64(v, &x, &why)) bad(why);
      // Range first in 64 bits so a huge value is reported as written, not wrapped.
      if (x < static_cast<std::int64_t>(f.lo) || x > static_cast<std::int64_t>(f.hi)) {
        bad(v.Scalar());
      }
      **i = static_cast<int>(x);
    } else if (auto* u = std::get_if<std::uint64_t*>(&r)) {
      std::uint64_t x = 0;
      if (!yaml::ToUint64(v, &x, &why)) bad(why);
      **u = x;
    } else if (auto* b = std::get_if<bool*>(&r)) {
      if (!yaml::ToBool(v, *b)) bad(Describe(v));
    } else if (auto* dm = std::get_if<DriveModel*>(&r)) {
      if (IsPlain(v) && v.Scalar() == "traction") {
        **dm = DriveModel::kTraction;
      } else if (IsPlain(v) && v.Scalar() == "ideal") {
        **dm = DriveModel::kIdeal;
      } else {
        bad(Describe(v));
      }
    } else if (auto* lc = std::get_if<LidarCaster*>(&r)) {
      if (IsPlain(v) && v.Scalar() == "grid") {
        **lc = LidarCaster::kGrid;
      } else if (IsPlain(v) && v.Scalar() == "box2d") {
        **lc = LidarCaster::kBox2d;
      } else {
        bad(Describe(v));
      }
    } else if (auto* rm = std::get_if<planners::recovery::RecoveryMode*>(&r)) {
      if (!IsPlain(v) || !planners::recovery::ParseRecoveryMode(v.Scalar(), *rm)) bad(Describe(v));
    } else if (auto* gm = std::get_if<planners::guide::GuideMode*>(&r)) {
      if (!IsPlain(v) || !planners::guide::ParseGuideMode(v.Scalar(), *gm)) bad(Describe(v));
    } else if (auto* str = std::get_if<std::string*>(&r)) {
      if (!v.IsScalar()) bad(Describe(v));
      **str = v.Scalar();
    }
    std::string range_error;
    if (!internal::CheckField(f, *s_, &range_error)) Throw(m, range_error);
  }

  double Number(const YAML::Node& v, const std::string& path, const YAML::Mark& m,
                const char* allowed) {
    double x = 0.0;
    std::string why;
    if (!yaml::ToNumber(v, &x, &why)) Throw(m, path + ": must be " + allowed + ", got " + why);
    return x;
  }

  // Every key of the map `v` at `path`, refused unless in `keys`, then visit(key node, value,
  // key, key path, value's mark), the mark recorded for the key path first.
  template <typename Visit>
  void EachKnownKey(const YAML::Node& v, const std::string& path, const YAML::Mark& m,
                    const std::vector<std::string>& keys, const Visit& visit) {
    for (const auto& kv : v) {
      const std::string key = kv.first.Scalar();
      const std::string kp = Join(path, key);
      marks[kp] = MarkOf(kv.second, m);
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
        UnknownKey(MarkOf(kv.first, m), kp, key, keys);
      }
      visit(kv.first, kv.second, key, kp, marks[kp]);
    }
  }

  // "<path>.<key>: missing (<why>)" for the first of `required` not among `seen`.
  static void Require(const std::vector<std::string>& seen, const std::vector<std::string>& required,
                      const std::string& path, const YAML::Mark& m, const std::string& why) {
    for (const std::string& r : required) {
      if (std::find(seen.begin(), seen.end(), r) == seen.end()) {
        Throw(m, path + "." + r + ": missing (" + why + ")");
      }
    }
  }

  Vec2 Point(const YAML::Node& v, const std::string& path, const YAML::Mark& m) {
    if (!v.IsSequence() || v.size() != 2) {
      Throw(m, path + ": must be a point [x, y] in m, got " +
                   (v.IsSequence() ? "a list of " + std::to_string(v.size()) : Describe(v)));
    }
    Vec2 p;
    for (std::size_t i = 0; i < 2; ++i) {
      const YAML::Node c = v[i];
      const std::string cp = Idx(path, i);
      marks[cp] = MarkOf(c, m);
      p[static_cast<Eigen::Index>(i)] = Number(c, cp, marks[cp], "a finite number (m)");
    }
    return p;
  }

  std::vector<Vec2> Points(const YAML::Node& v, const std::string& path, const YAML::Mark& m) {
    if (!v.IsSequence()) {
      Throw(m, path + ": must be a list of points [[x, y], ...] in m, got " + Describe(v));
    }
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const YAML::Node p = v[i];
      const std::string pp = Idx(path, i);
      marks[pp] = MarkOf(p, m);
      out.push_back(Point(p, pp, marks[pp]));
    }
    return out;
  }

  // A {min: [x, y], max: [x, y]} map; `missing` ends the message when one corner is absent.
  std::pair<Vec2, Vec2> MinMax(const YAML::Node& v, const std::string& path, const YAML::Mark& m,
                               const char* missing = "a rectangle needs both min and max") {
    if (!v.IsMap()) {
      Throw(m, path + ": must be a map {min: [x, y], max: [x, y]}, got " + Describe(v));
    }
    CheckKeys(v, path, m);
    std::optional<Vec2> lo, hi;
    for (const auto& kv : v) {
      const std::string key = kv.first.Scalar();
      const std::string kp = Join(path, key);
      marks[kp] = MarkOf(kv.second, m);
      if (key == "min") {
        lo = Point(kv.second, kp, marks[kp]);
      } else if (key == "max") {
        hi = Point(kv.second, kp, marks[kp]);
      } else {
        UnknownKey(MarkOf(kv.first, m), kp, key, {"min", "max"});
      }
    }
    if (!lo || !hi) {
      Throw(m, path + (lo ? ".max" : ".min") + ": missing (" + missing + ")");
    }
    return std::make_pair(*lo, *hi);
  }

  void Obstacles(const YAML::Node& v, const std::string& path, const YAML::Mark& m) {
    if (!v.IsSequence()) {
      Throw(m, path + ": must be a list of obstacles (each a map with a type: " +
                   ListText(kObstacleTypes) + "), got " + Describe(v));
    }
    std::vector<Obstacle> out;
    // Marks under the list's own indices: a `circles` or `boxes` entry becomes one obstacle
    // per centre, so Validate's "world.obstacles[k]" counts those, and points at the centre.
    std::map<std::string, YAML::Mark> expanded;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const YAML::Node item = v[i];
      const std::string ip = Idx(path, i);
      marks[ip] = MarkOf(item, m);
      const std::size_t first = out.size();
      if (CompactType(item) != nullptr) {
        std::vector<YAML::Mark> centers;
        YAML::Mark size_mark = marks[ip];
        CompactObstacles(item, ip, marks[ip], &out, &centers, &size_mark);
        for (std::size_t j = 0; j < centers.size(); ++j) {
          const std::string kp = Idx(path, first + j);
          expanded[kp] = centers[j];
          for (const char* sub : {".center", ".center[0]", ".center[1]"}) expanded[kp + sub] = centers[j];
          for (const char* sub : {".radius", ".size", ".size[0]", ".size[1]", ".angle"}) {
            expanded[kp + sub] = size_mark;
          }
        }
      } else {
        out.push_back(OneObstacle(item, ip, marks[ip]));
        const std::string kp = Idx(path, first);
        for (auto it = marks.lower_bound(ip); it != marks.end(); ++it) {
          const std::string& key = it->first;
          if (key.compare(0, ip.size(), ip) != 0) break;
          if (key.size() > ip.size() && key[ip.size()] != '.' && key[ip.size()] != '[') continue;
          expanded[kp + key.substr(ip.size())] = it->second;
        }
      }
    }
    for (auto it = marks.lower_bound(path + "["); it != marks.end();) {
      if (it->first.compare(0, path.size() + 1, path + "[") != 0) break;
      it = marks.erase(it);
    }
    marks.insert(expanded.begin(), expanded.end());
    s_->world.obstacles = std::move(out);
  }

  // "circles" or "boxes" when `v` is a compact list entry, else nullptr.
  static const char* CompactType(const YAML::Node& v) {
    if (!v.IsMap()) return nullptr;
    for (const auto& kv : v) {
      if (kv.first.IsScalar() && kv.first.Scalar() == "type" && IsPlain(kv.second)) {
        if (kv.second.Scalar() == "circles") return "circles";
        if (kv.second.Scalar() == "boxes") return "boxes";
      }
    }
    return nullptr;
  }

  // `type: circles` (one `radius`, a list of `centers`) or `type: boxes` (one `size` and
  // `angle`, a list of `centers`): one Circle or Box per centre, appended to *out.
  void CompactObstacles(const YAML::Node& v, const std::string& path, const YAML::Mark& m,
                        std::vector<Obstacle>* out, std::vector<YAML::Mark>* center_marks,
                        YAML::Mark* size_mark) {
    const std::string type = CompactType(v);
    const std::vector<std::string> seen = CheckKeys(v, path, m);
    const std::vector<std::string> keys = type == "circles"
                                              ? std::vector<std::string>{"type", "radius", "centers"}
                                              : std::vector<std::string>{"type", "size", "angle", "centers"};
    Circle circle;
    Box box;
    std::vector<Vec2> centers;
    EachKnownKey(v, path, m, keys, [&](const YAML::Node&, const YAML::Node& val, const std::string& key,
                                       const std::string& kp, const YAML::Mark& km) {
      if (key == "radius") {
        circle.radius = Number(val, kp, km, "a number in [0.01, 1000] m");
        *size_mark = km;
      } else if (key == "size") {
        box.size = Point(val, kp, km);
        *size_mark = km;
      } else if (key == "angle") {
        box.angle = Number(val, kp, km, "a number in [-6.283185307179586, 6.283185307179586] rad");
      } else if (key == "centers") {
        centers = Points(val, kp, km);
        if (centers.empty()) Throw(km, kp + ": must list at least one centre [x, y]");
        for (std::size_t j = 0; j < centers.size(); ++j) center_marks->push_back(marks[Idx(kp, j)]);
      }
    });
    Require(seen, {type == "circles" ? "radius" : "size", "centers"}, path, m,
            type + " need it");
    for (const Vec2& c : centers) {
      if (type == "circles") {
        out->push_back(Circle{c, circle.radius});
      } else {
        out->push_back(Box{c, box.size, box.angle});
      }
    }
  }

  Obstacle OneObstacle(const YAML::Node& v, const std::string& path, const YAML::Mark& m) {
    if (!v.IsMap()) {
      Throw(m, path + ": must be a map with a type (" + ListText(kObstacleTypes) + "), got " +
                   Describe(v));
    }
    const std::vector<std::string> seen = CheckKeys(v, path, m);
    std::string type;
    for (const auto& kv : v) {
      if (kv.first.Scalar() == "type") {
        const YAML::Mark tm = MarkOf(kv.second, m);
        if (!IsPlain(kv.second) || std::find(kObstacleTypes.begin(), kObstacleTypes.end(),
                                              kv.second.Scalar()) == kObstacleTypes.end()) {
          std::string msg = path + ".type: unknown obstacle type " + Describe(kv.second) + " (";
          const std::string near =
              kv.second.IsScalar() ? planners::NearestName(kv.second.Scalar(), kObstacleTypes)
                                    : std::string();
          if (!near.empty()) msg += "did you mean '" + near + "'? ";
          Throw(tm, msg + "allowed: " + ListText(kObstacleTypes) + ")");
        }
        type = kv.second.Scalar();
      }
    }
    if (type.empty()) {
      Throw(m, path + ".type: missing (allowed: " + ListText(kObstacleTypes) + ")");
    }
    std::vector<std::string> keys, required;
    if (type == "wall") {
      keys = {"type", "points", "thickness"};
      required = {"points"};
    } else if (type == "box") {
      keys = {"type", "center", "size", "angle"};
      required = {"center", "size"};
    } else if (type == "circle") {
      keys = {"type", "center", "radius"};
      required = {"center", "radius"};
    } else {
      keys = {"type", "points"};
      required = {"points"};
    }
    Wall wall;
    Box box;
    Circle circle;
    Polygon polygon;
    EachKnownKey(v, path, m, keys, [&](const YAML::Node&, const YAML::Node& val, const std::string& key,
                                       const std::string& kp, const YAML::Mark& km) {
      if (key == "points") {
        (type == "wall" ? wall.points : polygon.points) = Points(val, kp, km);
      } else if (key == "thickness") {
        wall.thickness = Number(val, kp, km, "a number in [0.01, 100] m");
      } else if (key == "center") {
        (type == "box" ? box.center : circle.center) = Point(val, kp, km);
      } else if (key == "size") {
        box.size = Point(val, kp, km);
      } else if (key == "angle") {
        box.angle = Number(val, kp, km, "a number in [-6.283185307179586, 6.283185307179586] rad");
      } else if (key == "radius") {
        circle.radius = Number(val, kp, km, "a number in [0.01, 1000] m");
      }
    });
    Require(seen, required, path, m, "a " + type + " needs it");
    if (type == "wall") return wall;
    if (type == "box") return box;
    if (type == "circle") return circle;
    return polygon;
  }

  // ---- Robot files (robots/README.md) ----

  // `robot.file` is read before every other key, so the keys beside it and the scenario's
  // `lidar` keys override the file's whatever their order in the scenario.
  void RobotFileFirst(const YAML::Node& root, const YAML::Mark& where) {
    for (const auto& kv : root) {
      if (kv.first.Scalar() != "robot" || !kv.second.IsMap()) continue;
      const YAML::Mark rm = MarkOf(kv.second, MarkOf(kv.first, where));
      CheckKeys(kv.second, "robot", rm);
      for (const auto& kv2 : kv.second) {
        if (kv2.first.Scalar() == "file") RobotFile(kv2.second, MarkOf(kv2.second, rm));
      }
    }
  }

  // A robot file is the whole robot: every key it may hold goes back to its default, then
  // takes the file's value. The keys a robot file may hold, by section ("" = any key).
  static const std::vector<std::pair<std::string, std::vector<std::string>>>& RobotFileKeys() {
    static const std::vector<std::pair<std::string, std::vector<std::string>>> keys = [] {
      std::vector<std::string> robot = ChildKeys("robot"), lidar = ChildKeys("lidar");
      robot.erase(std::find(robot.begin(), robot.end(), "file"));
      lidar.erase(std::find(lidar.begin(), lidar.end(), "caster"));
      return std::vector<std::pair<std::string, std::vector<std::string>>>{
          {"robot", robot}, {"lidar", lidar}, {"controller", {"v_com"}},
          {"odometry", {"ticks_per_rev"}}};
    }();
    return keys;
  }

  void RobotFile(const YAML::Node& v, const YAML::Mark& m) {
    if (!v.IsScalar() || v.Scalar().empty()) {
      Throw(m, "robot.file: must be the path of a robot file (robots/README.md), got " +
                   Describe(v));
    }
    const std::string file = Resolve(ScenarioFolder(), v.Scalar());
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
      Throw(m, "robot.file: no such robot file '" + file + "' (allowed: a path relative to the "
               "scenario's folder, or absolute)");
    }
    const YAML::Node root = ParseOtherFile(
        file, kMaxRobotFileBytes, 8, "robot file",
        "a map with robot, lidar, controller and odometry keys (robots/README.md)");
    std::map<std::string, YAML::Mark> scenario_marks;
    std::swap(marks, scenario_marks);
    try {
      RobotFileKeysIn(root);
    } catch (const LoadError& e) {
      throw OtherFileError{yaml::Format(file, e)};  // the robot file's own position
    }
    std::swap(marks, scenario_marks);
    robot_source = file;
    robot_marks = std::move(scenario_marks);
  }

  void RobotFileKeysIn(const YAML::Node& root) {
    const YAML::Mark top = MarkOf(root, YAML::Mark::null_mark());
    std::vector<std::string> sections;
    for (const auto& [section, keys] : RobotFileKeys()) sections.push_back(section);
    if (!root.IsMap()) {
      Throw(top, "robot file: must be a map with keys " + ListText(sections) + ", got " +
                     Describe(root));
    }
    CheckKeys(root, "", top);
    const LidarCaster caster = s_->lidar.caster;  // how rays are cast: the scenario's
    s_->robot = RobotConfig{};
    s_->lidar = LidarConfig{};
    s_->lidar.caster = caster;
    s_->controller.v_com = planners::PdConfig{}.v_com;
    s_->odometry.ticks_per_rev = OdometryConfig{}.ticks_per_rev;
    for (const auto& kv : root) {
      const std::string section = kv.first.Scalar();
      const YAML::Mark km = MarkOf(kv.first, top);
      const auto it = std::find_if(RobotFileKeys().begin(), RobotFileKeys().end(),
                                   [&](const auto& e) { return e.first == section; });
      if (it == RobotFileKeys().end()) {
        const std::vector<std::string> top_keys = ChildKeys("");
        if (std::find(top_keys.begin(), top_keys.end(), section) != top_keys.end()) {
          Throw(km, section + ": not a robot or sensor key (a robot file holds " +
                        ListText(sections) + "; set it in the scenario)");
        }
        UnknownKey(km, section, section, sections);
      }
      const YAML::Mark vm = MarkOf(kv.second, km);
      marks[section] = vm;
      if (!kv.second.IsMap()) {
        Throw(vm, section + ": must be a map with keys " + ListText(it->second) + ", got " +
                      Describe(kv.second));
      }
      CheckKeys(kv.second, section, vm);
      for (const auto& kv2 : kv.second) {
        const std::string key = kv2.first.Scalar();
        if (std::find(it->second.begin(), it->second.end(), key) != it->second.end()) continue;
        const std::string path = Join(section, key);
        const YAML::Mark m2 = MarkOf(kv2.first, vm);
        if (path == "robot.file") Throw(m2, "robot.file: a robot file cannot name another one");
        const std::vector<std::string> known = ChildKeys(section);
        if (std::find(known.begin(), known.end(), key) != known.end()) {
          Throw(m2, path + ": not a property of the robot (a robot file holds " + section +
                        " keys " + ListText(it->second) + "; set it in the scenario)");
        }
        UnknownKey(m2, path, key, it->second);
      }
      Map(kv.second, section, vm);
    }
  }

  // ---- Occupancy-grid map (sim/occupancy_map.h) ----

  // The folder relative paths in the scenario are resolved against.
  // A file the scenario names (robot file, map YAML), parsed within its own limits; what is
  // wrong in it is reported at its own position.
  static YAML::Node ParseOtherFile(const std::string& file, std::size_t max_bytes, int max_depth,
                                   const char* what, const char* expected) {
    yaml::Limits limits;
    limits.max_bytes = max_bytes;
    limits.max_depth = max_depth;
    limits.what = what;
    limits.expected = expected;
    YAML::Node root;
    std::string error;
    if (!yaml::ParseFile(file, limits, &root, &error)) throw OtherFileError{error};
    return root;
  }

  std::filesystem::path ScenarioFolder() const {
    return std::filesystem::path(s_->source).parent_path();
  }

  static std::string Resolve(const std::filesystem::path& folder, const std::string& name) {
    const std::filesystem::path p(name);
    if (p.is_absolute() || folder.empty()) return p.lexically_normal().string();
    return (folder / p).lexically_normal().string();
  }

  void WorldMap(const YAML::Node& v, const std::string& path, const YAML::Mark& m) {
    MapConfig config;
    std::string file;
    YAML::Mark file_mark = m;
    YAML::Mark image_mark = m;
    if (v.IsScalar()) {
      file = v.Scalar();
    } else if (v.IsMap()) {
      std::vector<std::string> allowed = kMapFileKeys;
      allowed.insert(allowed.begin(), "file");
      allowed.push_back("unknown");
      const std::vector<std::string> seen = CheckKeys(v, path, m);
      const bool has_file = std::find(seen.begin(), seen.end(), "file") != seen.end();
      EachKnownKey(v, path, m, allowed, [&](const YAML::Node& k, const YAML::Node& val,
                                            const std::string& key, const std::string& kp,
                                            const YAML::Mark& km) {
        if (key == "file") {
          if (!val.IsScalar() || val.Scalar().empty()) {
            Throw(km, kp + ": must be the path of a map_server map YAML, got " + Describe(val));
          }
          file = val.Scalar();
          file_mark = km;
        } else if (key == "unknown") {
          config.unknown = static_cast<MapUnknown>(Choice(val, kp, km, {"obstacle", "free"}));
        } else if (has_file) {
          Throw(MarkOf(k, m), kp + ": give the map's keys in its file or inline, not both "
                                   "(allowed beside file: unknown)");
        }
      });
      if (!has_file) {
        MapKeysFrom(v, "world.map.", "", ScenarioFolder(), &config, &image_mark);
      }
    } else {
      Throw(m, path + ": must be the path of a map_server map YAML or a map of its keys "
                      "(image, resolution, origin, ...), got " + Describe(v));
    }
    if (!file.empty()) {
      const std::string map_file = Resolve(ScenarioFolder(), file);
      const YAML::Node root = ParseOtherFile(map_file, kMaxMapYamlBytes, 4, "map",
                                             "a map_server map (image, resolution, origin, ...)");
      const MapUnknown unknown = config.unknown;
      MapKeysFrom(root, "", map_file, std::filesystem::path(map_file).parent_path(), &config,
                  &image_mark);
      config.unknown = unknown;
      config.file = map_file;
      image_mark = file_mark;
    }
    GridMap map;
    std::string why;
    if (!LoadGridMap(config, &map, &why)) Throw(image_mark, path + ".image: " + why);
    s_->world.map = std::move(map);
  }

  // The map_server keys of `v` into *config. `prefix` goes before key names in messages
  // ("world.map." inline); `source` is the map YAML file ("" inline: the scenario's marks).
  void MapKeysFrom(const YAML::Node& v, const std::string& prefix, const std::string& source,
                   const std::filesystem::path& folder, MapConfig* config, YAML::Mark* image_mark) {
    try {
      MapKeysIn(v, prefix, source, folder, config, image_mark);
    } catch (const LoadError& e) {
      if (source.empty()) throw;
      throw OtherFileError{yaml::Format(source, e)};  // the map file's own position
    }
  }

  void MapKeysIn(const YAML::Node& v, const std::string& prefix, const std::string& source,
                 const std::filesystem::path& folder, MapConfig* config, YAML::Mark* image_mark) {
    std::map<std::string, YAML::Mark> at;
    auto fail = [](const YAML::Mark& mark, const std::string& message) { Throw(mark, message); };
    if (!v.IsMap()) {
      fail(MarkOf(v, YAML::Mark::null_mark()),
           (prefix.empty() ? std::string("map") : prefix.substr(0, prefix.size() - 1)) +
               ": must be a map of map_server keys (" + ListText(kMapFileKeys) + "), got " +
               Describe(v));
    }
    std::vector<std::string> seen;
    yaml::Problem p;
    if (!yaml::MapKeys(v, prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1), &seen, &p,
                       "map")) {
      fail(p.mark, p.message);
    }
    for (const auto& kv : v) {
      const std::string key = kv.first.Scalar();
      const std::string kp = prefix + key;
      const YAML::Node& val = kv.second;
      const YAML::Mark km = MarkOf(val, MarkOf(kv.first, YAML::Mark::null_mark()));
      at[key] = km;
      if (source.empty()) marks[kp] = km;
      auto number = [&](const char* allowed) {
        double x = 0.0;
        std::string why;
        if (!yaml::ToNumber(val, &x, &why)) fail(km, kp + ": must be " + allowed + ", got " + why);
        return x;
      };
      if (key == "file" || key == "unknown") {
        continue;  // read by WorldMap (inline only)
      } else if (key == "image") {
        if (!val.IsScalar() || val.Scalar().empty()) {
          fail(km, kp + ": must be the image's path (PGM or PNG), got " + Describe(val));
        }
        config->image = Resolve(folder, val.Scalar());
        *image_mark = km;
      } else if (key == "resolution") {
        config->resolution = number("a number in [0.01, 100] m");
      } else if (key == "origin") {
        if (!val.IsSequence() || val.size() != 3) {
          fail(km, kp + ": must be [x, y, yaw] in m, m, rad, got " +
                       (val.IsSequence() ? "a list of " + std::to_string(val.size()) : Describe(val)));
        }
        double xyz[3];
        for (std::size_t i = 0; i < 3; ++i) {
          std::string why;
          if (!yaml::ToNumber(val[i], &xyz[i], &why)) {
            fail(MarkOf(val[i], km), Idx(kp, i) + ": must be a finite number, got " + why);
          }
        }
        config->origin = Pose2{xyz[0], xyz[1], xyz[2]};
      } else if (key == "negate") {
        bool b = false;
        if (IsPlain(val) && (val.Scalar() == "0" || val.Scalar() == "1")) {
          b = val.Scalar() == "1";
        } else if (!yaml::ToBool(val, &b)) {
          fail(km, kp + ": must be 0, 1, true or false, got " + Describe(val));
        }
        config->negate = b;
      } else if (key == "occupied_thresh") {
        config->occupied_thresh = number("a number in [0, 1]");
      } else if (key == "free_thresh") {
        config->free_thresh = number("a number in [0, 1]");
      } else if (key == "mode") {
        config->mode = static_cast<MapMode>(Choice(val, kp, km, {"trinary", "scale", "raw"}));
      } else {
        fail(MarkOf(kv.first, km), kp + ": " + yaml::UnknownKeyText(key, kMapFileKeys));
      }
    }
    for (const char* required : {"image", "resolution", "origin"}) {
      if (!at.count(required)) {
        fail(MarkOf(v, YAML::Mark::null_mark()),
             prefix + required + ": missing (map_server needs image, resolution and origin)");
      }
    }
    std::string why;
    if (!config->Validate(&why)) {
      // "world.map.resolution: ..." names the key; point at it, in the file it came from.
      const std::string key = why.substr(10, why.find(':') - 10);
      const YAML::Mark km = at.count(key) ? at[key] : MarkOf(v, YAML::Mark::null_mark());
      fail(km, source.empty() ? why : why.substr(10));
    }
  }

  // ---- Moving obstacles (keys: sim/internal/mover_keys.cpp) ----

  void Movers(const YAML::Node& v, const std::string& path, const YAML::Mark& m) {
    if (!v.IsSequence()) {
      Throw(m, path + ": must be a list of moving obstacles (each a map with a shape and a "
                      "motion), got " + Describe(v));
    }
    std::vector<MovingObstacle> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const YAML::Node item = v[i];
      const std::string ip = Idx(path, i);
      marks[ip] = MarkOf(item, m);
      out.push_back(OneMover(item, ip, marks[ip]));
    }
    s_->world.movers = std::move(out);
  }

  // One of `names` (the enum's values in order); its index.
  std::size_t Choice(const YAML::Node& v, const std::string& path, const YAML::Mark& m,
                     const std::vector<std::string>& names) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (IsPlain(v) && v.Scalar() == names[i]) return i;
    }
    std::string msg = path + ": must be one of " + ListText(names) + ", got " + Describe(v);
    const bool named = v.IsScalar() &&
                       std::find(names.begin(), names.end(), v.Scalar()) != names.end();
    const std::string near = v.IsScalar() ? planners::NearestName(v.Scalar(), names) : "";
    if (named) {
      msg += " (write it without quotes: quoted, it is a string)";
    } else if (!near.empty()) {
      msg += " (did you mean '" + near + "'?)";
    }
    Throw(m, msg);
  }

  MovingObstacle OneMover(const YAML::Node& v, const std::string& path, const YAML::Mark& m) {
    if (!v.IsMap()) {
      Throw(m, path + ": must be a map with a shape and a motion, got " + Describe(v));
    }
    MovingObstacle out;
    // Shape and motion first: they decide which keys the mover takes.
    bool have_shape = false, have_motion = false;
    for (const auto& kv : v) {
      if (!kv.first.IsScalar()) continue;
      const YAML::Mark vm = MarkOf(kv.second, m);
      if (kv.first.Scalar() == "shape") {
        out.shape.kind = static_cast<MoverShape::Kind>(
            Choice(kv.second, path + ".shape", vm, {"circle", "box", "polygon"}));
        have_shape = true;
      } else if (kv.first.Scalar() == "motion") {
        out.motion = static_cast<MoverMotion>(
            Choice(kv.second, path + ".motion", vm, {"waypoints", "velocity", "social_force"}));
        have_motion = true;
      }
    }
    if (!have_shape) Throw(m, path + ".shape: missing (allowed: circle, box or polygon)");
    if (!have_motion) {
      Throw(m, path + ".motion: missing (allowed: waypoints, velocity or social_force)");
    }
    const std::vector<std::string> listed = CheckKeys(v, path, m);
    const std::set<std::string> seen(listed.begin(), listed.end());
    for (const auto& kv : v) {
      const std::string key = kv.first.Scalar();
      const std::string kp = Join(path, key);
      marks[kp] = MarkOf(kv.second, m);
      MoverValue(kv.first, kv.second, key, kp, m, &out);
    }
    const std::string kind = std::string("a ") + internal::ShapeName(out.shape.kind) + " " +
                             internal::MotionName(out.motion) + " mover";
    if (seen.count("speed") && seen.count("speeds")) {
      Throw(marks[path + ".speeds"], path + ".speeds: give `speed` or `speeds`, not both");
    }
    for (const internal::MoverKey& k : internal::MoverKeys()) {
      const std::string p = k.path;
      if (!internal::AppliesTo(k, out) || seen.count(p) || p.find('.') != std::string::npos) {
        continue;
      }
      if (p == "speed" && out.motion == MoverMotion::kWaypoints && !seen.count("speeds")) {
        Throw(m, path + ".speed: missing (" + kind + " needs `speed` or `speeds`)");
      }
      if (std::string(k.default_text) == "required") {
        Throw(m, path + "." + p + ": missing (" + kind + " needs it)");
      }
    }
    if (out.motion == MoverMotion::kSocialForce && !seen.count("speed")) {
      out.speeds = {kDefaultWalkingSpeed};
    }
    return out;
  }

  void MoverValue(const YAML::Node& k, const YAML::Node& v, const std::string& key,
                  const std::string& kp, const YAML::Mark& where, MovingObstacle* out) {
    const YAML::Mark& m = marks[kp];
    const std::string rel = kp.substr(kp.find("].") + 2);  // "radius", "social.step_time"
    const internal::MoverKey* mk = internal::FindMoverKey(rel);
    if (mk == nullptr || !internal::AppliesTo(*mk, *out)) {
      const std::string prefix = rel.find('.') == std::string::npos ? "" : rel.substr(0, rel.find('.'));
      const std::vector<std::string> known = internal::MoverChildKeys(*out, prefix);
      if (mk != nullptr) {
        Throw(MarkOf(k, where), kp + ": not a key of a " + internal::ShapeName(out->shape.kind) +
                                    " " + internal::MotionName(out->motion) +
                                    " mover (known here: " + ListText(known) + ")");
      }
      UnknownKey(MarkOf(k, where), kp, key, known);
    }
    const std::string allowed = internal::MoverAllowedText(*mk);
    std::string why;
    switch (mk->kind) {
      case internal::MoverKeyKind::kShape:
      case internal::MoverKeyKind::kMotion:
        return;  // read first
      case internal::MoverKeyKind::kName:
        if (!v.IsScalar()) Throw(m, kp + ": must be a name, got " + Describe(v));
        out->name = v.Scalar();
        return;
      case internal::MoverKeyKind::kMode:
        out->mode = static_cast<PathMode>(Choice(v, kp, m, {"loop", "ping_pong", "once"}));
        return;
      case internal::MoverKeyKind::kNumber: {
        const double x = Number(v, kp, m, allowed.c_str());
        if (!internal::CheckMoverNumber(*mk, x, kp, &why)) Throw(m, why);
        if (rel == "speed") {
          out->speeds = {x};
        } else {
          *mk->number(*out) = x;
        }
        return;
      }
      case internal::MoverKeyKind::kPoint: {
        const Vec2 p = Point(v, kp, m);
        (rel == "size" ? out->shape.size : rel == "start" ? out->start : out->velocity) = p;
        return;
      }
      case internal::MoverKeyKind::kPoints:
        (rel == "points" ? out->shape.points : out->path) = Points(v, kp, m);
        return;
      case internal::MoverKeyKind::kNumbers: {
        if (!v.IsSequence()) Throw(m, kp + ": must be " + allowed + ", got " + Describe(v));
        out->speeds.clear();
        for (std::size_t i = 0; i < v.size(); ++i) {
          const std::string ep = Idx(kp, i);
          marks[ep] = MarkOf(v[i], m);
          // Each element has the range of one `speed`.
          const internal::MoverKey& one = *internal::FindMoverKey("speed");
          const std::string each = internal::MoverAllowedText(one);
          const double x = Number(v[i], ep, marks[ep], each.c_str());
          if (!internal::CheckMoverNumber(one, x, ep, &why)) Throw(marks[ep], why);
          out->speeds.push_back(x);
        }
        return;
      }
      case internal::MoverKeyKind::kRegion: {
        out->region = MinMax(v, kp, m, "a region needs both");
        return;
      }
      case internal::MoverKeyKind::kMap: {
        if (!v.IsMap()) {
          Throw(m, kp + ": must be a map of social force parameters, got " + Describe(v));
        }
        CheckKeys(v, kp, m);
        for (const auto& kv : v) {
          const std::string sub = kv.first.Scalar();
          const std::string sp = Join(kp, sub);
          marks[sp] = MarkOf(kv.second, m);
          MoverValue(kv.first, kv.second, sub, sp, m, out);
        }
        return;
      }
    }
  }

  void Planners(const YAML::Node& v, const std::string& path, const YAML::Mark& m) {
    if (!v.IsMap()) {
      Throw(m, path + ": must be a map from planner name to parameters, got " + Describe(v));
    }
    CheckKeys(v, path, m);
    for (const auto& kv : v) {
      const std::string name = kv.first.Scalar();
      const std::string pp = Join(path, name);
      std::string error;
      if (!internal::CheckPlannerName(name, pp, &error)) Throw(MarkOf(kv.first, m), error);
      marks[pp] = MarkOf(kv.second, m);
      const YAML::Node& params = kv.second;
      if (!params.IsMap()) {
        Throw(marks[pp], pp + ": must be a map of parameter: number, got " + Describe(params));
      }
      CheckKeys(params, pp, marks[pp]);
      planners::ParamMap& out = s_->planner_params[name];
      for (const auto& kv2 : params) {
        const std::string key = kv2.first.Scalar();
        const std::string kp = Join(pp, key);
        marks[kp] = MarkOf(kv2.second, marks[pp]);
        out[key] = ParamScalar(kv2.second, kp, marks[kp]);
        // The field's type and range now, so the message points here; the whole config
        // (cross-field rules) is checked once by Scenario::Validate after every override.
        std::string why;
        if (!internal::CheckPlannerParam(name, key, &out[key], &why)) Throw(marks[kp], why);
      }
    }
  }

  // A parameter value as written: true/false, a whole number, a finite number or a name.
  planners::ParamValue ParamScalar(const YAML::Node& v, const std::string& path,
                                   const YAML::Mark& m) {
    if (!IsPlain(v)) {
      Throw(m, path + ": must be a number, true/false or a name, got " + Describe(v));
    }
    planners::ParamValue value;
    std::string why;
    if (!yaml::ToParamValue(v, &value, &why)) Throw(m, path + ": must be finite, got " + why);
    return value;
  }

  Scenario* s_;
  bool file_mode_;
};

// ---- Parsing ------------------------------------------------------------------------

YAML::Node ParseYaml(std::string_view text, const yaml::Limits& limits) {
  YAML::Node root;
  yaml::Problem p;
  if (!yaml::Parse(text, limits, &root, &p)) throw p;
  return root;
}

/// The mark of `message`'s key path, or of the nearest enclosing key that has one.
YAML::Mark FindMark(const std::map<std::string, YAML::Mark>& marks, const std::string& message,
                    const YAML::Mark& fallback) {
  std::string path = message.substr(0, message.find(": "));
  while (!path.empty()) {
    if (auto it = marks.find(path); it != marks.end()) return it->second;
    const std::size_t cut = path.back() == ']' ? path.rfind('[') : path.rfind('.');
    if (cut == std::string::npos) break;
    path.erase(cut);
  }
  return fallback;
}

bool LoadText(std::string_view yaml, const std::string& source, Scenario* out,
              std::string* error) {
  Scenario s;
  s.source = source;
  Loader loader(&s, /*file_mode=*/true);
  const YAML::Mark top = YAML::Mark::null_mark();
  try {
    const YAML::Node root = ParseYaml(yaml, ScenarioLimits());
    if (!root.IsMap()) {
      Throw(MarkOf(root, top), "scenario: must be a map of scenario keys (name, goal, world, "
                               "...), got " + Describe(root));
    }
    loader.Map(root, "", top);
    std::string why;
    if (!internal::CheckPlannerName(s.planner, "planner", &why)) {
      Throw(FindMark(loader.marks, why, top), why);
    }
    if (!s.Validate(&why)) {
      // A value the robot file set (and the scenario did not) is blamed in the robot file.
      const std::string key = why.substr(0, why.find(": "));
      if (!loader.marks.count(key) && loader.robot_marks.count(key)) {
        throw OtherFileError{yaml::Format(loader.robot_source, {loader.robot_marks[key], why})};
      }
      Throw(FindMark(loader.marks, why, top), why);
    }
  } catch (const LoadError& e) {
    if (error) *error = yaml::Format(source, e);
    return false;
  } catch (const OtherFileError& e) {
    if (error) *error = e.line;
    return false;
  }
  *out = std::move(s);
  return true;
}

// ---- Writing -------------------------------------------------------------------------

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string ObstacleText(const Obstacle& o) {
  if (const auto* w = std::get_if<Wall>(&o)) {
    return "{type: wall, points: " + PointsText(w->points) +
           ", thickness: " + FormatNumber(w->thickness) + "}";
  }
  if (const auto* b = std::get_if<Box>(&o)) {
    return "{type: box, center: " + PointText(b->center) + ", size: " + PointText(b->size) +
           ", angle: " + FormatNumber(b->angle) + "}";
  }
  if (const auto* c = std::get_if<Circle>(&o)) {
    return "{type: circle, center: " + PointText(c->center) +
           ", radius: " + FormatNumber(c->radius) + "}";
  }
  return "{type: polygon, points: " + PointsText(std::get<Polygon>(o).points) + "}";
}

/// Lines of the structured keys of one section, indented for it.
std::string StructuredText(const Scenario& s, const std::string& section) {
  std::string out;
  if (section == "world") {
    if (s.world.bounds) {
      out += "  bounds: {min: " + PointText(s.world.bounds->first) +
             ", max: " + PointText(s.world.bounds->second) + "}\n";
    }
    out += "  obstacles:";
    if (s.world.obstacles.empty()) out += " []";
    out += "\n";
    for (const Obstacle& o : s.world.obstacles) out += "    - " + ObstacleText(o) + "\n";
    if (s.world.map) {
      // Inline keys with the image's absolute path, so the written file loads from any folder.
      const MapConfig& c = s.world.map->config;
      static const char* kModes[] = {"trinary", "scale", "raw"};
      out += "  map: {image: " + Quote(std::filesystem::absolute(c.image).lexically_normal().string()) +
             ", resolution: " + FormatNumber(c.resolution) + ", origin: [" +
             FormatNumber(c.origin.x) + ", " + FormatNumber(c.origin.y) + ", " +
             FormatNumber(c.origin.theta) + "], negate: " + (c.negate ? "1" : "0") +
             ", occupied_thresh: " + FormatNumber(c.occupied_thresh) +
             ", free_thresh: " + FormatNumber(c.free_thresh) + ", mode: " +
             kModes[static_cast<int>(c.mode)] + ", unknown: " +
             (c.unknown == MapUnknown::kObstacle ? "obstacle" : "free") + "}\n";
    }
    if (!s.world.movers.empty()) {
      out += "  movers:\n";
      for (const MovingObstacle& m : s.world.movers) out += "    - " + internal::MoverYaml(m) + "\n";
    }
  } else if (section == "robot") {
    out += "  body_polygon: " + PointsText(s.robot.body_polygon) + "\n";
  }
  return out;
}

std::vector<std::string> Split(const std::string& path) {
  std::vector<std::string> out;
  std::size_t b = 0;
  while (true) {
    const std::size_t e = path.find('.', b);
    out.push_back(path.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) return out;
    b = e + 1;
  }
}

/// `dep.w_angle` is short for `planners.dep.w_angle` when `dep` is a planner, not a section.
std::vector<std::string> CanonicalParts(const std::string& key_path) {
  std::vector<std::string> parts = Split(key_path);
  const std::vector<std::string> top = ChildKeys("");
  if (parts.size() >= 2 && std::find(top.begin(), top.end(), parts[0]) == top.end()) {
    for (const planners::PlannerInfo& info : planners::AllPlanners()) {
      if (parts[0] == info.name) {
        parts.insert(parts.begin(), "planners");
        break;
      }
    }
  }
  return parts;
}

YAML::Node Wrap(const std::vector<std::string>& parts, std::size_t i, const YAML::Node& value) {
  if (i == parts.size()) return value;
  YAML::Node map(YAML::NodeType::Map);
  map[parts[i]] = Wrap(parts, i + 1, value);  // fresh nodes only: yaml-cpp's = rebinds refs
  return map;
}

}  // namespace

bool LoadScenarioString(std::string_view yaml, const std::string& source_name, Scenario* out,
                        std::string* error) {
  return LoadText(yaml, source_name, out, error);
}

bool LoadScenarioFile(const std::string& path, Scenario* out, std::string* error) {
  std::string text;
  if (!yaml::ReadFile(path, kMaxScenarioBytes, "scenario", &text, error)) return false;
  return LoadText(text, path, out, error);
}

bool ApplySetting(Scenario* s, const std::string& key_path, const std::string& value,
                  std::string* error) {
  const std::string where = "--set " + key_path;
  const std::vector<std::string> parts = CanonicalParts(key_path);
  Scenario copy = *s;
  Loader loader(&copy, /*file_mode=*/false);
  try {
    for (const std::string& p : parts) {
      if (p.empty()) {
        Throw(YAML::Mark::null_mark(),
              key_path + ": empty part in the key (allowed: section.key, e.g. lidar.beams)");
      }
    }
    YAML::Node node;  // an empty value is "nothing", which every key rejects
    if (value.find_first_not_of(" \t") != std::string::npos) {
      yaml::Limits limits = ScenarioLimits();
      limits.what = key_path + ": value";
      node = ParseYaml(value, limits);
    }
    loader.Map(Wrap(parts, 0, node), "", YAML::Mark::null_mark());
    std::string why;
    if (parts.size() == 1 && parts[0] == "planner" &&
        !internal::CheckPlannerName(copy.planner, "planner", &why)) {
      Throw(YAML::Mark::null_mark(), why);
    }
  } catch (const LoadError& e) {
    if (error) *error = yaml::Escape(where + ": " + e.message);
    return false;
  } catch (const OtherFileError& e) {
    if (error) *error = yaml::Escape(where + ": " + e.line);
    return false;
  }
  *s = std::move(copy);
  return true;
}

bool ApplySettings(Scenario* s, std::span<const std::string> assignments, std::string* error) {
  Scenario copy = *s;
  std::vector<std::string> keys;
  for (const std::string& a : assignments) {
    const std::size_t eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      if (error) *error = yaml::Escape("--set " + a + ": must be key=value (e.g. lidar.beams=180)");
      return false;
    }
    keys.push_back(a.substr(0, eq));
    if (!ApplySetting(&copy, keys.back(), a.substr(eq + 1), error)) return false;
  }
  std::string why;
  if (!copy.Validate(&why)) {
    // Blame the last --set whose key the message is about (or that encloses it).
    const std::string path = why.substr(0, why.find(": "));
    std::string blamed;
    for (const std::string& k : keys) {
      std::string canonical;
      for (const std::string& p : CanonicalParts(k)) canonical += (canonical.empty() ? "" : ".") + p;
      if (path == canonical || path.compare(0, canonical.size() + 1, canonical + ".") == 0 ||
          path.compare(0, canonical.size() + 1, canonical + "[") == 0) {
        blamed = k;
      }
    }
    if (error) {
      *error = yaml::Escape((blamed.empty() ? std::string("--set") : "--set " + blamed) + ": " + why);
    }
    return false;
  }
  *s = std::move(copy);
  return true;
}

std::string WriteScenarioYaml(const Scenario& s) {
  std::string out = "# Written by depbench; every key with its effective value.\n";
  std::vector<std::string> open;  // the maps the last key was written in
  std::string section;
  auto close_section = [&]() {
    if (!section.empty()) out += StructuredText(s, section);
  };
  for (const Field& f : internal::Fields()) {
    const std::string text = internal::ValueText(f, s);
    if (text.empty() && std::holds_alternative<std::optional<double>*>(internal::ConstRef(f, s))) {
      continue;  // absent optional: absent in the file too
    }
    const std::vector<std::string> parts = Split(f.path);
    const std::string sec = parts.size() > 1 ? parts[0] : "";
    if (sec != section) {
      close_section();
      section = sec;
    }
    std::size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) {
      ++common;
    }
    open.resize(common);
    for (std::size_t i = common; i + 1 < parts.size(); ++i) {
      out += std::string(2 * i, ' ') + parts[i] + ":\n";
      open.push_back(parts[i]);
    }
    const bool quoted = std::holds_alternative<std::string*>(internal::ConstRef(f, s));
    out += std::string(2 * (parts.size() - 1), ' ') + parts.back() + ": " +
           (quoted ? Quote(text) : text) + "\n";
  }
  close_section();
  if (s.view) {
    out += "plot:\n  view: {min: " + PointText(s.view->first) + ", max: " + PointText(s.view->second) +
           "}\n";
  }
  if (!s.planner_params.empty()) {
    out += "planners:\n";
    for (const auto& [name, params] : s.planner_params) {
      out += "  " + name + ":";
      out += params.empty() ? " {}\n" : "\n";
      for (const auto& [key, value] : params) {
        const std::string text = planners::FormatValue(value);
        const bool is_name = std::holds_alternative<std::string>(value);
        out += "    " + key + ": " + (is_name ? Quote(text) : text) + "\n";
      }
    }
  }
  return out;
}

std::vector<ScenarioKeyInfo> ScenarioKeys() {
  const Scenario defaults;
  std::vector<ScenarioKeyInfo> out;
  for (const Field& f : internal::Fields()) {
    std::string def = internal::ValueText(f, defaults);
    if (kRequired.count(f.path)) {
      const std::string path = f.path;
      const std::string parent = path.substr(0, path.find('.'));
      // start.x: required only once a start map is written at all.
      def = (parent == path || kRequired.count(parent)) ? "required"
                                                          : def + ", required in `" + parent + "`";
    }
    out.push_back({f.path, internal::AllowedText(f), f.unit, def, f.doc});
  }
  return out;
}

std::vector<std::pair<std::string, ScenarioScalar>> ScenarioScalars(const Scenario& s) {
  std::vector<std::pair<std::string, ScenarioScalar>> out;
  for (const Field& f : internal::Fields()) {
    const FieldRef r = internal::ConstRef(f, s);
    ScenarioScalar v;
    if (const auto* d = std::get_if<double*>(&r)) {
      v = **d;
    } else if (const auto* i = std::get_if<int*>(&r)) {
      v = static_cast<std::int64_t>(**i);
    } else if (const auto* u = std::get_if<std::uint64_t*>(&r)) {
      v = **u;
    } else if (const auto* b = std::get_if<bool*>(&r)) {
      v = **b;
    } else if (const auto* o = std::get_if<std::optional<double>*>(&r)) {
      if ((*o)->has_value()) v = ***o;
    } else {
      v = internal::ValueText(f, s);  // strings and enums
    }
    out.emplace_back(f.path, std::move(v));
  }
  return out;
}

std::string MoverKeysMarkdown() { return internal::MoverKeysMarkdown(); }

std::string ScenarioKeysMarkdown() {
  std::string out;
  std::string section = "-";
  for (const ScenarioKeyInfo& k : ScenarioKeys()) {
    const std::size_t dot = k.path.find('.');
    const std::string sec = dot == std::string::npos ? "" : k.path.substr(0, dot);
    if (sec != section) {
      section = sec;
      out += "\n#### " + (sec.empty() ? std::string("Top level") : "`" + sec + "`") + "\n\n";
      out += "| Key | Allowed | Unit | Default | Meaning |\n|---|---|---|---|---|\n";
      if (sec == "robot") {
        out += "| `robot.file` | the path of a robot file, relative to the scenario's folder | | "
               "absent | The robot and its scanner from a file (robots/README.md): its `robot`, "
               "`lidar`, `controller.v_com` and `odometry.ticks_per_rev` keys, read before "
               "the scenario's, which override them. Absent: the paper's robot, as "
               "`robots/paper.yaml`. |\n";
      }
    }
    std::string def = k.default_value.empty() ? "absent" : k.default_value;
    if (def != "required" && def != "absent") {
      const std::size_t comma = def.find(',');
      def = "`" + def.substr(0, comma) + "`" + (comma == std::string::npos ? "" : def.substr(comma));
    }
    out += "| `" + k.path + "` | " + k.allowed + " | " + k.unit + " | " + def + " | " + k.doc +
           " |\n";
  }
  out += "\n#### Structured values\n\n| Value | Allowed | Why |\n|---|---|---|\n";
  for (const internal::ExtentRule& r : internal::ExtentRules()) {
    out += "| " + r.what + " | " + r.allowed + " | " + r.why + " |\n";
  }
  return out;
}

}  // namespace depbench::sim
