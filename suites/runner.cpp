#include "suites/runner.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <deque>
#include <filesystem>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "planners/error.h"
#include "report/atomic_file.h"
#include "report/metrics.h"
#include "report/run_json.h"
#include "report/shortest_path.h"
#include "suites/families.h"
#include "sim/rng.h"
#include "sim/runner.h"
#include "sim/scenario_io.h"
#include "sim/strict_yaml.h"

namespace depbench::suites {

using planners::Pose2;
using planners::Vec2;
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using planners::Fail;

std::uint64_t Fnv1a64(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::uint64_t StreamOf(std::uint64_t seed, sim::Stream stream) {
  return sim::StreamSeed(seed, static_cast<std::uint64_t>(stream));
}

// One value per parameter, in name order (std::map), from the family stream.
FamilyValues DrawParams(const SuiteScenario& entry, int trial, sim::Rng& rng,
                              const std::vector<FamilyParamInfo>& infos) {
  FamilyValues out;
  for (const auto& [name, choice] : entry.params) {
    bool integer = false;
    for (const FamilyParamInfo& i : infos) integer = integer || (i.name == name && i.integer);
    double v = choice.lo;
    switch (choice.kind) {
      case ParamChoice::Kind::kFixed:
        break;
      case ParamChoice::Kind::kUniform:
        if (integer) {
          // Whole numbers lo..hi, each equally likely.
          const double span = choice.hi - choice.lo + 1.0;
          v = choice.lo + std::min(std::floor(rng.Uniform() * span), span - 1.0);
        } else {
          v = rng.Uniform(choice.lo, choice.hi);
        }
        break;
      case ParamChoice::Kind::kValues:
        v = choice.values[static_cast<std::size_t>(trial) % choice.values.size()];
        break;
    }
    out[name] = v;
  }
  return out;
}

void ShiftObstacle(sim::Obstacle& o, const Vec2& d) {
  if (auto* w = std::get_if<sim::Wall>(&o)) {
    for (Vec2& p : w->points) p += d;
  } else if (auto* b = std::get_if<sim::Box>(&o)) {
    b->center += d;
  } else if (auto* c = std::get_if<sim::Circle>(&o)) {
    c->center += d;
  } else if (auto* p = std::get_if<sim::Polygon>(&o)) {
    for (Vec2& q : p->points) q += d;
  }
}

// Two draws per mover whatever its motion, so one mover's kind does not shift the next's.
void JitterMover(sim::MovingObstacle& m, const SuiteVariation& v, sim::Rng& rng) {
  const double phase = rng.Uniform(0.0, v.mover_phase);
  const double scale = 1.0 + rng.Uniform(-v.mover_speed, v.mover_speed);
  if (m.motion != sim::MoverMotion::kSocialForce) m.phase += phase;
  for (double& speed : m.speeds) speed *= scale;
  m.velocity *= scale;
}

// `params_at`: family parameters to use instead of the trial's draws (CheckSuite's range
// ends), with `what` saying so in messages; nullptr for the trial's own draws.
// The last few family worlds built, so that trials sharing a world (seeds_per_world > 1) build
// it once. A world is a pure function of (entry, world index), so sharing changes no byte.
class WorldMemo {
 public:
  bool Find(std::size_t index, int world, sim::Scenario* out) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const Entry& e : entries_) {
      if (e.index == index && e.world == world) {
        *out = e.scenario;
        return true;
      }
    }
    return false;
  }
  void Put(std::size_t index, int world, const sim::Scenario& scenario) {
    const std::lock_guard<std::mutex> lock(mutex_);
    entries_.push_back({index, world, scenario});
    if (entries_.size() > kCapacity) entries_.pop_front();
  }

 private:
  // Jobs run in trial order within a scenario, so a world's trials are built close together.
  static constexpr std::size_t kCapacity = 16;
  struct Entry {
    std::size_t index;
    int world;
    sim::Scenario scenario;
  };
  mutable std::mutex mutex_;
  std::deque<Entry> entries_;
};

