#include "report/run_json.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "report/atomic_file.h"
#include "report/json_text.h"
#include "report/scenario_json.h"
#include "sim/scenario_io.h"
#include "sim/strict_yaml.h"

namespace depbench::report {
namespace {

using nlohmann::json;

planners::Motion MotionFromName(const std::string& s) {
  for (const planners::Motion m : {planners::Motion::kTrack, planners::Motion::kRotateInPlace,
                                   planners::Motion::kStop, planners::Motion::kVelocity}) {
    if (s == planners::ToString(m)) return m;
  }
  return planners::Motion::kTrack;
}

json Point(const Vec2& p) { return json::array({p.x(), p.y()}); }
Vec2 PointFrom(const json& j) { return Vec2(j.at(0).get<double>(), j.at(1).get<double>()); }

// JSON has no infinity: an absent speed cap is written as null.
json Cap(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json PoseJson(const Pose2& p) { return json::array({p.x, p.y, p.theta}); }
Pose2 PoseFrom(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

json PointsJson(const std::vector<Vec2>& points) {
  json a = json::array();
  for (const Vec2& p : points) a.push_back(Point(p));
  return a;
}

std::vector<Vec2> PointsFrom(const json& j) {
  std::vector<Vec2> out;
  for (const json& p : j) out.push_back(PointFrom(p));
  return out;
}

// JSON has no infinity: non-finite values are written as null and read back as +infinity
// (a polar layer's "nothing seen that way").
json Values(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? json(x) : json(nullptr));
  return a;
}

std::vector<double> ValuesFrom(const json& j) {
  std::vector<double> out;
  out.reserve(j.size());
  for (const json& x : j) {
    out.push_back(x.is_null() ? std::numeric_limits<double>::infinity() : x.get<double>());
  }
  return out;
}

planners::Role RoleFrom(const json& j) {
  planners::Role role = planners::Role::kOther;
  planners::RoleFromString(j.get<std::string>(), &role);
  return role;
}

}  // namespace

json DiagnosticsToJson(const planners::Diagnostics& d) {
  json j;
  j["mode"] = d.mode;
  json points = json::array(), lines = json::array(), polar = json::array(),
       scalars = json::object();
  for (const planners::PointLayer& l : d.points) {
    if (l.points.empty()) continue;
    json o = {{"name", l.name}, {"role", planners::ToString(l.role)}, {"points", PointsJson(l.points)}};
    if (!l.columns.empty()) {
      o["columns"] = l.columns;
      o["values"] = Values(l.values);
    }
    points.push_back(std::move(o));
  }
  for (const planners::PolylineLayer& l : d.polylines) {
    if (l.points.empty()) continue;
    lines.push_back({{"name", l.name}, {"role", planners::ToString(l.role)},
                     {"points", PointsJson(l.points)}, {"ends", l.ends}, {"values", Values(l.values)}});
  }
  for (const planners::PolarLayer& l : d.polar) {
    if (l.values.empty()) continue;
    polar.push_back({{"name", l.name}, {"role", planners::ToString(l.role)}, {"unit", l.unit},
                     {"origin", PoseJson(l.origin)}, {"angle_min", l.angle_min},
                     {"angle_increment", l.angle_increment}, {"values", Values(l.values)}});
  }
  for (const auto& [name, value] : d.scalars) scalars[name] = value;
  j["points"] = std::move(points);
  j["polylines"] = std::move(lines);
  j["polar"] = std::move(polar);
  j["scalars"] = std::move(scalars);
  return j;
}

planners::Diagnostics DiagnosticsFromJson(const json& j) {
  planners::Diagnostics d;
  d.mode = j.value("mode", "");
  for (const json& o : j.value("points", json::array())) {
    planners::PointLayer& l = d.Points(o.at("name").get<std::string>(), RoleFrom(o.at("role")));
    l.points = PointsFrom(o.at("points"));
    l.columns = o.value("columns", std::vector<std::string>{});
    l.values = ValuesFrom(o.value("values", json::array()));
  }
  for (const json& o : j.value("polylines", json::array())) {
    planners::PolylineLayer& l = d.Polylines(o.at("name").get<std::string>(), RoleFrom(o.at("role")));
    l.points = PointsFrom(o.at("points"));
    l.ends = o.at("ends").get<std::vector<std::uint32_t>>();
    l.values = ValuesFrom(o.at("values"));
  }
  for (const json& o : j.value("polar", json::array())) {
    planners::PolarLayer& l = d.Polar(o.at("name").get<std::string>(), RoleFrom(o.at("role")),
                                      o.value("unit", ""));
    l.origin = PoseFrom(o.at("origin"));
    l.angle_min = o.at("angle_min").get<double>();
    l.angle_increment = o.at("angle_increment").get<double>();
    l.values = ValuesFrom(o.at("values"));
  }
  const json scalars = j.value("scalars", json::object());
  for (const auto& [name, value] : scalars.items()) d.SetScalar(name, value.get<double>());
  return d;
}

namespace {

}  // namespace

std::string HashHex(std::uint64_t hash) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, hash);
  return buf;
}

