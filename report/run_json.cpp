#include "report/run_json.h"

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "report/atomic_file.h"
#include "report/scenario_json.h"
#include "sim/scenario_io.h"

namespace depbench::report {
namespace {

using nlohmann::json;

const char* MotionName(planners::Motion m) {
  switch (m) {
    case planners::Motion::kTrack: return "track";
    case planners::Motion::kRotateInPlace: return "rotate";
    case planners::Motion::kStop: return "stop";
  }
  return "track";
}

planners::Motion MotionFromName(const std::string& s) {
  if (s == "rotate") return planners::Motion::kRotateInPlace;
  if (s == "stop") return planners::Motion::kStop;
  return planners::Motion::kTrack;
}

json Point(const Vec2& p) { return json::array({p.x(), p.y()}); }
Vec2 PointFrom(const json& j) { return Vec2(j.at(0).get<double>(), j.at(1).get<double>()); }

// JSON has no infinity: an absent speed cap is written as null.
json Cap(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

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
  if (cpu) j["cpu"] = ToJson(*cpu);
  j["trajectory_hash"] = HashHex(record.trajectory_hash);
  json config = ScenarioToJson(scenario);
  config["planner_params"] = record.planner_params;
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
  char line[512];
  for (const sim::TrajectorySample& s : record.trajectory) {
    std::snprintf(line, sizeof line,
                  "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                  s.t, s.truth.x, s.truth.y, s.truth.theta, s.odom.x, s.odom.y, s.odom.theta,
                  s.wheels.left_setpoint, s.wheels.right_setpoint, s.wheels.left_speed,
                  s.wheels.right_speed, s.target.x(), s.target.y(), s.v, s.omega, s.clearance);
    out += line;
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
    j["motion"] = MotionName(c.output.motion);
    j["speed_cap_mps"] = Cap(c.output.speed_cap_mps);
    j["target_is_goal"] = c.output.target_is_goal;
    const planners::PlanDiagnostics& d = c.diagnostics;
    j["mode"] = d.mode;
    j["goal_visible"] = d.goal_visible;
    j["chosen_direction"] = d.chosen_direction;
    json left = json::array(), right = json::array(), cands = json::array();
    for (const Vec2& p : d.evasion_left) left.push_back(Point(p));
    for (const Vec2& p : d.evasion_right) right.push_back(Point(p));
    for (const planners::Candidate& k : d.candidates) {
      cands.push_back({{"point", Point(k.point)}, {"j_dist", k.j_dist}, {"j_angle", k.j_angle},
                       {"cost", k.cost}, {"is_goal", k.is_goal}, {"j_visit", k.j_visit}});
    }
    j["evasion_left"] = std::move(left);
    j["evasion_right"] = std::move(right);
    j["candidates"] = std::move(cands);
    if (!d.valleys.empty() || !d.valleys_clipped.empty()) {
      j["valleys"] = d.valleys;
      j["valleys_clipped"] = d.valleys_clipped;
    }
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
  if (files.cycles_json &&
      !WriteFileAtomic(base + "cycles.json", CyclesToJson(record).dump(1) + "\n", error)) {
    return false;
  }
  // run.json last: its presence means the run's files are complete (suites resume on it).
  return WriteFileAtomic(base + "run.json", RunToJson(scenario, record, metrics, cpu).dump(2) + "\n",
                         error);
}

bool ReadRunDirectory(const std::string& run_json_path, sim::Scenario* scenario,
                      sim::RunRecord* record, std::string* error) {
  const std::filesystem::path dir = std::filesystem::path(run_json_path).parent_path();
  std::string text;
  if (!ReadFile(run_json_path, &text, error)) return false;
  json run;
  try {
    run = json::parse(text);
  } catch (const std::exception& e) {
    if (error) *error = run_json_path + ": not valid JSON: " + e.what();
    return false;
  }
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
    record->min_clearance_m = m.value("min_clearance_m", 0.0);
    record->trajectory_hash = std::stoull(run.at("trajectory_hash").get<std::string>(), nullptr, 16);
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
  const std::filesystem::path cycles_path = dir / "cycles.json";
  if (std::filesystem::exists(cycles_path)) {
    if (!ReadFile(cycles_path.string(), &text, error)) return false;
    try {
      for (const json& j : json::parse(text)) {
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
        c.diagnostics.goal_visible = j.value("goal_visible", false);
        c.diagnostics.chosen_direction = j.value("chosen_direction", 0.0);
        for (const json& p : j.at("evasion_left")) c.diagnostics.evasion_left.push_back(PointFrom(p));
        for (const json& p : j.at("evasion_right")) c.diagnostics.evasion_right.push_back(PointFrom(p));
        for (const json& k : j.at("candidates")) {
          c.diagnostics.candidates.push_back({PointFrom(k.at("point")), k.at("j_dist").get<double>(),
                                              k.at("j_angle").get<double>(), k.at("cost").get<double>(),
                                              k.at("is_goal").get<bool>(),
                                              k.value("j_visit", 0.0)});
        }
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
