#include "suites/perf.h"

#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <thread>

#include "planners/planner.h"
#include "planners/registry.h"
#include "report/shortest_path.h"
#include "sim/rng.h"
#include "sim/runner.h"
#include "sim/simulation.h"

namespace depbench::suites {

using planners::Pose2;
using planners::Vec2;
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string Trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

std::string ReadFile(const char* path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double Json(double v) { return std::isfinite(v) ? v : 0.0; }

}  // namespace

std::string CpuModelFromCpuinfo(std::string_view cpuinfo) {
  std::size_t pos = 0;
  while (pos < cpuinfo.size()) {
    std::size_t end = cpuinfo.find('\n', pos);
    if (end == std::string_view::npos) end = cpuinfo.size();
    const std::string_view line = cpuinfo.substr(pos, end - pos);
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string_view::npos) {
        std::string model = Trim(line.substr(colon + 1));
        if (!model.empty()) return model;
      }
    }
    pos = end + 1;
  }
  return "unknown";
}

MachineInfo ReadMachineInfo() {
  MachineInfo m;
  m.cpu_model = CpuModelFromCpuinfo(ReadFile("/proc/cpuinfo"));
  m.cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  utsname u{};
  if (uname(&u) == 0) m.kernel = std::string(u.sysname) + " " + u.release + " " + u.machine;
  std::istringstream load(ReadFile("/proc/loadavg"));
  load >> m.load_1min;
  return m;
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t n = values.size();
  std::sort(values.begin(), values.end());
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

BareWorkload WorkloadOf(const sim::Scenario& scenario, const sim::RunRecord& record) {
  BareWorkload w;
  w.steps = record.steps;
  const double revolutions = record.sim_time_s * scenario.lidar.rate_hz;
  // Rotating: beams at (i + 0.5) T / N, so floor(t N / T) of them by t (to the half beam).
  // Not rotating: whole revolutions only.
  w.rays = scenario.lidar.rotating
               ? static_cast<std::int64_t>(std::floor(revolutions * scenario.lidar.beams))
               : static_cast<std::int64_t>(std::floor(revolutions)) * scenario.lidar.beams;
  return w;
}

double TimeBareWork(const sim::Scenario& scenario, const sim::RunRecord& record,
                    const BareWorkload& load, std::optional<sim::LidarCaster> rays) {
  // The poses to follow, unwrapped and interpolated per step before the clock starts.
  const double dt = scenario.physics.dt;
  std::vector<sim::Pose2> targets(static_cast<std::size_t>(std::max<std::int64_t>(0, load.steps)));
  const auto& traj = record.trajectory;
  std::size_t seg = 0;
  // Logged headings are wrapped; the body needs them continuous.
  std::vector<double> thetas(traj.size());
  for (std::size_t i = 0; i < traj.size(); ++i) {
    if (i == 0) {
      thetas[i] = traj[i].truth.theta;
      continue;
    }
    double d = traj[i].truth.theta - traj[i - 1].truth.theta;
    while (d > std::numbers::pi) d -= 2.0 * std::numbers::pi;
    while (d < -std::numbers::pi) d += 2.0 * std::numbers::pi;
    thetas[i] = thetas[i - 1] + d;
  }
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const double t = static_cast<double>(k + 1) * dt;
    if (traj.size() < 2) {
      targets[k] = scenario.start;
      continue;
    }
    while (seg + 2 < traj.size() && traj[seg + 1].t < t) ++seg;
    const auto& a = traj[seg];
    const auto& b = traj[seg + 1];
    const double span = b.t - a.t;
    const double u = span > 0.0 ? std::clamp((t - a.t) / span, 0.0, 1.0) : 1.0;
    targets[k] = {a.truth.x + u * (b.truth.x - a.truth.x), a.truth.y + u * (b.truth.y - a.truth.y),
                  thetas[seg] + u * (thetas[seg + 1] - thetas[seg])};
  }

  const auto start = Clock::now();
  BareWorld world(scenario);
  double sink = 0.0;
  std::int64_t cast = 0;
  for (std::int64_t k = 0; k < load.steps; ++k) {
    world.SteerTo(targets[static_cast<std::size_t>(k)]);
    world.Step();
    // Rays due by the end of this step, spread evenly as the rotating head spreads them.
    if (!rays) continue;
    const std::int64_t due = load.rays * (k + 1) / load.steps;
    if (due > cast) {
      sink += world.CastRays(*rays, cast, due - cast);
      cast = due;
    }
  }
  const auto end = Clock::now();
  volatile double keep = sink;
  (void)keep;
  return Seconds(start, end);
}