bool Build(const Suite& suite, std::size_t index, int trial, const FamilyValues* params_at,
           const std::string& what, int robot, SuiteInstance* inst, std::string* error,
           WorldMemo* memo = nullptr) {
  const SuiteScenario& entry = suite.scenarios[index];
  const std::string where =
      entry.where + ": scenario '" + entry.name + "'" +
      (robot >= 0 ? " with robot '" + suite.robots[static_cast<std::size_t>(robot)].name + "'"
                  : std::string()) +
      " trial " + std::to_string(trial) + what + ": ";
  inst->scenario_index = index;
  inst->trial = trial;
  inst->seed = TrialSeed(suite.seed, entry.name, trial);
  sim::Scenario base;
  std::string why;
  if (!entry.family.empty()) {
    std::vector<FamilyParamInfo> infos;
    if (!FamilyParams(entry.family, &infos, &why)) return Fail(error, where + why);
    // Parameters first, then the layout seed from the same stream, so adding a parameter
    // range changes the layouts only of the entries that have it. Drawn for the trial's world:
    // with seeds_per_world 1 that is the trial itself (world seed = run seed).
    const int world = trial / std::max(1, entry.seeds_per_world);
    const bool shared = memo && !params_at && entry.seeds_per_world > 1;
    if (!shared || !memo->Find(index, world, &base)) {
      sim::Rng rng(StreamOf(TrialSeed(suite.seed, entry.name, world), sim::Stream::kScenarioFamily));
      FamilyValues params = DrawParams(entry, world, rng, infos);
      if (params_at) {
        for (const auto& [name, value] : *params_at) params[name] = value;
      }
      if (!BuildFamily(entry.family, params, rng.NextU64(), &base, &why)) {
        return Fail(error, where + why);
      }
      if (shared) memo->Put(index, world, base);
    }
  } else {
    base = entry.loaded;
  }
  base.name = entry.name;
  if (robot >= 0 &&
      !sim::ApplySetting(&base, "robot.file",
                         QuotedPath(suite.robots[static_cast<std::size_t>(robot)].file), &why)) {
    return Fail(error, where + why);
  }
  for (const auto& [key, value] : entry.settings) {
    if (!sim::ApplySetting(&base, key, value, &why)) return Fail(error, where + "set: " + why);
  }
  if (!suite.vary.sensor_noise) {
    base.lidar.noise_a = 0.0;
    base.lidar.noise_b = 0.0;
    base.lidar.dropout = 0.0;
  }
  if (!suite.vary.odometry_noise) base.odometry.tick_noise = 0.0;
  base.seed = inst->seed;
  if (!base.Validate(&why)) return Fail(error, where + why);

  const SuiteVariation& v = suite.vary;
  const bool jitter_start = v.start_x > 0.0 || v.start_y > 0.0 || v.start_theta > 0.0;
  const bool jitter_obstacles = v.obstacle_x > 0.0 || v.obstacle_y > 0.0;
  const bool jitter_movers =
      !base.world.movers.empty() && (v.mover_phase > 0.0 || v.mover_speed > 0.0);
  if (!jitter_start && !jitter_obstacles && !jitter_movers) {
    inst->scenario = std::move(base);
    return true;
  }
  sim::Rng start_rng(StreamOf(inst->seed, sim::Stream::kStartJitter));
  sim::Rng obstacle_rng(StreamOf(inst->seed, sim::Stream::kObstacleJitter));
  sim::Rng mover_rng(StreamOf(inst->seed, sim::Stream::kMoverJitter));
  // Redraw a jitter that puts the robot into an obstacle; 100 draws: at jitter amplitudes
  // small against the free space this never runs out, and when it does the amplitudes are
  // wrong for the scenario, which the message says.
  constexpr int kJitterAttempts = 100;
  for (int attempt = 0; attempt < kJitterAttempts; ++attempt) {
    sim::Scenario s = base;
    s.start.x += start_rng.Uniform(-v.start_x, v.start_x);
    s.start.y += start_rng.Uniform(-v.start_y, v.start_y);
    s.start.theta = planners::WrapAngle(s.start.theta + start_rng.Uniform(-v.start_theta, v.start_theta));
    for (sim::Obstacle& o : s.world.obstacles) {
      const double dx = obstacle_rng.Uniform(-v.obstacle_x, v.obstacle_x);
      const double dy = obstacle_rng.Uniform(-v.obstacle_y, v.obstacle_y);
      ShiftObstacle(o, Vec2(dx, dy));
    }
    if (jitter_movers) {
      for (sim::MovingObstacle& m : s.world.movers) JitterMover(m, v, mover_rng);
    }
    if (s.Validate(&why)) {
      inst->scenario = std::move(s);
      return true;
    }
  }
  return Fail(error, where + "no valid jitter in " + std::to_string(kJitterAttempts) +
                         " draws (last: " + why + "); lower the vary amplitudes");
}

