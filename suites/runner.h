// Running a suite: every (planner label, scenario, trial) is one job; jobs run on a pool of
// threads and each writes DIR/runs/<label>/<scenario>/trial_<k>.json atomically. Results do
// not depend on the number of threads or the order: a run's seed, its scenario instance
// (family parameters, layout, jitter) and its noise all come from the suite seed, the
// scenario's name and the trial index alone.
//
// Nothing is built up front for every trial: the job list is computed (job k from k), and
// each job builds its own instance, so a suite of 100 000 trials starts at once and holds
// one instance per thread. CheckSuite() is what `suite` and `validate` both check before
// the first run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "suites/suite_file.h"
#include "sim/scenario.h"

namespace depbench::suites {

/// The seed of trial `trial` of scenario `scenario_name`:
/// Mix64(Mix64(suite_seed) ^ Fnv1a64(scenario_name) ^ Mix64(trial + 1)). The planner label is
/// left out on purpose: every planner meets the same instances and noise (paired trials).
std::uint64_t TrialSeed(std::uint64_t suite_seed, const std::string& scenario_name, int trial);

/// One scenario instance: a scenario of the suite in one trial, shared by every planner.
struct SuiteInstance {
  std::size_t scenario_index = 0;  // into Suite::scenarios
  int trial = 0;
  std::uint64_t seed = 0;
  sim::Scenario scenario;
};

/// Builds trial `trial` of scenario entry `scenario_index`: family parameters drawn, family
/// built, robot file `suite.robots[robot]` applied (robot >= 0; it replaces the scenario's
/// robot and sensor), settings applied, noise switched off where asked, jitter applied
/// (redrawn up to 100 times until Scenario::Validate passes). False with one line (the
/// entry's file:line:column, the trial, what failed); index, trial and seed are set either
/// way. The seed does not depend on the robot: every robot meets the same draws.
bool BuildInstance(const Suite& suite, std::size_t scenario_index, int trial,
                   SuiteInstance* instance, std::string* error, int robot = -1);

/// Trials of each scenario that CheckSuite builds (all of them when there are fewer), or
/// more when a `values` list is longer: every listed value is then built once.
inline constexpr int kCheckedTrials = 8;

/// How many trials of `entry` (0, 1, ...) CheckSuite builds: min(trials, max(kCheckedTrials,
/// the longest values list)), at most kMaxSweepValues, whatever the number of trials.
int CheckedTrials(const SuiteScenario& entry);

/// What `suite` checks before the first run and `validate` checks for a suite file: one
/// code path, so both accept exactly the same files. Per scenario entry: its first
/// kCheckedTrials trials (or one per value of its longest `values` list) are built, every
/// uniform family range is built at both ends, and every planner is configured against
/// trial 0. A later trial can still fail to build (a jitter or clutter layout that runs out
/// of draws, or an interior draw of a range whose ends are fine): its run is then written
/// with outcome "error" and the message, and the suite goes on. False with one line.
bool CheckSuite(const Suite& suite, std::string* error);

struct SuiteJob {
  std::size_t planner_index = 0;   // into Suite::planners
  std::size_t scenario_index = 0;  // into Suite::scenarios
  std::string label;
  std::string scenario;
  int trial = 0;
  /// DIR-relative: runs/<label>/<scenario>/trial_<k>.json
  std::string relative_path;
};

/// Every job of a suite in (label, scenario, trial) order, computed on demand: memory for
/// the planners and scenarios only, whatever the number of trials.
class JobList {
 public:
  explicit JobList(const Suite& suite);
  std::size_t size() const { return size_; }
  /// Job k in (label, scenario name, trial) order; k < size().
  SuiteJob operator[](std::size_t k) const;

