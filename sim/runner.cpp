#include "sim/runner.h"

#include <time.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "planners/controller.h"
#include "planners/guide/guide.h"
#include "planners/recovery/recovery.h"
#include "planners/registry.h"
#include "sim/internal/plan_clock.h"
#include "sim/simulation.h"

namespace depbench::sim {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;
constexpr std::uint64_t kFnvPrime = 0x100000001b3ull;

void HashBytes(std::uint64_t& h, std::uint64_t bits) {
  for (int i = 0; i < 8; ++i) {
    h ^= (bits >> (8 * i)) & 0xffu;
    h *= kFnvPrime;
  }
}

void HashDouble(std::uint64_t& h, double v) { HashBytes(h, std::bit_cast<std::uint64_t>(v)); }

// From the first call in the process, so that a double keeps sub-nanosecond steps.
double WallMicros() {
  static const Clock::time_point epoch = Clock::now();
  return std::chrono::duration<double, std::micro>(Clock::now() - epoch).count();
}

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Steps per period, at least one: controller, logging and odometry run on the physics clock.
std::int64_t StepsPer(double rate_hz, double dt) {
  return std::max<std::int64_t>(1, std::llround(1.0 / (rate_hz * dt)));
}

// What a run derives from its scenario once: periods in steps, limits, the wheel model.
struct EpisodeSetup {
  double dt = 0.0;
  std::int64_t control_steps = 1;
  double control_dt = 0.0;
  std::int64_t log_steps = 1;
  std::int64_t max_steps = 0;
  std::int64_t stuck_steps = 0;
  double body_reach = 0.0;  // farthest body point from the axle, m
  Pose2 goal;
  planners::DriveLimits limits;
  planners::WheelModel wheels;  // as the controller believes them (odometry's nominal values)