json RunToJson(const sim::Scenario& scenario, const sim::RunRecord& record,
               const RunMetrics& metrics, const CpuMetrics* cpu) {
  json j;
  j["scenario"] = record.scenario;
  j["planner"] = record.planner;
  j["seed"] = record.seed;
  j["outcome"] = sim::ToString(record.outcome);
  j["message"] = record.message;
  j["metrics"] = ToJson(metrics);
  j["difficulty"] = ToJson(metrics.difficulty);
  if (cpu) j["cpu"] = ToJson(*cpu);
  j["trajectory_hash"] = HashHex(record.trajectory_hash);
  {
    const planners::recovery::RecoveryCounts& r = record.recovery;
    j["recovery"] = {{"mode", planners::recovery::ToString(record.recovery_mode)},
                     {"triggers", r.triggers},       {"no_progress", r.no_progress},
                     {"blocked", r.blocked},         {"backups", r.backups},
                     {"turns", r.turns},             {"gave_up", r.gave_up},
                     {"backed_m", r.backed_m},       {"active_s", r.active_s}};
  }
  {
    const planners::guide::GuideCounts& g = record.guide;
    j["guide"] = {{"mode", planners::guide::ToString(record.guide_mode)},
                  {"replans", g.replans},
                  {"no_path", g.no_path},
                  {"carrot_cycles", g.carrot_cycles},
                  {"max_expanded", g.max_expanded}};
  }
  if (record.contacts.count > 0) {
    j["first_contact"] = {{"t", record.contacts.first_time}, {"point", Point(record.contacts.first_point)}};
  }
  if (!scenario.world.movers.empty()) {
    const std::vector<MoverApproach> approach = ClosestApproaches(record);
    json movers = json::array();
    for (std::size_t k = 0; k < scenario.world.movers.size(); ++k) {
      json contacts = json::array();
      for (const sim::MoverContact& c : record.contacts.movers) {
        if (c.mover != static_cast<int>(k)) continue;
        contacts.push_back({{"t", c.time}, {"point", Point(c.point)}, {"robot_speed_mps", c.robot_speed},
                            {"mover_speed_mps", c.mover_speed},
                            {"struck_by", c.robot_struck ? "robot" : "mover"}});
      }
      const bool seen = k < approach.size() && approach[k].t_s >= 0.0;
      movers.push_back({{"name", sim::MoverLabel(scenario.world.movers[k], k)},
                        {"min_distance_m", seen ? json(approach[k].distance_m) : json(nullptr)},
                        {"closest_t_s", seen ? json(approach[k].t_s) : json(nullptr)},
                        {"contacts", std::move(contacts)}});
    }
    j["movers"] = std::move(movers);
  }
  json config = ScenarioToJson(scenario);
  config["planner_params"] = ParamsToJson(record.planner_params);
  j["config"] = std::move(config);
  j["samples"] = record.trajectory.size();
  j["cycles"] = record.cycles.size();
  return j;
}

