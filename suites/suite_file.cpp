#include "suites/suite_file.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <set>

#include "planners/error.h"
#include "planners/registry.h"
#include "suites/families.h"
#include "sim/strict_yaml.h"
#include "sim/scenario_io.h"

namespace depbench::suites {

namespace yaml = sim::yaml;
using planners::Pose2;
using planners::Vec2;
namespace {

namespace fs = std::filesystem;

using planners::Fail;

struct Reader {
  std::string source;
  std::string base_dir;
  std::string* error;

  std::string Err(const YAML::Node& n, const std::string& key, const std::string& what) const {
    return yaml::Error(source, n, key, what);
  }

  bool ParseChoice(const YAML::Node& n, const std::string& key, bool integer, ParamChoice* c) {
    if (n.IsScalar()) {
      c->kind = ParamChoice::Kind::kFixed;
      if (!yaml::GetNumber(source, n, key, &c->lo, error)) return false;
      c->hi = c->lo;
    } else if (n.IsSequence()) {
      if (n.size() != 2) {
        return Fail(error, Err(n, key,
                               "a range is [lo, hi] with 2 numbers, got " +
                                   std::to_string(n.size()) +
                                   " (for a list of values write {values: [...]})"));
      }
      c->kind = ParamChoice::Kind::kUniform;
      if (!yaml::GetNumber(source, n[0], key + "[0]", &c->lo, error) ||
          !yaml::GetNumber(source, n[1], key + "[1]", &c->hi, error)) {
        return false;
      }
      if (!(c->lo <= c->hi)) {
        return Fail(error, Err(n, key, "range [lo, hi] needs lo <= hi"));
      }
    } else if (n.IsMap()) {
      if (!yaml::CheckMap(source, n, key, {"values"}, error)) return false;
      const YAML::Node v = n["values"];
      if (!v || !v.IsSequence() || v.size() == 0) {
        return Fail(error, Err(n, key + ".values", "expected a non-empty list of numbers"));
      }
      if (v.size() > kMaxSweepValues) {
        return Fail(error, Err(n, key + ".values",
                               "a sweep of " + std::to_string(v.size()) + " values (allowed: at "
                               "most " + std::to_string(kMaxSweepValues) + "; each is built "
                               "before the first run)"));
      }
      c->kind = ParamChoice::Kind::kValues;
      for (std::size_t i = 0; i < v.size(); ++i) {
        double x = 0.0;
        if (!yaml::GetNumber(source, v[i], key + ".values[" + std::to_string(i) + "]", &x, error)) {
          return false;
        }
        c->values.push_back(x);
      }
    } else {
      return Fail(error, Err(n, key, "expected a number, [lo, hi] or {values: [...]}"));
    }
    if (integer) {
      std::vector<double> all = c->values;
      all.push_back(c->lo);
      all.push_back(c->hi);
      for (double x : all) {
        if (x != std::floor(x)) {
          return Fail(error, Err(n, key, "must be whole numbers (an integer parameter)"));
        }
      }
    }
    return true;
  }

  bool ParseSettings(const YAML::Node& n, const std::string& key,
                     std::vector<std::pair<std::string, std::string>>* out) {
    std::vector<std::string> keys;
    if (!yaml::Keys(source, n, key, &keys, error)) return false;
    for (const auto& kv : n) {
      YAML::Emitter e;
      e << YAML::Flow << kv.second;
      out->emplace_back(kv.first.Scalar(), e.c_str());
    }
    return true;
  }