sim::Scenario ScalingWorld(int obstacles, std::uint64_t seed) {
  sim::Scenario s;
  s.name = "scaling_" + std::to_string(obstacles);
  const double half = 0.5 * std::sqrt(4.0 * std::max(1, obstacles));
  sim::Wall room;
  room.points = {Vec2(-half, -half), Vec2(half, -half), Vec2(half, half), Vec2(-half, half),
                 Vec2(-half, -half)};
  s.world.obstacles.push_back(room);
  sim::Rng rng(sim::StreamSeed(seed, static_cast<std::uint64_t>(sim::Stream::kScenarioFamily)));
  for (int i = 0; i < obstacles; ++i) {
    const Vec2 c(rng.Uniform(-half + 0.5, half - 0.5), rng.Uniform(-half + 0.5, half - 0.5));
    const double size = rng.Uniform(0.3, 0.8);
    sim::Obstacle o;
    if (rng.Uniform() < 0.5) {
      o = sim::Circle{c, 0.5 * size};
    } else {
      const double other = rng.Uniform(0.3, 0.8);
      o = sim::Box{c, Vec2(size, other), rng.Uniform(0.0, std::numbers::pi)};
    }
    s.world.obstacles.push_back(std::move(o));
  }
  s.start = Pose2{0.0, 0.0, 0.0};
  s.goal = Pose2{half - 1.0, 0.0, 0.0};
  return s;
}

double ScanNanosPerBeam(const sim::Scenario& scenario, sim::LidarCaster caster, int beams,
                        int scans, int repetitions, std::uint64_t seed) {
  BareWorld world(scenario);
  const report::ObstacleDistance distance(scenario);
  const auto [lo, hi] = sim::WorldBounds(scenario);
  sim::Rng rng(seed);
  std::vector<Pose2> poses;
  while (static_cast<int>(poses.size()) < scans) {
    const Pose2 p{rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y()),
                  rng.Uniform(-std::numbers::pi, std::numbers::pi)};
    if (distance.ToPoint(p.position()) > 0.05) poses.push_back(p);
  }
  double sink = 0.0;
  std::vector<double> ns;
  for (int rep = -1; rep < repetitions; ++rep) {  // rep = -1: warm-up
    const auto a = Clock::now();
    for (const Pose2& p : poses) sink += world.CastScan(caster, p, beams);
    const auto b = Clock::now();
    if (rep >= 0) ns.push_back(Seconds(a, b) * 1e9 / (static_cast<double>(scans) * beams));
  }
  volatile double keep = sink;
  (void)keep;
  return Median(std::move(ns));
}

planners::Scan FirstScan(const sim::Scenario& scenario, std::uint64_t seed) {
  sim::Simulation sim(scenario, seed);
  while (!sim.scan_ready()) sim.Step();
  return sim.TakeScan();
}

bool PlannerMedianMicros(const sim::Scenario& scenario, const std::string& planner_name,
                         const planners::Scan& scan, int samples, int batch, double* median_us,
                         std::string* error) {
  const auto config = sim::ResolvePlannerConfig(scenario, planner_name, {}, error);
  if (!config) return false;
  std::unique_ptr<planners::Planner> planner = config->CreatePlanner();
  planner->Reset();
  const planners::Pose2 pose = scenario.start;
  const planners::Pose2 goal = scenario.goal;
  const planners::Twist2 still;
  const planners::DriveLimits limits{scenario.robot.wheel_max_speed, scenario.robot.wheel_max_accel,
                                     1.0 / scenario.controller.rate_hz};
  const planners::PlannerInput in{scan, pose, goal, scenario.robot.geometry, 0.0, still, limits};
  double sink = 0.0;
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(samples));
  for (int s = -1; s < samples; ++s) {  // s = -1: warm-up
    const auto a = Clock::now();
    for (int k = 0; k < batch; ++k) sink += planner->Plan(in).target.x();
    const auto b = Clock::now();
    if (s >= 0) us.push_back(Seconds(a, b) * 1e6 / batch);
  }
  volatile double keep = sink;
  (void)keep;
  *median_us = Median(std::move(us));
  return true;
}