bool RunFileComplete(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(path, ec))) return false;
  std::string text;
  if (!report::ReadFile(path, &text, nullptr)) return false;
  try {
    const json j = json::parse(text);
    return j.is_object() && j.contains("outcome") && j["outcome"].is_string();
  } catch (const json::exception&) {
    return false;
  }
}

bool IsSuccess(const std::string& path) {
  std::string text;
  if (!report::ReadFile(path, &text, nullptr)) return false;
  try {
    return json::parse(text).value("outcome", "") == "success";
  } catch (const json::exception&) {
    return false;
  }
}

// Scenario entries in name order: the order of the job list and of CheckSuite.
std::vector<std::size_t> ByName(const Suite& suite) {
  std::vector<std::size_t> order(suite.scenarios.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return suite.scenarios[a].name < suite.scenarios[b].name;
  });
  return order;
}

// Creates root/rel one folder at a time; refuses a component that is a symbolic link or
// not a folder, so nothing is ever written through a link inside the output folder.
bool EnsureRealFolder(const fs::path& root, const fs::path& rel, std::string* error) {
  fs::path cur = root;
  for (const fs::path& part : rel) {
    cur /= part;
    std::error_code ec;
    fs::file_status st = fs::symlink_status(cur, ec);
    if (!fs::exists(st)) {
      fs::create_directory(cur, ec);
      st = fs::symlink_status(cur, ec);
    }
    if (fs::is_symlink(st)) {
      return Fail(error, cur.string() + ": is a symbolic link (output folders are written only "
                                        "through real folders)");
    }
    if (!fs::is_directory(st)) {
      return Fail(error, "cannot create " + cur.string() + ": " +
                             (ec ? ec.message() : std::string("exists and is not a folder")));
    }
  }
  return true;
}

// "/suite/scenarios/0/trials" -> "scenarios[0].trials".
std::string ReadablePath(const std::string& pointer) {
  std::string out;
  std::size_t b = 1;
  bool first = true;
  while (b <= pointer.size()) {
    std::size_t e = pointer.find('/', b);
    if (e == std::string::npos) e = pointer.size();
    const std::string part = pointer.substr(b, e - b);
    if (!(first && part == "suite")) {
      const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
      out += index ? "[" + part + "]" : (out.empty() ? "" : ".") + part;
    }
    first = false;
    b = e + 1;
  }
  return out.empty() ? "suite" : out;
}