  bool ParseScenario(const YAML::Node& n, const std::string& key, int default_trials,
                     int default_seeds_per_world, SuiteScenario* s) {
    if (!yaml::CheckMap(source, n, key,
                        {"file", "family", "name", "params", "seeds_per_world", "set", "trials"},
                        error)) {
      return false;
    }
    s->where = yaml::Where(source, n);
    const bool has_file = static_cast<bool>(n["file"]);
    const bool has_family = static_cast<bool>(n["family"]);
    if (has_file == has_family) {
      std::string families;
      for (const std::string& f : FamilyNames()) families += (families.empty() ? "" : ", ") + f;
      return Fail(error, Err(n, key, "give exactly one of 'file' (a scenario file) and 'family' "
                                     "(" + families + ")"));
    }
    s->trials = default_trials;
    if (n["trials"]) {
      std::int64_t t = 0;
      if (!yaml::GetInt(source, n["trials"], key + ".trials", 1, 100000, &t, error)) return false;
      s->trials = static_cast<int>(t);
    }
    if (n["set"] && !ParseSettings(n["set"], key + ".set", &s->settings)) return false;
    s->seeds_per_world = has_family ? default_seeds_per_world : 1;
    if (n["seeds_per_world"]) {
      if (has_file) {
        return Fail(error, Err(n["seeds_per_world"], key + ".seeds_per_world",
                               "only family entries take seeds_per_world (a file is one world)"));
      }
      std::int64_t k = 0;
      if (!yaml::GetInt(source, n["seeds_per_world"], key + ".seeds_per_world", 1, 100000, &k,
                        error)) {
        return false;
      }
      s->seeds_per_world = static_cast<int>(k);
    }
    if (has_file) {
      if (n["params"]) {
        return Fail(error, Err(n["params"], key + ".params",
                               "only family entries take params (use 'set' for a file's keys)"));
      }
      std::string rel;
      if (!yaml::GetString(source, n["file"], key + ".file", &rel, error)) return false;
      const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(base_dir) / rel;
      s->file = p.lexically_normal().string();
      std::error_code ec;
      if (!fs::is_regular_file(s->file, ec)) {
        return Fail(error, Err(n["file"], key + ".file",
                               "no such scenario file '" + s->file + "' (paths are relative to "
                               "the suite file's folder)"));
      }
      std::string why;
      if (!sim::LoadScenarioFile(s->file, &s->loaded, &why)) {
        return Fail(error, Err(n["file"], key + ".file", "bad scenario file: " + why));
      }
      s->name = s->loaded.name;
    } else {
      if (!yaml::GetString(source, n["family"], key + ".family", &s->family, error)) return false;
      std::vector<FamilyParamInfo> infos;
      std::string why;
      if (!FamilyParams(s->family, &infos, &why)) {
        return Fail(error, Err(n["family"], key + ".family", why));
      }
      s->name = s->family;
      if (n["params"]) {
        const YAML::Node params = n["params"];
        std::vector<std::string> allowed;
        for (const FamilyParamInfo& i : infos) allowed.push_back(i.name);
        if (!yaml::CheckMap(source, params, key + ".params", allowed, error)) return false;
        for (const auto& kv : params) {
          const std::string k = kv.first.Scalar();
          bool integer = false;
          for (const FamilyParamInfo& i : infos) integer = integer || (i.name == k && i.integer);
          if (!ParseChoice(kv.second, key + ".params." + k, integer, &s->params[k])) return false;
        }
      }
    }
    if (n["name"] && !yaml::GetString(source, n["name"], key + ".name", &s->name, error)) {
      return false;
    }
    if (!yaml::SafeName(s->name)) {
      return Fail(error, Err(n["name"] ? n["name"] : n, key + ".name",
                             "'" + s->name + "' cannot name a folder (allowed: letters, digits, "
                             "'_', '-', '.'; give a 'name')"));
    }
    return true;
  }

  // The elements of the sequence `node` (`list` in messages), each through
  // parse(reader, element, key, T*) (a member such as &Reader::ParsePlanner), appended to `out`. Each one's `name` (the key `name_key`) must be
  // new, else "<list>[i].<name_key>: <what> 'x' used twice (<hint>)".
  template <typename T, typename Parse>
  bool ParseNamedList(const YAML::Node& node, const std::string& list, const char* name_key,
                      const char* what, const char* hint, std::string T::*name,
                      const Parse& parse, std::vector<T>* out) {
    std::set<std::string> names;
    for (std::size_t i = 0; i < node.size(); ++i) {
      T item;
      const std::string key = list + "[" + std::to_string(i) + "]";
      if (!std::invoke(parse, *this, node[i], key, &item)) return false;
      if (!names.insert(item.*name).second) {
        return Fail(error, Err(node[i], key + "." + name_key,
                               std::string(what) + " '" + item.*name + "' used twice (" + hint +
                                   ")"));
      }
      out->push_back(std::move(item));
    }
    return true;
  }

