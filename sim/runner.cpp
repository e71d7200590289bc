#include "sim/runner.h"

#include <time.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "planners/pd_controller.h"
#include "planners/registry.h"
#include "sim/simulation.h"

namespace depbench::sim {
namespace {

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;
constexpr std::uint64_t kFnvPrime = 0x100000001b3ull;

void HashDouble(std::uint64_t& h, double v) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i) {
    h ^= (bits >> (8 * i)) & 0xffu;
    h *= kFnvPrime;
  }
}

double ThreadCpuMicros() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

// Steps per period, at least one: controller, logging and odometry run on the physics clock.
std::int64_t StepsPer(double rate_hz, double dt) {
  return std::max<std::int64_t>(1, std::llround(1.0 / (rate_hz * dt)));
}

planners::ParamMap MergedParams(const Scenario& scenario, const std::string& planner_name,
                                const planners::ParamMap& overrides) {
  planners::ParamMap params;
  if (auto it = scenario.planner_params.find(planner_name); it != scenario.planner_params.end()) {
    params = it->second;
  }
  for (const auto& [k, v] : overrides) params[k] = v;
  return params;
}

std::unique_ptr<planners::Planner> MakePlanner(const Scenario& scenario,
                                               const std::string& planner_name,
                                               const planners::ParamMap& overrides,
                                               std::string* error) {
  auto planner = planners::CreatePlanner(planner_name, error);
  if (!planner) return nullptr;
  std::string why;
  if (!planner->Configure(MergedParams(scenario, planner_name, overrides), &why)) {
    if (error) *error = "planner '" + planner_name + "': " + why;
    return nullptr;
  }
  return planner;
}

// Scales both wheels down together when one exceeds the motor limit, so the commanded
// curvature survives saturation (clamping each wheel alone would straighten turns).
planners::WheelSpeeds Saturate(planners::WheelSpeeds w, double max_speed) {
  const double m = std::max(std::fabs(w.left), std::fabs(w.right));
  if (m > max_speed && m > 0.0) {
    const double k = max_speed / m;
    w.left *= k;
    w.right *= k;
  }
  return w;
}

bool Finite(const planners::PlannerOutput& out) {
  return planners::IsFinite(out.target) && !std::isnan(out.speed_cap_mps) &&
         out.speed_cap_mps >= 0.0;
}

}  // namespace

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

bool CheckPlanner(const Scenario& scenario, const std::string& planner_name,
                  const planners::ParamMap& overrides, std::string* error) {
  return MakePlanner(scenario, planner_name, overrides, error) != nullptr;
}