std::string Number(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// KeepRuns::kFailures: every failure wrote its folder (which fail is known only after the
// run); past the first kMaxFailureFolders trials that have one, in trial order, the folders go.
// Trial 0's folder is the pictures' source and stays.
void PruneFailureFolders(const Suite& suite, const fs::path& root) {
  for (const SuitePlanner& planner : suite.planners) {
    for (const SuiteScenario& entry : suite.scenarios) {
      if (!sim::yaml::SafeName(planner.label) || !sim::yaml::SafeName(entry.name)) continue;
      const fs::path group = root / "runs" / planner.label / entry.name;
      int kept = 0;
      for (int trial = 1; trial < entry.trials; ++trial) {
        const fs::path folder = group / ("trial_" + std::to_string(trial));
        std::error_code ec;
        if (!fs::is_directory(fs::symlink_status(folder, ec))) continue;
        if (++kept > kMaxFailureFolders) fs::remove_all(folder, ec);
      }
    }
  }
}

std::string Short(const json& j) {
  std::string s = j.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

}  // namespace

std::uint64_t TrialSeed(std::uint64_t suite_seed, const std::string& scenario_name, int trial) {
  return sim::Mix64(sim::Mix64(suite_seed) ^ Fnv1a64(scenario_name) ^
                    sim::Mix64(static_cast<std::uint64_t>(trial) + 1));
}

bool BuildInstance(const Suite& suite, std::size_t scenario_index, int trial,
                   SuiteInstance* instance, std::string* error, int robot) {
  return Build(suite, scenario_index, trial, nullptr, "", robot, instance, error);
}

int CheckedTrials(const SuiteScenario& entry) {
  std::size_t longest_values = 0;
  for (const auto& [name, choice] : entry.params) {
    longest_values = std::max(longest_values, choice.values.size());
  }
  return static_cast<int>(std::min<std::size_t>(
      static_cast<std::size_t>(std::max(0, entry.trials)),
      std::max<std::size_t>(kCheckedTrials, longest_values)));
}

namespace {

// CheckSuite for one scenario entry driven by one robot (-1: the scenario's own).
bool CheckEntry(const Suite& suite, std::size_t index, int robot, std::string* error) {
  const SuiteScenario& entry = suite.scenarios[index];
  const int checked = CheckedTrials(entry);
  for (int trial = 0; trial < checked; ++trial) {
    SuiteInstance inst;
    if (!BuildInstance(suite, index, trial, &inst, error, robot)) return false;
    if (trial == 0) {
      for (const SuitePlanner& p : suite.planners) {
        if (p.robot != robot) continue;
        std::string why;
        if (!sim::CheckPlanner(inst.scenario, p.planner, p.params, &why)) {
          return Fail(error, entry.where + ": scenario '" + entry.name + "', planner '" +
                                 p.label + "': " + why);
        }
      }
    }
  }
  // Both ends of every uniform range at once (the trial-0 draws for the rest): a range
  // whose end is invalid fails here, not hours into the suite.
  for (const bool high : {false, true}) {
    FamilyValues ends;
    std::string what;
    for (const auto& [name, choice] : entry.params) {
      if (choice.kind != ParamChoice::Kind::kUniform) continue;
      ends[name] = high ? choice.hi : choice.lo;
      what += (what.empty() ? "" : ", ") + name + " = " + Number(ends[name]);
    }
    if (ends.empty()) break;
    SuiteInstance inst;
    if (!Build(suite, index, 0, &ends, std::string(" with ") + what +
                   (high ? " (the high ends of their ranges)" : " (the low ends of their ranges)"),
               robot, &inst, error)) {
      return false;
    }
  }
  return true;
}

}  // namespace

bool CheckSuite(const Suite& suite, std::string* error) {
  for (std::size_t index : ByName(suite)) {
    if (suite.robots.empty()) {
      if (!CheckEntry(suite, index, -1, error)) return false;
    }
    // Each robot builds its own instances: its body must fit where the scenario puts it.
    for (std::size_t r = 0; r < suite.robots.size(); ++r) {
      if (!CheckEntry(suite, index, static_cast<int>(r), error)) return false;
    }
  }
  return true;
}

JobList::JobList(const Suite& suite) : suite_(&suite) {
  planners_.resize(suite.planners.size());
  for (std::size_t i = 0; i < planners_.size(); ++i) planners_[i] = i;
  std::sort(planners_.begin(), planners_.end(), [&](std::size_t a, std::size_t b) {
    return suite.planners[a].label < suite.planners[b].label;
  });
  scenarios_ = ByName(suite);
  for (std::size_t i : scenarios_) {
    first_.push_back(per_label_);
    per_label_ += static_cast<std::size_t>(suite.scenarios[i].trials);
  }
  size_ = per_label_ * planners_.size();
}

SuiteJob JobList::operator[](std::size_t k) const {
  SuiteJob j;
  j.planner_index = planners_[k / per_label_];
  const std::size_t r = k % per_label_;
  const std::size_t s = static_cast<std::size_t>(
      std::upper_bound(first_.begin(), first_.end(), r) - first_.begin() - 1);
  j.scenario_index = scenarios_[s];
  j.trial = static_cast<int>(r - first_[s]);
  j.label = suite_->planners[j.planner_index].label;
  j.scenario = suite_->scenarios[j.scenario_index].name;
  j.relative_path = (fs::path("runs") / j.label / j.scenario /
                     ("trial_" + std::to_string(j.trial) + ".json"))
                        .string();
  return j;
}

std::string ErrorRunJson(const SuitePlanner& planner, const std::string& scenario_name, int trial,
                         std::uint64_t seed, const std::string& message) {
  json j;
  j["scenario"] = scenario_name;
  j["planner"] = planner.planner;
  j["label"] = planner.label;
  j["trial"] = trial;
  j["seed"] = seed;
  j["outcome"] = "error";
  j["message"] = message;
  return j.dump(2) + "\n";
}

bool ParseKeepRuns(const std::string& text, KeepRuns* keep) {
  static const std::pair<const char*, KeepRuns> kNames[] = {
      {"none", KeepRuns::kNone}, {"first", KeepRuns::kFirst},
      {"failures", KeepRuns::kFailures}, {"all", KeepRuns::kAll}};
  for (const auto& [name, value] : kNames) {
    if (text == name) {
      *keep = value;
      return true;
    }
  }
  return false;
}

bool CheckNoSymlinks(const std::string& dir, std::string* error) {
  std::error_code ec;
  // The iterator does not follow links into folders, so a link is seen, never entered.
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_symlink(ec)) {
      return Fail(error, it->path().string() +
                             ": is a symbolic link (output folders are written only through real "
                             "folders; remove it, or use --force or another --out)");
    }
  }
  return true;
}