  bool ParsePlanner(const YAML::Node& n, const std::string& key, SuitePlanner* p) {
    // Never assign one YAML::Node to another: yaml-cpp's operator= rewrites the node
    // referred to, not the handle.
    if (n.IsScalar()) {
      if (!yaml::GetString(source, n, key, &p->planner, error)) return false;
    } else {
      if (!yaml::CheckMap(source, n, key, {"label", "planner", "params", "recovery", "guide"}, error)) {
        return false;
      }
      if (!n["planner"]) return Fail(error, Err(n, key + ".planner", "missing (e.g. planner: dep)"));
      if (!yaml::GetString(source, n["planner"], key + ".planner", &p->planner, error)) return false;
      if (n["params"]) {
        std::vector<std::string> keys;
        if (!yaml::Keys(source, n["params"], key + ".params", &keys, error)) return false;
        for (const auto& kv : n["params"]) {
          const std::string k = kv.first.Scalar();
          planners::ParamValue v;
          if (!yaml::GetParamValue(source, kv.second, key + ".params." + k, &v, error)) return false;
          p->params[k] = v;
        }
      }
      if (n["label"] && !yaml::GetString(source, n["label"], key + ".label", &p->label, error)) {
        return false;
      }
      if (n["recovery"]) {
        std::string mode;
        planners::recovery::RecoveryMode m{};
        if (!yaml::GetString(source, n["recovery"], key + ".recovery", &mode, error)) return false;
        if (!planners::recovery::ParseRecoveryMode(mode, &m)) {
          return Fail(error, Err(n["recovery"], key + ".recovery",
                                 "must be none, turn or backup, got '" + mode + "'"));
        }
        p->recovery = m;
      }
      if (n["guide"]) {
        std::string mode;
        planners::guide::GuideMode m{};
        if (!yaml::GetString(source, n["guide"], key + ".guide", &mode, error)) return false;
        if (!planners::guide::ParseGuideMode(mode, &m)) {
          return Fail(error, Err(n["guide"], key + ".guide",
                                 "must be none or grid, got '" + mode + "'"));
        }
        p->guide = m;
      }
    }
    if (p->label.empty()) p->label = p->planner;
    std::string why;
    auto config = planners::DefaultConfig(p->planner, &why);
    if (!config) return Fail(error, Err(n.IsMap() ? n["planner"] : n, key + ".planner", why));
    for (auto& [k, v] : p->params) {
      if (!config->Set(k, v, &why)) {
        return Fail(error, Err(n["params"][k], key + ".params." + k, why));
      }
      v = config->Get(static_cast<std::size_t>(config->FindField(k)));  // the field's type
    }
    if (!config->Validate(&why)) {
      return Fail(error, Err(n.IsMap() && n["params"] ? n["params"] : n, key + ".params", why));
    }
    if (!yaml::SafeName(p->label)) {
      return Fail(error, Err(n, key + ".label",
                             "'" + p->label + "' cannot name a folder (allowed: letters, digits, "
                             "'_', '-', '.')"));
    }
    return true;
  }

  // `- ../robots/jackal.yaml` or `- {file: ..., name: ...}`; the file is read (strictly)
  // onto a default scenario, so a bad robot file fails here with its own position.
  bool ParseRobot(const YAML::Node& n, const std::string& key, SuiteRobot* r) {
    std::string rel;
    const YAML::Node file = n.IsMap() ? n["file"] : n;
    if (n.IsMap()) {
      if (!yaml::CheckMap(source, n, key, {"file", "name"}, error)) return false;
      if (!file) return Fail(error, Err(n, key + ".file", "missing (e.g. file: ../../robots/jackal.yaml)"));
    }
    const std::string file_key = n.IsMap() ? key + ".file" : key;
    if (!yaml::GetString(source, file, file_key, &rel, error)) return false;
    // Absolute: ApplySetting would resolve a relative path against the scenario's folder.
    r->file = fs::absolute(fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(base_dir) / rel)
                  .lexically_normal()
                  .string();
    r->where = yaml::Where(source, n);
    r->name = fs::path(rel).stem().string();
    if (n.IsMap() && n["name"] &&
        !yaml::GetString(source, n["name"], key + ".name", &r->name, error)) {
      return false;
    }
    if (!yaml::SafeName(r->name)) {
      return Fail(error, Err(n.IsMap() && n["name"] ? n["name"] : n, key + ".name",
                             "'" + r->name + "' cannot name a folder (allowed: letters, digits, "
                             "'_', '-', '.'; give a 'name')"));
    }
    std::error_code ec;
    if (!fs::is_regular_file(r->file, ec)) {
      return Fail(error, Err(file, file_key, "no such robot file '" + r->file + "' (paths are "
                                             "relative to the suite file's folder)"));
    }
    sim::Scenario probe;
    std::string why;
    if (!sim::ApplySetting(&probe, "robot.file", QuotedPath(r->file), &why)) {
      // "--set robot.file: robots/x.yaml:3:10: ..." names the robot file's own position.
      return Fail(error, Err(file, file_key, "bad robot file: " + why.substr(why.find(": ") + 2)));
    }
    return true;
  }