std::string TrajectoryCsv(const sim::RunRecord& record) {
  std::string out =
      "t,true_x,true_y,true_theta,odom_x,odom_y,odom_theta,left_setpoint,right_setpoint,"
      "left_speed,right_speed,target_x,target_y,v,omega,clearance\n";
  out.reserve(out.size() + record.trajectory.size() * 190);
  // std::to_chars with a precision writes what printf's %.6f and %.9g write (the C++
  // standard defines it so), without printf's format parsing and locale.
  char line[512];
  for (const sim::TrajectorySample& s : record.trajectory) {
    char* p = line;
    char* const end = line + sizeof line;
    p = std::to_chars(p, end, s.t, std::chars_format::fixed, 6).ptr;
    for (const double v : {s.truth.x, s.truth.y, s.truth.theta, s.odom.x, s.odom.y, s.odom.theta,
                           s.wheels.left_setpoint, s.wheels.right_setpoint, s.wheels.left_speed,
                           s.wheels.right_speed, s.target.x(), s.target.y(), s.v, s.omega,
                           s.clearance}) {
      *p++ = ',';
      p = std::to_chars(p, end, v, std::chars_format::general, 9).ptr;
    }
    *p++ = '\n';
    out.append(line, p);
  }
  return out;
}

std::string MoversCsv(const sim::RunRecord& record) {
  const int n = record.mover_count;
  std::string out = "t";
  for (int k = 0; k < n; ++k) {
    // Appends only: GCC 12 warns falsely (-Wrestrict) on a literal + string.
    const std::string m = std::to_string(k);
    out += ",m";
    out += m;
    out += "_x,m";
    out += m;
    out += "_y,m";
    out += m;
    out += "_distance";
  }
  out += "\n";
  if (record.mover_track.size() != record.trajectory.size() * static_cast<std::size_t>(n)) return out;
  char cell[64];
  for (std::size_t i = 0; i < record.trajectory.size(); ++i) {
    out.append(cell, std::to_chars(cell, cell + sizeof cell, record.trajectory[i].t,
                                   std::chars_format::fixed, 6).ptr);
    for (int k = 0; k < n; ++k) {
      const sim::MoverSample& m = record.mover_track[i * static_cast<std::size_t>(n) + k];
      for (const double v : {m.position.x(), m.position.y(), m.distance}) {
        out += ',';
        out.append(cell, std::to_chars(cell, cell + sizeof cell, v, std::chars_format::general, 9).ptr);
      }
    }
    out += '\n';
  }
  return out;
}

json CyclesToJson(const sim::RunRecord& record) {
  json cycles = json::array();
  for (const sim::PlanCycle& c : record.cycles) {
    json j;
    j["t"] = c.t;
    j["pose"] = json::array({c.odom.x, c.odom.y, c.odom.theta});
    j["target"] = Point(c.output.target);
    j["motion"] = planners::ToString(c.output.motion);
    j["speed_cap_mps"] = Cap(c.output.speed_cap_mps);
    j["target_is_goal"] = c.output.target_is_goal;
    if (c.output.no_admissible_motion) j["no_admissible_motion"] = true;
    if (c.recovering) j["recovering"] = true;
    if (c.output.motion == planners::Motion::kVelocity) {
      j["v_mps"] = c.output.v_mps;
      j["omega_radps"] = c.output.omega_radps;
    }
    j["diagnostics"] = DiagnosticsToJson(c.diagnostics);
    j["wall_us"] = c.wall_us;
    j["cpu_us"] = c.cpu_us;
    cycles.push_back(std::move(j));
  }
  return cycles;
}