  EpisodeSetup(const Scenario& s, const RunOptions& o) {
    dt = s.physics.dt;
    control_steps = StepsPer(s.controller.rate_hz, dt);
    control_dt = static_cast<double>(control_steps) * dt;
    log_steps = StepsPer(o.log_rate_hz, dt);
    max_steps = std::llround(s.limits.time_limit / dt);
    stuck_steps = std::llround(s.limits.stuck_time / dt);
    for (const Vec2& p : BodyPolygon(s.robot)) body_reach = std::max(body_reach, p.norm());
    goal = s.goal;
    limits.wheel_max_speed = s.robot.wheel_max_speed;
    limits.wheel_max_accel = s.robot.wheel_max_accel;
    limits.control_period_s = control_dt;
    wheels.wheel_radius = s.odometry.wheel_radius.value_or(s.robot.geometry.wheel_radius);
    wheels.axle_track = s.odometry.axle_track.value_or(s.robot.geometry.axle_track);
    wheels.wheel_max_speed = s.robot.wheel_max_speed;
  }
};

// Everything that changes during a run, in one value.
struct EpisodeState {
  std::int64_t step = 0;
  bool done = false;
  int guide_replans = 0;  // the guide's replans seen by the last planning cycle
  // Plan and control.
  bool have_plan = false;
  planners::PlannerOutput plan;
  bool orienting = false;
  planners::Twist2 velocity;  // odometry's estimate, updated at the control rate
  Pose2 last_control_odom;
  // Clearance monitor. Clearance changes by at most how far any body point moved since it
  // was last measured (|dp| + |dtheta| * reach), so a step whose lower bound stays above both
  // min_clearance and danger_distance cannot change either, and is not measured unless it is
  // logged: the results equal measuring every step; 1e-4 m covers Box2D's float pose and GJK.
  double clearance = 0.0;
  double min_clearance = 0.0;
  Pose2 clearance_pose;
  bool clearance_fresh = true;
  std::int64_t danger_steps = 0;
  // Stuck monitor: the position at the start of the current window.
  Vec2 anchor = Vec2::Zero();
  std::int64_t anchor_step = 0;
  // Record.
  std::uint64_t hash = kFnvOffset;
  std::int64_t logged = 0;  // samples logged (and hashed) so far
  double last_logged_t = -1.0;
  Clock::time_point wall_start;
  Clock::time_point last_progress;
};

void Finish(EpisodeState& st, RunRecord& rec, Outcome outcome, std::string message) {
  st.done = true;
  rec.outcome = outcome;
  rec.message = std::move(message);
}

// ---- record ----------------------------------------------------------------------------

// Every sample is hashed; the record keeps every `stride`-th (thinning itself to every second
// one when full, so memory is bounded), and always the last one (`last`).
void Record(const Simulation& sim, const RunOptions& options, bool last, EpisodeState& st,
            RunRecord& rec) {
  TrajectorySample s;
  s.t = sim.time();
  s.truth = sim.true_pose();
  s.odom = sim.odometry_pose();
  s.wheels = sim.wheels();
  s.target = st.plan.target;
  s.v = sim.true_forward_speed();
  s.omega = sim.true_yaw_rate();
  s.clearance = st.clearance;
  for (const double v : {s.truth.x, s.truth.y, s.truth.theta, s.odom.x, s.odom.y, s.odom.theta}) {
    HashDouble(st.hash, v);
  }
  const int movers = sim.mover_count();
  for (int k = 0; k < movers; ++k) {
    HashDouble(st.hash, sim.mover_position(k).x());
    HashDouble(st.hash, sim.mover_position(k).y());
  }
  const std::int64_t index = st.logged++;
  st.last_logged_t = s.t;
  if (!last && index % rec.trajectory_stride != 0) return;
  if (!last && options.max_trajectory_samples > 1 &&
      static_cast<std::int64_t>(rec.trajectory.size()) >= options.max_trajectory_samples) {
    std::size_t w = 0;
    for (std::size_t r = 0; r < rec.trajectory.size(); r += 2) {
      for (int k = 0; k < movers; ++k) {
        rec.mover_track[w * movers + k] = rec.mover_track[r * movers + k];
      }
      rec.trajectory[w++] = rec.trajectory[r];
    }
    rec.trajectory.resize(w);
    rec.mover_track.resize(w * movers);
    rec.trajectory_stride *= 2;
    if (index % rec.trajectory_stride != 0) return;
  }
  rec.trajectory.push_back(s);
  for (int k = 0; k < movers; ++k) {
    rec.mover_track.push_back({sim.mover_position(k), sim.MoverDistance(k)});
  }
}

// "robot touched an obstacle", or which moving obstacle it was and who hit whom.
std::string CollisionMessage(const Simulation& sim, const Scenario& scenario) {
  const ContactStats& c = sim.contacts();
  if (c.movers.empty() || c.movers.front().time != c.first_time) return "robot touched an obstacle";
  const MoverContact& m = c.movers.front();
  char t[32];
  std::snprintf(t, sizeof t, "%.2f", m.time);
  return "collision with moving obstacle " + std::to_string(m.mover) + " (" +
         MoverLabel(scenario.world.movers[static_cast<std::size_t>(m.mover)],
                    static_cast<std::size_t>(m.mover)) +
         ") at " + t + " s: " + (m.robot_struck ? "the robot drove into it" : "it drove into the robot");
}

// ---- sense and plan ----------------------------------------------------------------------

// On every completed revolution: the planner sees the scan with the odometry pose of now, and
// as its goal the global guide's carrot (docs/guide.md; the real goal with guide.mode none).
// Then the recovery layer (docs/recovery.md) may take over from the planner for a while.
void SenseAndPlan(Simulation& sim, planners::Planner& planner, planners::guide::Guide& guide,
                  planners::recovery::Recovery& recovery, const EpisodeSetup& setup,
                  const Scenario& scenario, const RunOptions& options, EpisodeState& st,
                  RunRecord& rec) {
  if (!sim.scan_ready()) return;
  const planners::Scan& scan = sim.TakeScan();
  const Pose2 odom = sim.odometry_pose();
  const Pose2 goal = guide.Step(planners::PlannerInput{scan, odom, setup.goal,
                                                       scenario.robot.geometry, sim.time(),
                                                       st.velocity, setup.limits});
  const planners::PlannerInput input{scan,      odom,        goal,         scenario.robot.geometry,
                                     sim.time(), st.velocity, setup.limits};
  internal::CallTimes times;
  const planners::PlannerOutput planned =
      internal::TimeCall(ThreadCpuMicros, WallMicros, [&] { return planner.Plan(input); }, &times);
  const planners::PlannerOutput out =
      planners::IsFinite(planned) ? recovery.Step(input, planned) : planned;
  PlanCycle& cycle = rec.cycles.emplace_back();
  cycle.t = sim.time();
  cycle.odom = odom;
  cycle.output = out;
  cycle.recovering = recovery.phase() != planners::recovery::Recovery::Phase::kIdle;
  if (options.record_diagnostics &&
      static_cast<std::int64_t>(rec.cycles.size()) <= options.max_diagnostic_cycles) {
    cycle.diagnostics = planner.diagnostics();
    // The guide's path as it stands after a replan this cycle (odometry frame, as the
    // planner's layers), so the pictures show how it changed.
    if (guide.counts().replans != st.guide_replans && !guide.path().empty()) {
      planners::PolylineLayer& path =
          cycle.diagnostics.Polylines(kGuidePathLayer, planners::Role::kPath);
      path.BeginLine(0.0);
      for (const Vec2& p : guide.path()) path.AddPoint(p);
    }
  }
  st.guide_replans = guide.counts().replans;
  cycle.wall_us = times.wall_us;
  cycle.cpu_us = times.cpu_us;
  if (!planners::IsFinite(out)) {
    Finish(st, rec, Outcome::kError, "planner returned a non-finite target, speed cap or velocity");
    return;
  }
  st.plan = out;
  st.have_plan = true;
}

// ---- control -----------------------------------------------------------------------------

// At the controller's rate: goal reached? orient at the goal? else carry out the plan.
void Control(Simulation& sim, planners::MotionController& controller, const EpisodeSetup& setup,
             const Scenario& scenario, EpisodeState& st, RunRecord& rec) {
  if (st.step % setup.control_steps != 0) return;
  const Pose2 odom = sim.odometry_pose();
  if (st.step > 0) {
    const Vec2 d = odom.position() - st.last_control_odom.position();
    st.velocity.v = (d.x() * std::cos(odom.theta) + d.y() * std::sin(odom.theta)) / setup.control_dt;
    st.velocity.omega = planners::WrapAngle(odom.theta - st.last_control_odom.theta) / setup.control_dt;
  }
  st.last_control_odom = odom;
  const double to_goal = (odom.position() - setup.goal.position()).norm();
  if (!st.orienting && to_goal < scenario.controller.goal_tolerance) {
    if (!scenario.limits.orient_at_goal) {
      Finish(st, rec, Outcome::kSuccess, "goal position reached");
      return;
    }
    st.orienting = true;
  }
  planners::WheelSpeeds setpoints;
  if (st.orienting) {
    const double heading_error = planners::WrapAngle(setup.goal.theta - odom.theta);
    if (std::fabs(heading_error) < scenario.controller.heading_tolerance &&
        std::fabs(sim.odometry_yaw_rate()) < 0.1) {
      Finish(st, rec, Outcome::kSuccess, "goal pose reached");
      return;
    }
    setpoints = controller.Orient(odom, setup.goal.theta, sim.odometry_yaw_rate());
  } else if (st.have_plan) {
    setpoints = controller.Command(st.plan, odom, setup.control_dt);
  }  // else no scan yet: wait in place
  if (!std::isfinite(setpoints.left) || !std::isfinite(setpoints.right)) {
    Finish(st, rec, Outcome::kError, "controller produced a non-finite wheel set-point");
    return;
  }
  sim.SetWheelSetpoints(setpoints);
}

// ---- step --------------------------------------------------------------------------------

void Step(Simulation& sim, EpisodeState& st, RunRecord& rec) {
  sim.Step();
  if (!sim.StateFinite()) {
    Finish(st, rec, Outcome::kError, "simulation state became non-finite");
    st.clearance_fresh = true;  // no query at a non-finite pose: keep the last measured value
  }
}

// ---- monitors ----------------------------------------------------------------------------

void MonitorClearance(const Simulation& sim, const EpisodeSetup& setup, const RunOptions& options,
                      bool logged, EpisodeState& st) {
  const Pose2 pose = sim.true_pose();
  const double moved =
      (pose.position() - st.clearance_pose.position()).norm() +
      std::fabs(planners::WrapAngle(pose.theta - st.clearance_pose.theta)) * setup.body_reach + 1e-4;
  st.clearance_fresh =
      logged || st.clearance - moved <= std::max(st.min_clearance, options.danger_distance);
  if (!st.clearance_fresh) return;
  // The same bound caps how far the broad phase has to look.
  st.clearance = sim.Clearance(options.clearance_search, st.clearance + moved);
  st.clearance_pose = pose;
  st.min_clearance = std::min(st.min_clearance, st.clearance);
  if (st.clearance <= options.danger_distance) ++st.danger_steps;
}

// Stuck: the position stayed within stuck_distance of the window's anchor for stuck_time.
// Turning on the spot is no progress; the orientation phase at the goal is exempt.
void MonitorStuck(const Simulation& sim, const EpisodeSetup& setup, const Scenario& scenario,
                  EpisodeState& st, RunRecord& rec) {
  const Vec2 here = sim.true_pose().position();
  if (st.orienting || (here - st.anchor).norm() > scenario.limits.stuck_distance) {
    st.anchor = here;
    st.anchor_step = st.step;
  } else if (st.step - st.anchor_step >= setup.stuck_steps) {
    Finish(st, rec, Outcome::kStuck, "moved less than limits.stuck_distance in limits.stuck_time");
  }
}

// Wall clock: the budget, and the progress callback. Read every 1024 steps only.
void MonitorWall(const Simulation& sim, const RunOptions& options, EpisodeState& st,
                 RunRecord& rec) {
  if ((st.step & 1023) != 0 || (options.wall_budget_s <= 0.0 && !options.progress)) return;
  const auto now = Clock::now();
  if (options.wall_budget_s > 0.0 && Seconds(st.wall_start, now) > options.wall_budget_s) {
    Finish(st, rec, Outcome::kError, "wall-clock budget exceeded");
    return;
  }
  if (options.progress && Seconds(st.last_progress, now) >= options.progress_interval_s) {
    st.last_progress = now;
    options.progress(sim.time());
  }
}

void Monitors(const Simulation& sim, const EpisodeSetup& setup, const Scenario& scenario,
              const RunOptions& options, EpisodeState& st, RunRecord& rec) {
  const bool logged = (st.step + 1) % setup.log_steps == 0;
  MonitorClearance(sim, setup, options, logged, st);
  if (logged) Record(sim, options, /*last=*/false, st, rec);
  if (sim.contacts().count > 0 && scenario.limits.stop_on_collision) {
    Finish(st, rec, Outcome::kCollision, CollisionMessage(sim, scenario));
    return;
  }
  MonitorStuck(sim, setup, scenario, st, rec);
  if (st.done) return;
  if (st.step + 1 >= setup.max_steps) {
    Finish(st, rec, Outcome::kTimeout, "time limit reached");
    return;
  }
  MonitorWall(sim, options, st, rec);
}

void FinishRecord(const Simulation& sim, const EpisodeSetup& setup, const RunOptions& options,
                  EpisodeState& st, RunRecord& rec) {
  if (st.last_logged_t != sim.time()) {
    if (!st.clearance_fresh) st.clearance = sim.Clearance(options.clearance_search);
    Record(sim, options, /*last=*/true, st, rec);
  }
  rec.sim_time_s = sim.time();
  rec.steps = sim.steps();
  rec.contacts = sim.contacts();
  rec.mover_count = sim.mover_count();
  rec.min_clearance_m = st.min_clearance;
  rec.time_in_danger_s = static_cast<double>(st.danger_steps) * setup.dt;
  HashBytes(st.hash, sim.StateHash());
  rec.trajectory_hash = st.hash;
  rec.wall_s = Seconds(st.wall_start, Clock::now());
}

}  // namespace