  bool Amplitude(const YAML::Node& n, const std::string& key, double* out) {
    if (!yaml::GetNumber(source, n, key, out, error)) return false;
    if (*out < 0.0) return Fail(error, Err(n, key, "must be >= 0 (an amplitude)"));
    return true;
  }

  bool ParseVary(const YAML::Node& n, SuiteVariation* v) {
    if (!yaml::CheckMap(source, n, "vary",
                        {"start", "obstacles", "movers", "sensor_noise", "odometry_noise"}, error)) {
      return false;
    }
    if (const YAML::Node s = n["start"]) {
      if (!yaml::CheckMap(source, s, "vary.start", {"x", "y", "theta"}, error)) return false;
      if (s["x"] && !Amplitude(s["x"], "vary.start.x", &v->start_x)) return false;
      if (s["y"] && !Amplitude(s["y"], "vary.start.y", &v->start_y)) return false;
      if (s["theta"] && !Amplitude(s["theta"], "vary.start.theta", &v->start_theta)) return false;
      if (v->start_theta > 3.14159) {
        return Fail(error, Err(s["theta"], "vary.start.theta", "must be <= pi rad"));
      }
    }
    if (const YAML::Node o = n["obstacles"]) {
      if (!yaml::CheckMap(source, o, "vary.obstacles", {"x", "y"}, error)) return false;
      if (o["x"] && !Amplitude(o["x"], "vary.obstacles.x", &v->obstacle_x)) return false;
      if (o["y"] && !Amplitude(o["y"], "vary.obstacles.y", &v->obstacle_y)) return false;
    }
    if (const YAML::Node m = n["movers"]) {
      if (!yaml::CheckMap(source, m, "vary.movers", {"phase", "speed"}, error)) return false;
      if (m["phase"] && !Amplitude(m["phase"], "vary.movers.phase", &v->mover_phase)) return false;
      if (m["speed"] && !Amplitude(m["speed"], "vary.movers.speed", &v->mover_speed)) return false;
      if (v->mover_speed >= 1.0) {
        return Fail(error, Err(m["speed"], "vary.movers.speed",
                               "must be < 1 (a relative amplitude: speeds stay positive)"));
      }
    }
    if (n["sensor_noise"] &&
        !yaml::GetBool(source, n["sensor_noise"], "vary.sensor_noise", &v->sensor_noise, error)) {
      return false;
    }
    if (n["odometry_noise"] && !yaml::GetBool(source, n["odometry_noise"], "vary.odometry_noise",
                                              &v->odometry_noise, error)) {
      return false;
    }
    return true;
  }