std::size_t ShardJobCount(std::size_t jobs, int shard_index, int shard_count) {
  const auto i = static_cast<std::size_t>(shard_index), n = static_cast<std::size_t>(shard_count);
  return i < jobs ? (jobs - i + n - 1) / n : 0;
}

bool RunSuite(const Suite& suite, const SuiteRunOptions& options, SuiteProgress* final_progress,
              std::string* error) {
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    return Fail(error, "shard " + std::to_string(options.shard_index) + " of " +
                           std::to_string(options.shard_count) + " does not exist");
  }
  const fs::path root(options.out_dir);
  std::error_code ec;
  fs::create_directories(root, ec);  // --out itself is the user's path, links and all
  if (!fs::is_directory(root, ec)) return Fail(error, "cannot create " + root.string());
  if (!EnsureRealFolder(root, "runs", error)) return false;
  // A killed suite may leave report::WriteFileAtomic's temporaries ("<file>.tmp.<pid>"); they were
  // never renamed, so nothing refers to them.
  for (auto it = fs::recursive_directory_iterator(root / "runs", ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_regular_file(ec) && it->path().filename().string().find(".tmp.") != std::string::npos) {
      fs::remove(it->path(), ec);
    }
  }

  const JobList jobs(suite);
  // The shard's jobs, every shard_count-th from shard_index: each shard gets a share of every
  // planner and scenario, so shards take about equally long.
  const std::size_t stride = static_cast<std::size_t>(options.shard_count);
  const std::size_t own = ShardJobCount(jobs.size(), options.shard_index, options.shard_count);
  SuiteProgress progress;
  progress.total = static_cast<long long>(own);
  const auto t0 = std::chrono::steady_clock::now();
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::string failure;
  const report::ShortestPathCache cache;
  const report::DifficultyCache difficulties(cache);
  WorldMemo worlds;
  if (options.on_progress) options.on_progress(progress);

  auto worker = [&]() {
    for (;;) {
      if (failed.load()) return;
      const std::size_t n_own = next.fetch_add(1);
      if (n_own >= own) return;
      const std::size_t k = static_cast<std::size_t>(options.shard_index) + n_own * stride;
      const SuiteJob job = jobs[k];
      const SuitePlanner& planner = suite.planners[job.planner_index];
      const fs::path path = root / job.relative_path;
      std::string text, why;
      std::string outcome = "error";
      bool skipped = false;
      bool io_ok = true;
      if (!sim::yaml::SafeName(job.label) || !sim::yaml::SafeName(job.scenario)) {
        io_ok = Fail(&why, "run path " + job.relative_path + " would leave " + root.string());
      } else if (options.resume && RunFileComplete(path.string())) {
        skipped = true;
        outcome = IsSuccess(path.string()) ? "success" : "";
      } else if (!EnsureRealFolder(root, fs::path(job.relative_path).parent_path(), &why)) {
        io_ok = false;
      } else {
        SuiteInstance inst;
        if (!Build(suite, job.scenario_index, job.trial, nullptr, "", planner.robot, &inst, &why,
                   &worlds)) {
          // Only draws past CheckSuite's can fail here: the run is an error, the suite goes on.
          text = ErrorRunJson(planner, job.scenario, job.trial, inst.seed, "instance: " + why);
        } else {
          try {
            const KeepRuns keep = options.keep;
            sim::RunOptions ro;
            ro.wall_budget_s = suite.wall_budget_s;
            // Diagnostics (the planner's layers in cycles.json) only where a kept folder
            // surely needs them: a failure is known only after its run, and recording every
            // run's layers for the few that fail would cost them all.
            ro.record_diagnostics =
                keep == KeepRuns::kAll || (keep != KeepRuns::kNone && job.trial == 0);
            if (planner.recovery) inst.scenario.recovery.mode = *planner.recovery;
            if (planner.guide) inst.scenario.guide.mode = *planner.guide;
            const sim::RunRecord rec =
                sim::RunEpisode(inst.scenario, planner.planner, planner.params, inst.seed, ro);
            const report::RunMetrics metrics = report::ComputeRunMetrics(inst.scenario, rec, &cache, &difficulties);
            const report::CpuMetrics cpu = report::ComputeCpuMetrics(inst.scenario, rec);
            outcome = sim::ToString(rec.outcome);
            json j = report::RunToJson(inst.scenario, rec, metrics, &cpu);
            const fs::path group = fs::path(job.relative_path).parent_path();
            if (job.trial == 0) {
              io_ok = report::WriteFileAtomic((root / group / "config.json").string(),
                                              j["config"].dump(1) + "\n", &why);
            }
            j.erase("config");
            const bool kept =
                keep == KeepRuns::kAll ||
                (keep != KeepRuns::kNone && job.trial == 0) ||
                (keep == KeepRuns::kFailures && rec.outcome != sim::Outcome::kSuccess);
            report::RunFiles files;
            files.label = planner.label;
            if (planner.robot >= 0) {
              files.robot = suite.robots[static_cast<std::size_t>(planner.robot)].name;
            }
            if (io_ok && kept) {
              const fs::path folder = group / ("trial_" + std::to_string(job.trial));
              io_ok = EnsureRealFolder(root, folder, &why) &&
                      report::WriteRunDirectory((root / folder).string(), inst.scenario, rec,
                                                metrics, &cpu, files, &why);
            }
            j["label"] = files.label;
            if (!files.robot.empty()) j["robot"] = files.robot;
            j["trial"] = job.trial;
            text = j.dump() + "\n";
          } catch (const std::exception& e) {
            text = ErrorRunJson(planner, job.scenario, job.trial, inst.seed,
                                std::string("run threw: ") + e.what());
            outcome = "error";
          }
        }
        if (io_ok) io_ok = report::WriteFileAtomic(path.string(), text, &why);
      }
      std::lock_guard<std::mutex> lock(mutex);
      if (!io_ok) {
        if (!failed.exchange(true)) failure = why;
        return;
      }
      ++progress.done;
      if (skipped) ++progress.skipped;
      if (outcome == "success") ++progress.successes;
      if (outcome == "error") ++progress.errors;
      progress.elapsed_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (options.on_progress) options.on_progress(progress);
    }
  };
  const int n = static_cast<int>(std::max<std::size_t>(
      1, std::min<std::size_t>(static_cast<std::size_t>(std::max(1, options.threads)), own)));
  std::vector<std::thread> threads;
  for (int i = 1; i < n; ++i) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (options.keep == KeepRuns::kFailures) PruneFailureFolders(suite, root);
  if (final_progress) *final_progress = progress;
  if (failed) return Fail(error, failure);
  return true;
}