double ThreadCpuMicros() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

const char* ToString(Outcome outcome) {
  switch (outcome) {
    case Outcome::kSuccess: return "success";
    case Outcome::kCollision: return "collision";
    case Outcome::kTimeout: return "timeout";
    case Outcome::kStuck: return "stuck";
    case Outcome::kError: return "error";
  }
  return "error";
}

std::unique_ptr<planners::PlannerConfig> ResolvePlannerConfig(const Scenario& scenario,
                                                              const std::string& planner_name,
                                                              const planners::ParamMap& overrides,
                                                              std::string* error) {
  std::unique_ptr<planners::PlannerConfig> config = planners::DefaultConfig(planner_name, error);
  if (!config) return nullptr;
  const std::string path = "planners." + planner_name;
  std::string why;
  if (auto it = scenario.planner_params.find(planner_name); it != scenario.planner_params.end()) {
    if (!planners::ApplyParams(*config, it->second, &why)) {
      if (error) *error = path + "." + why;
      return nullptr;
    }
  }
  if (!planners::ApplyParams(*config, overrides, &why) || !config->Validate(&why)) {
    if (error) *error = path + "." + why;
    return nullptr;
  }
  return config;
}

bool CheckPlanner(const Scenario& scenario, const std::string& planner_name,
                  const planners::ParamMap& overrides, std::string* error) {
  return ResolvePlannerConfig(scenario, planner_name, overrides, error) != nullptr;
}