RunRecord RunEpisode(const Scenario& scenario, const std::string& planner_name,
                     const planners::ParamMap& overrides, std::uint64_t seed,
                     const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunRecord rec;
  rec.scenario = scenario.name;
  rec.planner = planner_name;
  rec.seed = seed;
  rec.danger_distance_m = options.danger_distance;

  std::string error;
  std::unique_ptr<planners::Planner> planner = MakePlanner(scenario, planner_name, overrides, &error);
  if (!planner) {
    rec.outcome = Outcome::kError;
    rec.message = error;
    return rec;
  }
  rec.planner_params = planner->Parameters();
  planner->Reset();

  std::unique_ptr<Simulation> sim_owner;
  try {
    sim_owner = std::make_unique<Simulation>(scenario, seed);
  } catch (const std::exception& e) {
    rec.outcome = Outcome::kError;
    rec.message = std::string("cannot build the world: ") + e.what();
    return rec;
  }
  Simulation& sim = *sim_owner;
  planners::PdController pd(scenario.controller);
  const double dt = scenario.physics.dt;
  const std::int64_t control_steps = StepsPer(scenario.controller.rate_hz, dt);
  const double control_dt = static_cast<double>(control_steps) * dt;
  const std::int64_t log_steps = StepsPer(options.log_rate_hz, dt);
  const std::int64_t max_steps = std::llround(scenario.limits.time_limit / dt);
  const std::int64_t stuck_steps = std::llround(scenario.limits.stuck_time / dt);
  const planners::RobotGeometry& geometry = scenario.robot.geometry;
  // The controller converts m/s caps with the radius the robot believes in (odometry's).
  const double r_nominal = scenario.odometry.wheel_radius.value_or(geometry.wheel_radius);
  const Pose2 goal = scenario.goal;

  // Expected sizes, so the loop does not reallocate as it goes.
  rec.trajectory.reserve(static_cast<std::size_t>(max_steps / log_steps + 2));
  rec.cycles.reserve(static_cast<std::size_t>(scenario.limits.time_limit * scenario.lidar.rate_hz) + 2);

  bool have_plan = false;
  planners::PlannerOutput plan;
  bool orienting = false;
  planners::WheelSpeeds command;
  double clearance = sim.Clearance(options.clearance_search);
  double min_clearance = clearance;
  // Clearance changes by at most how far any body point moved since it was last measured
  // (|dp| + |dtheta| * reach), so a step whose lower bound stays above both min_clearance and
  // danger_distance cannot change either, and is not measured unless it is logged. The
  // results are the same as measuring every step; 1e-4 m covers Box2D's float pose and GJK.
  double body_reach = 0.0;
  for (const Vec2& p : BodyPolygon(scenario.robot)) body_reach = std::max(body_reach, p.norm());
  Pose2 clearance_pose = sim.true_pose();
  bool clearance_fresh = true;
  std::int64_t danger_steps = 0;
  // Stuck detection: the position at the start of the current window.
  Vec2 anchor = sim.true_pose().position();
  std::int64_t anchor_step = 0;
  std::uint64_t hash = kFnvOffset;

  auto finish = [&](Outcome outcome, std::string message) {
    rec.outcome = outcome;
    rec.message = std::move(message);
  };

  auto log_sample = [&]() {
    TrajectorySample s;
    s.t = sim.time();
    s.truth = sim.true_pose();
    s.odom = sim.odometry_pose();
    s.wheels = sim.wheels();
    s.target = have_plan ? plan.target : goal.position();
    s.v = sim.true_forward_speed();
    s.omega = sim.true_yaw_rate();
    s.clearance = clearance;
    HashDouble(hash, s.truth.x);
    HashDouble(hash, s.truth.y);
    HashDouble(hash, s.truth.theta);
    HashDouble(hash, s.odom.x);
    HashDouble(hash, s.odom.y);
    HashDouble(hash, s.odom.theta);
    rec.trajectory.push_back(s);
  };

  log_sample();
  for (std::int64_t step = 0;; ++step) {
    // 1. Plan on every completed revolution, with the odometry pose of now.
    if (sim.scan_ready()) {
      const planners::Scan& scan = sim.TakeScan();
      const Pose2 odom = sim.odometry_pose();
      const planners::PlannerInput input{scan, odom, goal, geometry, sim.time()};
      const auto w0 = std::chrono::steady_clock::now();
      const double c0 = ThreadCpuMicros();
      planners::PlannerOutput out = planner->Plan(input);
      const double c1 = ThreadCpuMicros();
      const auto w1 = std::chrono::steady_clock::now();
      PlanCycle cycle;
      cycle.t = sim.time();
      cycle.odom = odom;
      cycle.output = out;
      if (options.record_diagnostics) cycle.diagnostics = planner->diagnostics();
      cycle.wall_us = std::chrono::duration<double, std::micro>(w1 - w0).count();
      cycle.cpu_us = c1 - c0;
      rec.cycles.push_back(std::move(cycle));
      if (!Finite(out)) {
        finish(Outcome::kError, "planner returned a non-finite target or speed cap");
        break;
      }
      plan = out;
      have_plan = true;
    }

    // 2. Controller at its own rate.
    if (step % control_steps == 0) {
      const Pose2 odom = sim.odometry_pose();
      const double to_goal = (odom.position() - goal.position()).norm();
      if (!orienting && to_goal < scenario.controller.goal_tolerance) {
        if (!scenario.limits.orient_at_goal) {
          finish(Outcome::kSuccess, "goal position reached");
          break;
        }
        orienting = true;
      }
      if (orienting) {
        const double heading_error = planners::WrapAngle(goal.theta - odom.theta);
        if (std::fabs(heading_error) < scenario.controller.heading_tolerance &&
            std::fabs(sim.odometry_yaw_rate()) < 0.1) {
          finish(Outcome::kSuccess, "goal pose reached");
          break;
        }
        command = pd.Orient(odom, goal.theta, sim.odometry_yaw_rate());
      } else if (!have_plan) {
        command = {};  // no scan yet: wait in place
      } else {
        switch (plan.motion) {
          case planners::Motion::kTrack: {
            double v = scenario.controller.v_com;
            if (std::isfinite(plan.speed_cap_mps)) v = std::min(v, plan.speed_cap_mps / r_nominal);
            command = pd.Track(odom, plan.target, v, control_dt);
            break;
          }
          case planners::Motion::kRotateInPlace:
            command = pd.Rotate(odom, plan.target, control_dt);
            break;
          case planners::Motion::kStop:
            command = {};
            break;
        }
      }
      const planners::WheelSpeeds setpoints = Saturate(command, scenario.robot.wheel_max_speed);
      if (!std::isfinite(setpoints.left) || !std::isfinite(setpoints.right)) {
        finish(Outcome::kError, "controller produced a non-finite wheel set-point");
        break;
      }
      sim.SetWheelSetpoints(setpoints);
    }

    // 3. Physics.
    sim.Step();

    if (!sim.StateFinite()) {
      finish(Outcome::kError, "simulation state became non-finite");
      clearance_fresh = true;  // no query at a non-finite pose: keep the last measured value
      break;
    }
    const Pose2 pose_now = sim.true_pose();
    const bool logged = (step + 1) % log_steps == 0;
    const double moved = (pose_now.position() - clearance_pose.position()).norm() +
                         std::fabs(planners::WrapAngle(pose_now.theta - clearance_pose.theta)) * body_reach +
                         1e-4;
    clearance_fresh = logged || clearance - moved <= std::max(min_clearance, options.danger_distance);
    if (clearance_fresh) {
      // The same bound caps how far the broad phase has to look.
      clearance = sim.Clearance(options.clearance_search, clearance + moved);
      clearance_pose = pose_now;
      min_clearance = std::min(min_clearance, clearance);
      if (clearance <= options.danger_distance) ++danger_steps;
    }
    if (logged) log_sample();

    if (sim.contacts().count > 0 && scenario.limits.stop_on_collision) {
      finish(Outcome::kCollision, "robot touched an obstacle");
      break;
    }
    // Stuck: the position stayed within stuck_distance of the window's anchor for
    // stuck_time. Turning on the spot is no progress; the orientation phase is exempt.
    const Vec2 here = pose_now.position();
    if (orienting || (here - anchor).norm() > scenario.limits.stuck_distance) {
      anchor = here;
      anchor_step = step;
    } else if (step - anchor_step >= stuck_steps) {
      finish(Outcome::kStuck, "moved less than limits.stuck_distance in limits.stuck_time");
      break;
    }
    if (step + 1 >= max_steps) {
      finish(Outcome::kTimeout, "time limit reached");
      break;
    }
    if (options.wall_budget_s > 0.0 && (step & 1023) == 0) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      if (wall > options.wall_budget_s) {
        finish(Outcome::kError, "wall-clock budget exceeded");
        break;
      }
    }
  }
  if (rec.trajectory.empty() || rec.trajectory.back().t != sim.time()) {
    if (!clearance_fresh) clearance = sim.Clearance(options.clearance_search);
    log_sample();
  }

  rec.sim_time_s = sim.time();
  rec.steps = sim.steps();
  rec.contacts = sim.contacts();
  rec.min_clearance_m = min_clearance;
  rec.time_in_danger_s = static_cast<double>(danger_steps) * dt;
  const std::uint64_t state = sim.StateHash();
  for (int i = 0; i < 8; ++i) {
    hash ^= (state >> (8 * i)) & 0xffu;
    hash *= kFnvPrime;
  }
  rec.trajectory_hash = hash;
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return rec;
}

}  // namespace depbench::sim