bool WriteRunDirectory(const std::string& dir, const sim::Scenario& scenario,
                       const sim::RunRecord& record, const RunMetrics& metrics,
                       const CpuMetrics* cpu, const RunFiles& files, std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    if (error) *error = "cannot create " + dir + ": " + ec.message();
    return false;
  }
  const std::string base = (std::filesystem::path(dir) / "").string();
  if (files.scenario_yaml &&
      !WriteFileAtomic(base + "scenario.yaml", sim::WriteScenarioYaml(scenario), error)) {
    return false;
  }
  if (files.trajectory_csv && !WriteFileAtomic(base + "trajectory.csv", TrajectoryCsv(record), error)) {
    return false;
  }
  if (files.trajectory_csv && record.mover_count > 0 &&
      !WriteFileAtomic(base + "movers.csv", MoversCsv(record), error)) {
    return false;
  }
  if (files.cycles_json &&
      !WriteFileAtomic(base + "cycles.json", CyclesToJson(record).dump(1) + "\n", error)) {
    return false;
  }
  // run.json last: its presence means the run's files are complete (suites resume on it).
  json run = RunToJson(scenario, record, metrics, cpu);
  if (!files.label.empty()) run["label"] = files.label;
  if (!files.robot.empty()) run["robot"] = files.robot;
  return WriteFileAtomic(base + "run.json", run.dump(2) + "\n", error);
}