  bool ParseSuite(const YAML::Node& root, Suite* suite) {
    if (!yaml::CheckMap(source, root, "",
                        {"name", "seed", "trials", "seeds_per_world", "wall_budget_s", "scenarios",
                         "planners", "robots", "vary"},
                        error)) {
      return false;
    }
    suite->source = source;
    suite->base_dir = base_dir;
    suite->name = fs::path(source).stem().string();
    if (root["name"] && !yaml::GetString(source, root["name"], "name", &suite->name, error)) {
      return false;
    }
    if (!yaml::SafeName(suite->name)) {
      return Fail(error, Err(root["name"] ? root["name"] : root, "name",
                             "'" + suite->name + "' cannot name a folder (allowed: 1 to 100 of "
                             "letters, digits, '_', '-', '.', not '.' or '..'; give a 'name')"));
    }
    if (root["seed"] && !yaml::GetUint64(source, root["seed"], "seed", &suite->seed, error)) {
      return false;
    }
    if (root["trials"]) {
      std::int64_t t = 0;
      if (!yaml::GetInt(source, root["trials"], "trials", 1, 100000, &t, error)) return false;
      suite->trials = static_cast<int>(t);
    }
    if (root["seeds_per_world"]) {
      std::int64_t k = 0;
      if (!yaml::GetInt(source, root["seeds_per_world"], "seeds_per_world", 1, 100000, &k, error)) {
        return false;
      }
      suite->seeds_per_world = static_cast<int>(k);
    }
    if (root["wall_budget_s"]) {
      if (!yaml::GetNumber(source, root["wall_budget_s"], "wall_budget_s", &suite->wall_budget_s,
                           error)) {
        return false;
      }
      if (suite->wall_budget_s < 0.0) {
        return Fail(error, Err(root["wall_budget_s"], "wall_budget_s", "must be >= 0 s (0: none)"));
      }
    }
    if (root["vary"] && !ParseVary(root["vary"], &suite->vary)) return false;

    const YAML::Node scenarios = root["scenarios"];
    if (!scenarios || !scenarios.IsSequence() || scenarios.size() == 0) {
      return Fail(error, Err(scenarios ? scenarios : root, "scenarios",
                             "expected a non-empty list of {file: ...} or {family: ...}"));
    }
    const auto scenario = [&](Reader& r, const YAML::Node& n, const std::string& key,
                              SuiteScenario* s) {
      return r.ParseScenario(n, key, suite->trials, suite->seeds_per_world, s);
    };
    if (!ParseNamedList(scenarios, "scenarios", "name", "scenario name", "give a 'name'",
                        &SuiteScenario::name, scenario, &suite->scenarios)) {
      return false;
    }
    const YAML::Node planners_node = root["planners"];
    if (!planners_node || !planners_node.IsSequence() || planners_node.size() == 0) {
      return Fail(error, Err(planners_node ? planners_node : root, "planners",
                             "expected a non-empty list of planner names or {label, planner, params}"));
    }
    if (!ParseNamedList(planners_node, "planners", "label", "label", "give each a 'label'",
                        &SuitePlanner::label, &Reader::ParsePlanner, &suite->planners)) {
      return false;
    }
    if (const YAML::Node robots = root["robots"]) {
      if (!robots.IsSequence() || robots.size() == 0) {
        return Fail(error, Err(robots, "robots",
                               "expected a non-empty list of robot files or {file, name}"));
      }
      if (!ParseNamedList(robots, "robots", "name", "robot name", "give each a 'name'",
                          &SuiteRobot::name, &Reader::ParseRobot, &suite->robots)) {
        return false;
      }
      // Every planner label once per robot, named for both.
      std::vector<SuitePlanner> per_robot;
      std::set<std::string> robot_labels;
      for (const SuitePlanner& p : suite->planners) {
        for (std::size_t r = 0; r < suite->robots.size(); ++r) {
          SuitePlanner q = p;
          q.label = p.label + "." + suite->robots[r].name;
          q.robot = static_cast<int>(r);
          if (!yaml::SafeName(q.label) || !robot_labels.insert(q.label).second) {
            return Fail(error, Err(robots[r], "robots[" + std::to_string(r) + "]",
                                   "label '" + q.label + "' cannot name a folder or is used "
                                   "twice (rename the planner label or the robot)"));
          }
          per_robot.push_back(std::move(q));
        }
      }
      suite->planners = std::move(per_robot);
    }
    return true;
  }
};

}  // namespace

std::string QuotedPath(const std::string& path) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << path;
  return e.c_str();
}

bool LoadSuiteString(std::string_view text, const std::string& source, const std::string& base_dir,
                     Suite* suite, std::string* error) {
  YAML::Node root;
  Reader r{source, base_dir, error};
  Suite s;
  if (!yaml::Parse(text, source, yaml::SuiteLimits(), &root, error) || !r.ParseSuite(root, &s)) {
    if (error) *error = yaml::Escape(*error);  // names echoed from the file stay on one line
    return false;
  }
  *suite = std::move(s);
  return true;
}

bool LoadSuiteFile(const std::string& path, Suite* suite, std::string* error) {
  std::string text;
  if (!yaml::ReadFile(path, yaml::SuiteLimits().max_bytes, "suite", &text, error)) return false;
  return LoadSuiteString(text, path, fs::path(path).parent_path().string(), suite, error);
}

}  // namespace depbench::suites