std::string SuiteFingerprint(const Suite& suite, const std::string& binary) {
  json s;
  s["name"] = suite.name;
  s["seed"] = suite.seed;
  s["wall_budget_s"] = suite.wall_budget_s;
  const SuiteVariation& v = suite.vary;
  s["vary"] = {{"start", {{"x", v.start_x}, {"y", v.start_y}, {"theta", v.start_theta}}},
               {"obstacles", {{"x", v.obstacle_x}, {"y", v.obstacle_y}}},
               {"movers", {{"phase", v.mover_phase}, {"speed", v.mover_speed}}},
               {"sensor_noise", v.sensor_noise},
               {"odometry_noise", v.odometry_noise}};
  s["scenarios"] = json::array();
  for (const SuiteScenario& e : suite.scenarios) {
    json j;
    j["name"] = e.name;
    j["trials"] = e.trials;
    // Only when set, so fingerprints of suites without it stay as they were.
    if (e.seeds_per_world != 1) j["seeds_per_world"] = e.seeds_per_world;
    if (e.family.empty()) {
      // The file's name, not its path (which depends on the folder the suite is run from),
      // and its content as loaded, every key written out: an edited file is a new suite.
      j["file"] = fs::path(e.file).filename().string();
      char hash[17];
      std::snprintf(hash, sizeof hash, "%016llx",
                    static_cast<unsigned long long>(Fnv1a64(sim::WriteScenarioYaml(e.loaded))));
      j["scenario_hash"] = hash;
    } else {
      j["family"] = e.family;
      json params = json::object();
      for (const auto& [name, c] : e.params) {
        static const char* kKinds[] = {"fixed", "uniform", "values"};
        params[name] = {{"kind", kKinds[static_cast<int>(c.kind)]}, {"lo", c.lo}, {"hi", c.hi},
                        {"values", c.values}};
      }
      j["params"] = params;
    }
    j["set"] = json::array();
    for (const auto& [key, value] : e.settings) j["set"].push_back({key, value});
    s["scenarios"].push_back(j);
  }
  s["planners"] = json::array();
  for (const SuitePlanner& p : suite.planners) {
    json params = json::object();
    for (const auto& [key, value] : p.params) {
      std::visit([&params, &key = key](const auto& x) { params[key] = x; }, value);
    }
    json entry = {{"label", p.label}, {"planner", p.planner}, {"params", params}};
    if (p.recovery) entry["recovery"] = planners::recovery::ToString(*p.recovery);
    if (p.guide) entry["guide"] = planners::guide::ToString(*p.guide);
    if (p.robot >= 0) entry["robot"] = suite.robots[static_cast<std::size_t>(p.robot)].name;
    s["planners"].push_back(entry);
  }
  if (!suite.robots.empty()) {
    // Each robot by name and by the values its file resolves to: an edited file is a new suite.
    s["robots"] = json::array();
    for (const SuiteRobot& r : suite.robots) {
      sim::Scenario probe;
      std::string why;
      sim::ApplySetting(&probe, "robot.file", QuotedPath(r.file), &why);  // loaded once already
      char hash[17];
      std::snprintf(hash, sizeof hash, "%016llx",
                    static_cast<unsigned long long>(Fnv1a64(sim::WriteScenarioYaml(probe))));
      s["robots"].push_back({{"name", r.name}, {"file", fs::path(r.file).filename().string()},
                             {"robot_hash", hash}});
    }
  }
  return json{{"binary", binary}, {"suite", s}}.dump(2) + "\n";
}