bool ReadRunDirectory(const std::string& run_json_path, sim::Scenario* scenario,
                      sim::RunRecord* record, std::string* error) {
  const std::filesystem::path dir = std::filesystem::path(run_json_path).parent_path();
  std::string text;
  // The strict reader: a missing or non-regular file is one "path:1:1: run: ..." line.
  constexpr std::size_t kMaxRunJsonBytes = 64u * 1024u * 1024u;
  if (!sim::yaml::ReadFile(run_json_path, kMaxRunJsonBytes, "run", &text, error)) return false;
  json run;
  if (!ParseJsonText(run_json_path, text, &run, error)) return false;
  if (!sim::LoadScenarioFile((dir / "scenario.yaml").string(), scenario, error)) return false;
  *record = sim::RunRecord{};
  try {
    record->scenario = run.at("scenario").get<std::string>();
    record->planner = run.at("planner").get<std::string>();
    record->seed = run.at("seed").get<std::uint64_t>();
    const std::string outcome = run.at("outcome").get<std::string>();
    for (sim::Outcome o : {sim::Outcome::kSuccess, sim::Outcome::kCollision, sim::Outcome::kTimeout,
                           sim::Outcome::kStuck, sim::Outcome::kError}) {
      if (outcome == sim::ToString(o)) record->outcome = o;
    }
    record->message = run.value("message", "");
    const json& m = run.at("metrics");
    record->sim_time_s = m.at("time_s").get<double>();
    record->contacts.count = m.at("collisions").get<int>();
    // null in a world without obstacles (no finite clearance).
    const json clearance = m.value("min_clearance_m", json(0.0));
    record->min_clearance_m =
        clearance.is_number() ? clearance.get<double>() : std::numeric_limits<double>::infinity();
    record->trajectory_hash = std::stoull(run.at("trajectory_hash").get<std::string>(), nullptr, 16);
    if (run.contains("first_contact")) {
      record->contacts.first_time = run.at("first_contact").at("t").get<double>();
      record->contacts.first_point = PointFrom(run.at("first_contact").at("point"));
    }
    const json movers = run.value("movers", json::array());
    record->mover_count = static_cast<int>(movers.size());
    for (std::size_t k = 0; k < movers.size(); ++k) {
      for (const json& c : movers[k].at("contacts")) {
        sim::MoverContact mc;
        mc.mover = static_cast<int>(k);
        mc.time = c.at("t").get<double>();
        mc.point = PointFrom(c.at("point"));
        mc.robot_speed = c.at("robot_speed_mps").get<double>();
        mc.mover_speed = c.at("mover_speed_mps").get<double>();
        mc.robot_struck = c.at("struck_by").get<std::string>() == "robot";
        record->contacts.movers.push_back(mc);
      }
    }
    std::sort(record->contacts.movers.begin(), record->contacts.movers.end(),
              [](const sim::MoverContact& a, const sim::MoverContact& b) {
                return a.time < b.time || (a.time == b.time && a.mover < b.mover);
              });
  } catch (const std::exception& e) {
    if (error) *error = run_json_path + ": missing or bad key: " + e.what();
    return false;
  }
  std::string csv;
  if (!ReadFile((dir / "trajectory.csv").string(), &csv, error)) return false;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    sim::TrajectorySample s;
    double v[16];
    if (std::sscanf(line.c_str(),
                    "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0],
                    &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &v[9], &v[10], &v[11],
                    &v[12], &v[13], &v[14], &v[15]) != 16) {
      if (error) *error = (dir / "trajectory.csv").string() + ": malformed line: " + line;
      return false;
    }
    s.t = v[0];
    s.truth = {v[1], v[2], v[3]};
    s.odom = {v[4], v[5], v[6]};
    s.wheels = {v[7], v[8], v[9], v[10]};
    s.target = Vec2(v[11], v[12]);
    s.v = v[13];
    s.omega = v[14];
    s.clearance = v[15];
    record->trajectory.push_back(s);
  }
  if (record->mover_count > 0) {
    const std::filesystem::path movers_path = dir / "movers.csv";
    if (!ReadFile(movers_path.string(), &csv, error)) return false;
    std::istringstream rows(csv);
    std::getline(rows, line);  // header
    const std::size_t n = static_cast<std::size_t>(record->mover_count);
    std::size_t row = 0;
    while (std::getline(rows, line)) {
      std::istringstream cells(line);
      std::string cell;
      std::vector<double> v;
      while (std::getline(cells, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
      if (v.size() != 1 + 3 * n || row >= record->trajectory.size()) {
        if (error) *error = movers_path.string() + ": malformed line: " + line;
        return false;
      }
      for (std::size_t k = 0; k < n; ++k) {
        record->mover_track.push_back({Vec2(v[1 + 3 * k], v[2 + 3 * k]), v[3 + 3 * k]});
      }
      ++row;
    }
    if (row != record->trajectory.size()) {
      if (error) *error = movers_path.string() + ": " + std::to_string(row) + " lines for " +
                          std::to_string(record->trajectory.size()) + " trajectory samples";
      return false;
    }
  }
  const std::filesystem::path cycles_path = dir / "cycles.json";
  if (std::filesystem::exists(cycles_path)) {
    if (!ReadFile(cycles_path.string(), &text, error)) return false;
    json cycles;
    if (!ParseJsonText(cycles_path.string(), text, &cycles, error)) return false;
    try {
      for (const json& j : cycles) {
        sim::PlanCycle c;
        c.t = j.at("t").get<double>();
        const json& pose = j.at("pose");
        c.odom = {pose.at(0).get<double>(), pose.at(1).get<double>(), pose.at(2).get<double>()};
        c.output.target = PointFrom(j.at("target"));
        c.output.motion = MotionFromName(j.value("motion", "track"));
        c.output.speed_cap_mps = j.at("speed_cap_mps").is_null()
                                     ? std::numeric_limits<double>::infinity()
                                     : j.at("speed_cap_mps").get<double>();
        c.output.target_is_goal = j.value("target_is_goal", false);
        c.output.no_admissible_motion = j.value("no_admissible_motion", false);
        c.recovering = j.value("recovering", false);
        c.output.v_mps = j.value("v_mps", 0.0);
        c.output.omega_radps = j.value("omega_radps", 0.0);
        c.diagnostics = DiagnosticsFromJson(j.at("diagnostics"));
        c.wall_us = j.value("wall_us", 0.0);
        c.cpu_us = j.value("cpu_us", 0.0);
        record->cycles.push_back(std::move(c));
      }
    } catch (const std::exception& e) {
      if (error) *error = cycles_path.string() + ": " + e.what();
      return false;
    }
  }
  return true;
}

}  // namespace depbench::report