RunRecord RunEpisode(const Scenario& scenario, const std::string& planner_name,
                     const planners::ParamMap& overrides, std::uint64_t seed,
                     const RunOptions& options) {
  EpisodeState st;
  st.wall_start = st.last_progress = Clock::now();
  RunRecord rec;
  rec.scenario = scenario.name;
  rec.planner = planner_name;
  rec.seed = seed;
  rec.danger_distance_m = options.danger_distance;
  rec.recovery_mode = scenario.recovery.mode;
  rec.guide_mode = scenario.guide.mode;

  std::string error;
  const auto config = ResolvePlannerConfig(scenario, planner_name, overrides, &error);
  if (!config) {
    Finish(st, rec, Outcome::kError, error);
    return rec;
  }
  rec.planner_params = planners::ReadParams(*config);
  const std::unique_ptr<planners::Planner> planner = config->CreatePlanner();
  planner->Reset();
  planners::recovery::Recovery recovery(scenario.recovery);
  planners::guide::Guide guide(scenario.guide);

  std::unique_ptr<Simulation> sim_owner;
  try {
    sim_owner = std::make_unique<Simulation>(scenario, seed);
  } catch (const std::exception& e) {
    Finish(st, rec, Outcome::kError, std::string("cannot build the world: ") + e.what());
    return rec;
  }
  Simulation& sim = *sim_owner;
  const EpisodeSetup setup(scenario, options);
  planners::MotionController controller(scenario.controller, setup.wheels);

  // Expected sizes, so the loop does not reallocate as it goes.
  rec.trajectory.reserve(static_cast<std::size_t>(
      std::min(setup.max_steps / setup.log_steps + 2, options.max_trajectory_samples + 1)));
  rec.mover_count = sim.mover_count();
  rec.mover_track.reserve(rec.trajectory.capacity() * static_cast<std::size_t>(rec.mover_count));
  rec.cycles.reserve(static_cast<std::size_t>(
      std::min(scenario.limits.time_limit * scenario.lidar.rate_hz + 2, 1e6)));

  st.plan.target = setup.goal.position();  // what the log shows before the first plan
  st.clearance = st.min_clearance = sim.Clearance(options.clearance_search);
  st.clearance_pose = sim.true_pose();
  st.last_control_odom = sim.odometry_pose();
  st.anchor = sim.true_pose().position();
  Record(sim, options, /*last=*/false, st, rec);
  for (st.step = 0; !st.done; ++st.step) {
    SenseAndPlan(sim, *planner, guide, recovery, setup, scenario, options, st, rec);
    if (st.done) break;
    Control(sim, controller, setup, scenario, st, rec);
    if (st.done) break;
    Step(sim, st, rec);
    if (st.done) break;
    Monitors(sim, setup, scenario, options, st, rec);
  }
  FinishRecord(sim, setup, options, st, rec);
  rec.recovery = recovery.counts();
  rec.guide = guide.counts();
  return rec;
}

}  // namespace depbench::sim