 private:
  const Suite* suite_;
  std::vector<std::size_t> planners_;   // indices sorted by label
  std::vector<std::size_t> scenarios_;  // indices sorted by name
  std::vector<std::size_t> first_;      // jobs before each sorted scenario, within a label
  std::size_t per_label_ = 0;
  std::size_t size_ = 0;
};

struct SuiteProgress {
  long long done = 0;       // finished or skipped jobs
  long long total = 0;
  long long skipped = 0;    // already on disk (--resume)
  long long successes = 0;  // among done
  long long errors = 0;     // outcome "error" among done
  double elapsed_s = 0.0;
};

/// Which runs keep their full folder runs/<label>/<scenario>/trial_<k>/ (run.json with the
/// config, trajectory.csv, cycles.json, scenario.yaml). Every run always writes its small
/// record trial_<k>.json. docs/suites.md says why the default is kFailures.
enum class KeepRuns {
  kNone,      // no folders (and so no comparison pictures)
  kFirst,     // trial 0 of each label and scenario: the comparison pictures' source
  kFailures,  // trial 0, and the first kMaxFailureFolders runs that did not succeed
  kAll,       // every run
};

/// KeepRuns::kFailures keeps the folders of at most this many failures per label x scenario,
/// those of the lowest trial indices (so the choice does not depend on the thread count): 3 are
/// enough to see how a planner fails there, and a suite where most runs fail (a hard world, a
/// short time limit) still grows by a few KB per run, not by a folder per run.
inline constexpr int kMaxFailureFolders = 3;

/// "none", "first", "failures", "all"; false for anything else.
bool ParseKeepRuns(const std::string& text, KeepRuns* keep);

struct SuiteRunOptions {
  std::string out_dir;
  KeepRuns keep = KeepRuns::kFailures;
  int threads = 1;
  /// Skip jobs whose run file exists and parses.
  bool resume = false;
  /// Run only the jobs k of the JobList with k % shard_count == shard_index (`suite --shard`):
  /// shards of one suite are disjoint, together they are every job, and a job's seed does not
  /// depend on the shard. 0 <= shard_index < shard_count.
  int shard_index = 0;
  int shard_count = 1;
  /// Called after each job from the thread that finished it (serialised by the runner).
  std::function<void(const SuiteProgress&)> on_progress;
};

/// The run file of a job that did not run (its instance failed to build) or threw: outcome
/// "error" and the message, no metrics.
std::string ErrorRunJson(const SuitePlanner& planner, const std::string& scenario_name, int trial,
                         std::uint64_t seed, const std::string& message);

/// How many jobs of `jobs` shard `shard_index` of `shard_count` holds.
std::size_t ShardJobCount(std::size_t jobs, int shard_index, int shard_count);

/// Runs every job (of its shard, if any) not already on disk. Each writes trial_<k>.json: the run file of
/// report::RunToJson without "config", plus "label" and "trial". Trial 0 of each (label,
/// scenario) writes that config once, to runs/<label>/<scenario>/config.json (the scenario as
/// resolved for trial 0 and the planner's parameters; later trials differ from it only by
/// their seed's draws: family parameters, jitter). Runs chosen by options.keep also get a full
/// folder trial_<k>/ (trial 0's is the comparison pictures' source); config.json and the
/// folder are written before trial_<k>.json, whose presence means the run is complete. Stale
/// temporary files of a killed suite are removed first. Folders are created one level at a
/// time and never through a symbolic link. False only on an I/O failure.
bool RunSuite(const Suite& suite, const SuiteRunOptions& options, SuiteProgress* final_progress,
              std::string* error);

/// False with "DIR/x: is a symbolic link ..." when anything inside `dir` (not `dir` itself)
/// is a symbolic link: output folders are written only through real folders.
bool CheckNoSymlinks(const std::string& dir, std::string* error);

/// The resolved suite as canonical JSON: everything the runs depend on (seed, trials,
/// budget, variation, every scenario entry with a hash of its loaded file and its settings,
/// every planner with its parameters) and `binary`, the program's version and build.
/// `suite` stores it as DIR/fingerprint.json; --resume compares it.
std::string SuiteFingerprint(const Suite& suite, const std::string& binary);

/// True when two fingerprints differ, with the first difference in `difference`
/// ("scenarios[1].trials: 15 -> 30 (and 2 more differences)", paths from `stored` to `now`).
bool FingerprintDifference(const std::string& stored, const std::string& now,
                           std::string* difference);

/// The stored fingerprint of `dir` against `fingerprint`: false with one line saying what
/// changed ("scenarios[1].trials: 15 -> 30 (and 2 more differences)"), or that there is
/// none to compare with.
bool CheckFingerprint(const std::string& dir, const std::string& fingerprint, std::string* error);

/// DIR/fingerprint.json, written atomically.
bool WriteFingerprint(const std::string& dir, const std::string& fingerprint, std::string* error);

}  // namespace depbench::suites