bool FingerprintDifference(const std::string& stored_text, const std::string& now_text,
                           std::string* difference) {
  json stored, now;
  try {
    stored = json::parse(stored_text);
    now = json::parse(now_text);
  } catch (const json::exception& e) {
    if (difference) *difference = std::string("not a fingerprint (") + e.what() + ")";
    return true;
  }
  const json patch = json::diff(stored, now);
  if (patch.empty()) return false;
  const json& first = patch[0];
  const std::string where = ReadablePath(first["path"].get<std::string>());
  std::string change;
  const std::string op = first["op"].get<std::string>();
  const json::json_pointer ptr(first["path"].get<std::string>());
  if (op == "replace") {
    change = where + ": " + Short(stored.at(ptr)) + " -> " + Short(first["value"]);
  } else if (op == "add") {
    change = where + ": added " + Short(first["value"]);
  } else {
    change = where + ": removed (was " + Short(stored.at(ptr)) + ")";
  }
  if (patch.size() > 1) {
    change += " (and " + std::to_string(patch.size() - 1) + " more difference" +
              (patch.size() > 2 ? "s" : "") + ")";
  }
  if (difference) *difference = change;
  return true;
}

bool CheckFingerprint(const std::string& dir, const std::string& fingerprint, std::string* error) {
  const std::string path = (fs::path(dir) / "fingerprint.json").string();
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) {
    return Fail(error, dir + ": --resume: no fingerprint.json, so this folder's suite and binary "
                             "are unknown (it was not started by this version of `depbench "
                             "suite`); use --force to start again, or another --out");
  }
  std::string text;
  if (!sim::yaml::ReadFile(path, 16u * 1024u * 1024u, "fingerprint", &text, error)) return false;
  if (!json::accept(text)) {
    return Fail(error, path + ": not a fingerprint (not JSON); use --force to start again");
  }
  std::string change;
  if (!FingerprintDifference(text, fingerprint, &change)) return true;
  return Fail(error, dir + ": --resume with a different suite or binary than the one that "
                           "started the folder: " + change +
                           "; resume with the same ones, or use --force to start again");
}

bool WriteFingerprint(const std::string& dir, const std::string& fingerprint, std::string* error) {
  return report::WriteFileAtomic((fs::path(dir) / "fingerprint.json").string(), fingerprint, error);
}

}  // namespace depbench::suites