double TimeParallelRuns(const sim::Scenario& scenario, const std::string& planner_name,
                        std::uint64_t seed, int jobs, int threads,
                        std::vector<std::uint64_t>* hashes) {
  std::vector<std::uint64_t> out(static_cast<std::size_t>(std::max(0, jobs)));
  const int t = std::max(1, std::min(threads, jobs));
  const auto start = Clock::now();
  // Job j on thread j mod t: a static split, since the jobs are alike.
  auto work = [&](int first) {
    for (int j = first; j < jobs; j += t) {
      const sim::RunRecord r = sim::RunEpisode(scenario, planner_name, {},
                                               seed + static_cast<std::uint64_t>(j));
      out[static_cast<std::size_t>(j)] = r.trajectory_hash;
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < t; ++i) pool.emplace_back(work, i);
  work(0);
  for (std::thread& th : pool) th.join();
  const double wall = Seconds(start, Clock::now());
  if (hashes) *hashes = std::move(out);
  return wall;
}

namespace {
double StatusMb(const char* key) {
  std::istringstream in(ReadFile("/proc/self/status"));
  std::string line;
  const std::string k(key);
  while (std::getline(in, line)) {
    if (line.rfind(k, 0) != 0) continue;
    std::istringstream fields(line.substr(k.size()));
    double kib = 0.0;
    return (fields >> kib) ? kib / 1024.0 : 0.0;
  }
  return 0.0;
}
}  // namespace

double CpuClockFloorMicros(int samples) {
  std::vector<double> empty(static_cast<std::size_t>(std::max(1, samples)));
  for (double& e : empty) {
    const double c0 = sim::ThreadCpuMicros();
    e = sim::ThreadCpuMicros() - c0;
  }
  return Median(empty);
}

double ReadVmHwmMb() { return StatusMb("VmHWM:"); }
double ReadVmRssMb() { return StatusMb("VmRSS:"); }

nlohmann::json ToJson(const BenchFigures& f) {
  nlohmann::json j;
  j["real_time_factor"] = Json(f.real_time_factor);
  j["overhead_ratio"] = Json(f.overhead_ratio);
  j["scan_ns_per_beam"] = {{"box2d", Json(f.scan_ns_per_beam_box2d)},
                           {"grid", Json(f.scan_ns_per_beam_grid)}};
  j["scan_ns_per_beam_320_obstacles"] = {{"box2d", Json(f.scan320_ns_per_beam_box2d)},
                                         {"grid", Json(f.scan320_ns_per_beam_grid)}};
  nlohmann::json planners = nlohmann::json::object();
  for (const auto& [name, us] : f.planner_median_us) planners[name] = Json(us);
  j["planner_median_us"] = std::move(planners);
  j["parallel_speedup"] = Json(f.parallel_speedup);
  j["cores"] = f.machine.cores;
  j["peak_rss_mb"] = Json(f.peak_rss_mb);
  j["machine"] = {{"cpu", f.machine.cpu_model},
                  {"cores", f.machine.cores},
                  {"kernel", f.machine.kernel},
                  {"load_1min", Json(f.machine.load_1min)}};
  j["detail"] = {{"quick", f.quick},
                 {"scenario", f.scenario},
                 {"planner", f.planner},
                 {"repetitions", f.repetitions},
                 {"sim_time_s", Json(f.sim_time_s)},
                 {"steps", f.steps},
                 {"rays", f.rays},
                 {"run_wall_s", Json(f.run_wall_s)},
                 {"caster", f.caster},
                 {"bare_wall_s", Json(f.bare_wall_s)},
                 {"bare_wall_note", "bare work = the run's physics steps alone (b2World::Step on "
                                    "the same world, body following the run); the ray casts "
                                    "left the reference once the grid caster beat Box2D's"},
                 {"bare_box2d_rays_wall_s", Json(f.bare_box2d_rays_wall_s)},
                 {"bare_grid_rays_wall_s", Json(f.bare_grid_rays_wall_s)},
                 {"overhead_ratio_box2d_rays", Json(f.overhead_ratio_box2d_rays)},
                 {"parallel_jobs", f.parallel_jobs},
                 {"serial_wall_s", Json(f.serial_wall_s)},
                 {"parallel_wall_s", Json(f.parallel_wall_s)},
                 {"baseline_rss_mb", Json(f.baseline_rss_mb)},
                 {"cpu_clock_floor_us", Json(f.cpu_clock_floor_us)},
                 {"cpu_clock_floor_note", "median empty interval of the thread CPU clock: part "
                                          "of every per-plan cpu_us of a run"},
                 {"peak_rss_note", "one run (RunEpisode, default options) in a fresh child "
                                   "process, PNG rendering off: VmHWM"},
                 {"trajectory_hash", f.trajectory_hash}};
  return j;
}

}  // namespace depbench::suites
