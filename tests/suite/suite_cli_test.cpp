// End-to-end: the real depbench binary runs small suites (short time limits, few trials).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/suite/small_suite_cli.h"
#include "report/atomic_file.h"
#include "suites/gate.h"
#include "suites/suite_file.h"
#include "report/suite_summary.h"

namespace depbench::suites {
using namespace ::depbench::report;
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class SuiteCli : public test::SmallSuiteCli {
 protected:
  SuiteCli() : SmallSuiteCli("depbench_suite_cli") {}

  json Summary(const std::string& out) {
    std::string text;
    EXPECT_TRUE(ReadFile((dir_ / out / "summary.json").string(), &text, nullptr));
    return json::parse(text);
  }
  // trajectory_hash of every run file, keyed by its path under runs/.
  std::map<std::string, std::string> Hashes(const std::string& out) {
    std::map<std::string, std::string> h;
    for (const auto& e : fs::recursive_directory_iterator(dir_ / out / "runs")) {
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file() || name.rfind("trial_", 0) != 0) continue;
      std::string text;
      ReadFile(e.path().string(), &text, nullptr);
      const json j = json::parse(text);  // throws (fails the test) on a half-written file
      h[fs::relative(e.path(), dir_ / out).string()] = j.value("trajectory_hash", "none");
    }
    return h;
  }
};

TEST_F(SuiteCli, ThreadCountDoesNotChangeResults) {
  ASSERT_EQ(Cli("suite " + suite_ + " -j 1 --no-png --out " + (dir_ / "j1").string()), 0) << Stderr();
  ASSERT_EQ(Cli("suite " + suite_ + " -j 2 --no-png --out " + (dir_ / "j2").string()), 0) << Stderr();
  const json a = Summary("j1"), b = Summary("j2");
  EXPECT_EQ(a["runs"], 16);
  EXPECT_EQ(a["groups"].size(), 4u);
  EXPECT_EQ(WithoutTiming(a).dump(), WithoutTiming(b).dump());
  EXPECT_EQ(Hashes("j1"), Hashes("j2"));
  // The timing figures are there, only kept apart.
  EXPECT_TRUE(a["groups"][0]["cpu"].contains("planner_us_median"));
  for (const char* f : {"summary.md", "summary.csv", "report.html"}) {
    EXPECT_TRUE(fs::is_regular_file(dir_ / "j1" / f)) << f;
  }
}

TEST_F(SuiteCli, NonEmptyOutputNeedsResumeOrForce) {
  const std::string out = (dir_ / "o").string();
  fs::create_directories(out);
  std::ofstream(out + "/keep.txt") << "x";
  EXPECT_EQ(Cli("suite " + suite_ + " --no-png --out " + out), 2);
  EXPECT_NE(Stderr().find("folder is not empty"), std::string::npos) << Stderr();
  // A bad suite file is exit 2 with file:line:column.
  std::ofstream(dir_ / "bad.yaml") << "scenarios: [{family: u_shape}]\nplanners: [dpe]\n";
  EXPECT_EQ(Cli("suite " + (dir_ / "bad.yaml").string() + " --out " + (dir_ / "b").string()), 2);
  EXPECT_NE(Stderr().find("bad.yaml:2:12: planners[0].planner:"), std::string::npos) << Stderr();
}

TEST_F(SuiteCli, KilledSuiteResumesToTheSameSummary) {
  ASSERT_EQ(Cli("suite " + suite_ + " -j 1 --no-png --out " + (dir_ / "whole").string()), 0)
      << Stderr();

  const fs::path out = dir_ / "killed";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string o = out.string();
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    ::execl(DEPBENCH_CLI, DEPBENCH_CLI, "suite", suite_.c_str(), "-j", "2", "--no-png", "--out",
            o.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it once at least 4 of the 16 run files exist.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  auto written = [&]() {
    int n = 0;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(out / "runs", ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name.rfind("trial_", 0) == 0 && it->path().extension() == ".json") ++n;
    }
    return n;
  };
  while (written() < 4 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the suite finished before it could be killed";
  const int before = written();
  EXPECT_GE(before, 4);
  EXPECT_LT(before, 16);
  EXPECT_FALSE(fs::exists(out / "summary.json"));

  // Without --resume the folder is refused; with it the suite completes.
  EXPECT_EQ(Cli("suite " + suite_ + " -j 2 --no-png --out " + out.string()), 2);
  ASSERT_EQ(Cli("suite " + suite_ + " -j 2 --no-png --resume --out " + out.string()), 0) << Stderr();
  EXPECT_EQ(WithoutTiming(Summary("whole")).dump(), WithoutTiming(Summary("killed")).dump());
  EXPECT_EQ(Hashes("whole"), Hashes("killed"));
  // No temporary or half-written file is left anywhere.
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

// The committed baseline against summaries made from it: every group at its lowest passing
// count passes (exit 0); one success fewer in one group, or a group left out, fails (exit 1).
TEST_F(SuiteCli, CommittedBaselineGatesAsDocumented) {
  const std::string baseline_path = std::string(DEPBENCH_SOURCE_DIR) + "/scenarios/baselines/ci.yaml";
  Baseline baseline;
  std::string error;
  ASSERT_TRUE(LoadBaselineFile(baseline_path, &baseline, &error)) << error;
  ASSERT_FALSE(baseline.entries.empty());
  constexpr int kTrials = 15;  // scenarios/suites/ci.yaml
  json summary = {{"suite", "ci"}, {"groups", json::array()}};
  int lowered = -1;
  for (const BaselineEntry& e : baseline.entries) {
    const int s = MinPassingSuccesses(kTrials, e.min_success_rate);
    if (lowered < 0 && s > 0) lowered = static_cast<int>(summary["groups"].size());
    summary["groups"].push_back({{"planner", e.planner}, {"scenario", e.scenario}, {"n", kTrials},
                                 {"successes", s},
                                 {"time_s", {{"median", e.max_median_time_s.value_or(1.0)}}}});
  }
  ASSERT_GE(lowered, 0) << "the baseline should have a group with a non-zero minimum";
  auto check = [&](const json& j) {
    std::ofstream(dir_ / "summary.json") << j.dump();
    return Cli("check " + (dir_ / "summary.json").string() + " --baseline " + baseline_path +
               " --junit " + (dir_ / "junit.xml").string() + " --force");
  };
  EXPECT_EQ(check(summary), 0) << Stderr();
  json low = summary;
  low["groups"][lowered]["successes"] = low["groups"][lowered]["successes"].get<int>() - 1;
  EXPECT_EQ(check(low), 1);
  std::string out;
  ReadFile((dir_ / "stdout.txt").string(), &out, nullptr);
  EXPECT_NE(out.find("REGRESSED"), std::string::npos) << out;
  if (std::system("command -v xmllint > /dev/null 2>&1") == 0) {
    EXPECT_EQ(std::system(("xmllint --noout " + (dir_ / "junit.xml").string()).c_str()), 0);
  }
  std::string xml;
  ReadFile((dir_ / "junit.xml").string(), &xml, nullptr);
  EXPECT_NE(xml.find("failures=\"1\""), std::string::npos) << xml;
  json missing = summary;
  missing["groups"].erase(missing["groups"].begin());
  EXPECT_EQ(check(missing), 1);
  // Bad input is exit 2: a summary that is not JSON, a baseline that is not valid.
  std::ofstream(dir_ / "summary.json") << "{";
  EXPECT_EQ(Cli("check " + (dir_ / "summary.json").string() + " --baseline " + baseline_path), 2);
  std::ofstream(dir_ / "b.yaml") << "groups:\n  - {planner: dep, scenario: u, min_success: 1}\n";
  std::ofstream(dir_ / "summary.json") << summary.dump();
  EXPECT_EQ(Cli("check " + (dir_ / "summary.json").string() + " --baseline " +
                (dir_ / "b.yaml").string()), 2);
  EXPECT_NE(Stderr().find("b.yaml:2:33: groups[0].min_success: unknown key"), std::string::npos)
      << Stderr();
}

// Issue 12: --resume reran nothing after the suite changed and reported the old groups (or
// mixed two parameter sets in one group); a folder link inside the output folder was
// written through.
TEST_F(SuiteCli, ResumeRefusesAnotherSuiteAndLinksInsideTheFolder) {
  const std::string out = (dir_ / "r").string();
  const std::string tiny = (dir_ / "tiny.yaml").string();
  const std::string text = "name: tiny\nseed: 3\ntrials: 2\n"
                           "scenarios: [{family: u_shape, params: {time_limit: 2}}]\n"
                           "planners: [direct]\n";
  std::ofstream(tiny) << text;
  ASSERT_EQ(Cli("suite " + tiny + " --no-png --out " + out), 0) << Stderr();
  ASSERT_TRUE(fs::is_regular_file(fs::path(out) / "fingerprint.json"));
  // The same suite resumes (nothing left to run).
  EXPECT_EQ(Cli("suite " + tiny + " --no-png --resume --out " + out), 0) << Stderr();
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    std::ofstream(tiny) << t;
  };
  for (const auto& [from, to, change] :
       {std::tuple<std::string, std::string, std::string>{"trials: 2", "trials: 3",
                                                          "scenarios[0].trials: 2 -> 3"},
        {"seed: 3", "seed: 4", "seed: 3 -> 4"},
        {"[direct]", "[{planner: dep, params: {w_angle: 0}}]", "planners[0]"}}) {
    with(from, to);
    EXPECT_EQ(Cli("suite " + tiny + " --no-png --resume --out " + out), 2) << to;
    const std::string err = Stderr();
    EXPECT_NE(err.find("--resume with a different suite or binary than the one that started the "
                       "folder: " + change), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  EXPECT_FALSE(fs::exists(fs::path(out) / "runs" / "direct" / "u_shape" / "trial_2.json"));
  // A link inside the folder: refused before anything is written, the target untouched.
  std::ofstream(tiny) << text;
  const fs::path outside = dir_ / "outside";
  fs::create_directories(outside);
  fs::remove_all(fs::path(out) / "runs" / "direct");
  fs::create_directory_symlink(outside, fs::path(out) / "runs" / "direct");
  EXPECT_EQ(Cli("suite " + tiny + " --no-png --resume --out " + out), 2);
  EXPECT_NE(Stderr().find("runs/direct: is a symbolic link"), std::string::npos) << Stderr();
  EXPECT_TRUE(fs::is_empty(outside));
  // --force removes the link (not what it points to) and starts again.
  EXPECT_EQ(Cli("suite " + tiny + " --no-png --force --out " + out), 0) << Stderr();
  EXPECT_TRUE(fs::is_empty(outside));
  EXPECT_FALSE(fs::is_symlink(fs::path(out) / "runs" / "direct"));
  // A folder from before fingerprints (or any other) cannot be resumed.
  fs::remove(fs::path(out) / "fingerprint.json");
  EXPECT_EQ(Cli("suite " + tiny + " --no-png --resume --out " + out), 2);
  EXPECT_NE(Stderr().find("--resume: no fingerprint.json"), std::string::npos) << Stderr();
}

// Issue 12: `validate` called suites valid that `suite` refused, read a file whole before
// its size check, and hung on a FIFO; `check` read /dev/zero without end.
TEST_F(SuiteCli, ValidateAcceptsExactlyWhatSuiteAccepts) {
  const std::string bad = (dir_ / "bad_set.yaml").string();
  std::ofstream(bad) << "scenarios: [{family: u_shape, set: {lidar.beams: 0}}]\nplanners: [dep]\n";
  EXPECT_EQ(Cli("validate " + bad), 2);
  const std::string from_validate = Stderr();
  EXPECT_EQ(Cli("suite " + bad + " --out " + (dir_ / "never").string()), 2);
  const std::string from_suite = Stderr();
  EXPECT_NE(from_validate.find("lidar.beams: must be an integer in [1, 10000], got 0"),
            std::string::npos) << from_validate;
  EXPECT_EQ("depbench: " + from_validate, from_suite);
  EXPECT_FALSE(fs::exists(dir_ / "never"));
  EXPECT_EQ(Cli("validate " + suite_), 0) << Stderr();
}

TEST_F(SuiteCli, OnlyRegularFilesOfBoundedSizeAreRead) {
  // timeout(1) turns a hang into a failure (exit 124) instead of a stuck test.
  const std::string baseline = std::string(DEPBENCH_SOURCE_DIR) + "/scenarios/baselines/ci.yaml";
  EXPECT_EQ(Cli("check /dev/zero --baseline " + baseline), 2);
  EXPECT_NE(Stderr().find("/dev/zero:1:1: summary: is not a regular file"), std::string::npos)
      << Stderr();
  const fs::path fifo = dir_ / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(Cli("validate " + fifo.string()), 2);
  EXPECT_NE(Stderr().find("fifo.yaml:1:1: file: is not a regular file"), std::string::npos) << Stderr();
  EXPECT_EQ(Cli("check " + fifo.string() + " --baseline " + baseline), 2);
  std::ofstream(dir_ / "summary.json") << "{\"groups\": []}";
  EXPECT_EQ(Cli("check " + (dir_ / "summary.json").string() + " --baseline " + fifo.string()), 2);
  EXPECT_NE(Stderr().find("fifo.yaml:1:1: baseline: is not a regular file"), std::string::npos)
      << Stderr();
  // A sparse 8 GiB file is refused by its size before a byte is parsed.
  const fs::path big = dir_ / "big.yaml";
  std::ofstream(big) << "name: big\n";
  fs::resize_file(big, std::uintmax_t{8} << 30);
  EXPECT_EQ(Cli("validate " + big.string()), 2);
  EXPECT_NE(Stderr().find("big.yaml:1:1: file: file is 8589934592 bytes (allowed: at most "
                          "16777216 bytes, 16 MiB)"), std::string::npos) << Stderr();
  EXPECT_EQ(Cli("suite " + big.string()), 2);
  EXPECT_NE(Stderr().find("suite: file is 8589934592 bytes"), std::string::npos) << Stderr();
}

TEST_F(SuiteCli, CheckRefusesCountsBeyondIntRepeatedGroupsAndOverwrites) {
  const std::string baseline = (dir_ / "b.yaml").string();
  std::ofstream(baseline) << "groups:\n  - {planner: dep, scenario: u, min_success_rate: 0.5}\n";
  const std::string summary = (dir_ / "summary.json").string();
  auto write = [&](const json& groups) { std::ofstream(summary) << json{{"groups", groups}}.dump(); };
  // 2^32 + 15 runs with 15 successes read as 15/15 once cast to int, and passed.
  write(json::array({{{"planner", "dep"}, {"scenario", "u"}, {"n", 4294967311ll}, {"successes", 15}}}));
  EXPECT_EQ(Cli("check " + summary + " --baseline " + baseline), 2);
  EXPECT_NE(Stderr().find("groups[0].n: expected a whole number in [0, 2147483647], got 4294967311"),
            std::string::npos) << Stderr();
  const json fail = {{"planner", "dep"}, {"scenario", "u"}, {"n", 10}, {"successes", 0}};
  const json pass = {{"planner", "dep"}, {"scenario", "u"}, {"n", 10}, {"successes", 10}};
  write(json::array({fail, pass}));
  EXPECT_EQ(Cli("check " + summary + " --baseline " + baseline), 2);
  EXPECT_NE(Stderr().find("listed twice"), std::string::npos) << Stderr();
  // --junit never overwrites without --force.
  write(json::array({pass}));
  const std::string junit = (dir_ / "junit.xml").string();
  std::ofstream(junit) << "keep";
  EXPECT_EQ(Cli("check " + summary + " --baseline " + baseline + " --junit " + junit), 2);
  EXPECT_NE(Stderr().find("junit.xml: exists; pass --force"), std::string::npos) << Stderr();
  std::string kept;
  ReadFile(junit, &kept, nullptr);
  EXPECT_EQ(kept, "keep");
  EXPECT_EQ(Cli("check " + summary + " --baseline " + baseline + " --junit " + junit + " --force"), 0);
  ReadFile(junit, &kept, nullptr);
  EXPECT_NE(kept.find("<testsuites"), std::string::npos);
}

// The bundled suites load (the paper's scenario files may still be missing in a checkout
// that predates them; then that suite is skipped, not failed).
// Every file under `root`, by its relative path, with its bytes.
std::map<std::string, std::string> Files(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    std::string bytes;
    ReadFile(e.path().string(), &bytes, nullptr);
    out[fs::relative(e.path(), root).string()] = bytes;
  }
  return out;
}

TEST_F(SuiteCli, PicturesAreTheSameBytesAtAnyThreadCountAndProgressIsPlainLines) {
  ASSERT_EQ(Cli("suite " + suite_ + " -j 1 --out " + (dir_ / "j1").string()), 0) << Stderr();
  const std::string log = Stderr();
  ASSERT_EQ(Cli("suite " + suite_ + " -j 2 --out " + (dir_ / "j2").string()), 0) << Stderr();
  const auto a = Files(dir_ / "j1" / "pictures"), b = Files(dir_ / "j2" / "pictures");
  // Two comparisons and the success-against-difficulty figure, drawn on 1 and on 2 threads.
  EXPECT_EQ(a.size(), 3u);
  EXPECT_TRUE(a.count("success_vs_difficulty.png"));
  EXPECT_EQ(a, b);
  // stderr is a file here: whole lines, no carriage return, the first and the final one of
  // each phase (the suite takes well under the 10 s between plain lines).
  EXPECT_EQ(log.find('\r'), std::string::npos);
  EXPECT_NE(log.find("suite: runs 0/16 (0 %), 0.0/s, 00:00 elapsed, ETA --:--, 0 success, 0 error\n"),
            std::string::npos) << log;
  EXPECT_NE(log.find("suite: runs 16/16 (100 %), "), std::string::npos) << log;
  EXPECT_NE(log.find("suite: pictures 3/3 (100 %), "), std::string::npos) << log;
}

// With a robot file, a kept run.json names the label and the robot, as its record does.
TEST_F(SuiteCli, AKeptRunNamesItsLabelAndRobot) {
  const std::string suite = (dir_ / "robot.yaml").string();
  std::ofstream(suite) << "name: robot\ntrials: 1\nscenarios:\n"
                          "  - family: clutter\n    params: {count: 3, time_limit: 5}\n"
                          "planners: [dep]\nrobots:\n"
                          "  - {file: " + std::string(DEPBENCH_SOURCE_DIR) +
                              "/robots/turtlebot3_burger.yaml, name: tb3}\n";
  ASSERT_EQ(Cli("suite " + suite + " --no-png --keep all --out " + (dir_ / "r").string()), 0) << Stderr();
  std::vector<fs::path> runs;
  for (const auto& e : fs::recursive_directory_iterator(dir_ / "r" / "runs")) {
    if (e.path().filename() == "run.json") runs.push_back(e.path());
  }
  ASSERT_EQ(runs.size(), 1u);
  std::string text, record;
  ASSERT_TRUE(ReadFile(runs[0].string(), &text, nullptr));
  ASSERT_TRUE(ReadFile(runs[0].parent_path().string() + ".json", &record, nullptr));
  const json run = json::parse(text), flat = json::parse(record);
  EXPECT_EQ(run.at("robot"), "tb3");
  EXPECT_EQ(run.at("label"), flat.at("label"));
  EXPECT_EQ(flat.at("robot"), "tb3");
}

TEST_F(SuiteCli, KeepChoosesWhichRunsKeepTheirFolders) {
  // Folders trial_<k>/ under runs/, and the outcome of each run by its trial_<k>.json.
  auto folders = [&](const std::string& out) {
    std::set<std::string> f;
    for (const auto& e : fs::recursive_directory_iterator(dir_ / out / "runs")) {
      if (e.is_directory() && e.path().filename().string().rfind("trial_", 0) == 0) {
        f.insert(fs::relative(e.path(), dir_ / out).string());
      }
    }
    return f;
  };
  ASSERT_EQ(Cli("suite " + suite_ + " --no-png --keep all --out " + (dir_ / "all").string()), 0) << Stderr();
  ASSERT_EQ(Cli("suite " + suite_ + " --no-png --keep none --out " + (dir_ / "none").string()), 0) << Stderr();
  ASSERT_EQ(Cli("suite " + suite_ + " --no-png --out " + (dir_ / "default").string()), 0) << Stderr();
  EXPECT_EQ(folders("all").size(), 16u);
  EXPECT_TRUE(folders("none").empty());
  // The default (failures): trial 0 of the 4 groups, and exactly the runs that did not succeed.
  std::set<std::string> expected;
  for (const auto& [path, hash] : Hashes("all")) {
    if (fs::path(path).extension() != ".json" || fs::path(path).filename() == "run.json") continue;
    std::string text;
    ASSERT_TRUE(ReadFile((dir_ / "default" / path).string(), &text, nullptr)) << path;
    const json j = json::parse(text);
    EXPECT_FALSE(j.contains("config")) << path;  // stored once per group instead
    const fs::path folder = fs::path(path).parent_path() / fs::path(path).stem();
    const bool failed = j.at("outcome") != "success";
    if (j.at("trial") == 0 || failed) expected.insert(folder.string());
  }
  EXPECT_EQ(folders("default"), expected);
  EXPECT_GE(expected.size(), 4u);
  // A kept folder's run.json names its label (vph_fast runs the planner vph); no robot file here.
  for (const char* g : {"dep/clutter", "vph_fast/l_corridor"}) {
    std::string text;
    ASSERT_TRUE(ReadFile((dir_ / "all" / "runs" / g / "trial_1" / "run.json").string(), &text,
                         nullptr)) << g;
    const json run = json::parse(text);
    EXPECT_EQ(run.at("label"), fs::path(g).parent_path().string()) << g;
    EXPECT_FALSE(run.contains("robot")) << g;
  }
  // Each group's config, once: the four groups.
  for (const char* g : {"dep/clutter", "dep/l_corridor", "vph_fast/clutter", "vph_fast/l_corridor"}) {
    std::string text;
    ASSERT_TRUE(ReadFile((dir_ / "none" / "runs" / g / "config.json").string(), &text, nullptr)) << g;
    EXPECT_TRUE(json::parse(text).contains("lidar")) << g;
  }
  // records.jsonl: one flat object per run, in the summary's order, no config.
  std::ifstream records(dir_ / "none" / "records.jsonl");
  std::string line;
  std::vector<json> rows;
  while (std::getline(records, line)) rows.push_back(json::parse(line));
  ASSERT_EQ(rows.size(), 16u);
  EXPECT_EQ(rows[0].at("label"), "dep");
  EXPECT_EQ(rows[0].at("scenario"), "clutter");
  EXPECT_EQ(rows[0].at("trial"), 0);
  EXPECT_EQ(rows[15].at("label"), "vph_fast");
  EXPECT_EQ(rows[15].at("trial"), 3);
  EXPECT_TRUE(rows[0].at("metrics.time_s").is_number());
  EXPECT_FALSE(rows[0].contains("config"));
  EXPECT_FALSE(rows[0].contains("metrics"));
  // The summary does not depend on what was kept.
  EXPECT_EQ(WithoutTiming(Summary("all")).dump(), WithoutTiming(Summary("none")).dump());
  // A suite whose every run fails (2 s is too short for any world) keeps trial 0 and the first
  // kMaxFailureFolders = 3 failures, trials 1 to 3, of its 6 trials; not trials 4 and 5.
  std::ofstream(dir_ / "failing.yaml") << "name: failing\nseed: 3\ntrials: 6\nscenarios:\n"
                                          "  - family: clutter\n    params: {time_limit: 2}\n"
                                          "planners: [dep]\n";
  ASSERT_EQ(Cli("suite " + (dir_ / "failing.yaml").string() + " -j 2 --no-png --out " +
                (dir_ / "failing").string()), 0) << Stderr();
  EXPECT_EQ(folders("failing"),
            (std::set<std::string>{"runs/dep/clutter/trial_0", "runs/dep/clutter/trial_1",
                                   "runs/dep/clutter/trial_2", "runs/dep/clutter/trial_3"}));
  EXPECT_EQ(Cli("suite " + suite_ + " --keep some --out " + (dir_ / "bad").string()), 2);
  EXPECT_NE(Stderr().find("--keep: 'some' is not one of none, first, failures, all"), std::string::npos)
      << Stderr();
}

// The printed table keeps its columns when a label is longer than the usual column (the
// robots suite's "dep.turtlebot3_burger"): every line is as long as the header.
TEST_F(SuiteCli, TheTableAlignsLongLabels) {
  std::ofstream(dir_ / "long.yaml")
      << "trials: 1\n"
         "scenarios:\n"
         "  - {family: l_corridor, name: a_scenario_name_of_24ch, params: {time_limit: 2}}\n"
         "planners:\n"
         "  - direct\n"
         "  - {label: direct_with_a_long_label_name, planner: direct}\n";
  ASSERT_EQ(Cli("suite " + (dir_ / "long.yaml").string() + " -j 1 --no-png --out " +
                (dir_ / "t").string()),
            0)
      << Stderr();
  std::ifstream in(dir_ / "stdout.txt");
  std::vector<std::string> table;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("planner ", 0) == 0 || line.rfind("direct", 0) == 0) table.push_back(line);
  }
  ASSERT_EQ(table.size(), 3u);  // the header and two groups
  EXPECT_EQ(table[1].size(), table[0].size()) << table[0] << "\n" << table[1];
  EXPECT_EQ(table[2].size(), table[0].size()) << table[0] << "\n" << table[2];
  // The columns after the names start where the header's do.
  const std::size_t n_col = table[0].find(" n ");
  EXPECT_EQ(table[2].substr(n_col, 3), " 1 ");
}

TEST(BundledSuites, Load) {
  const std::string root = std::string(DEPBENCH_SOURCE_DIR) + "/scenarios/suites/";
  Suite s;
  std::string error;
  ASSERT_TRUE(LoadSuiteFile(root + "ci.yaml", &s, &error)) << error;
  EXPECT_EQ(s.planners.size(), 5u);  // dep, vph, dwa, vfh_plus, ftg
  EXPECT_EQ(s.scenarios.size(), 3u);
  const std::string paper_file = std::string(DEPBENCH_SOURCE_DIR) + "/scenarios/paper_4_1_course.yaml";
  if (fs::exists(paper_file)) {
    EXPECT_TRUE(LoadSuiteFile(root + "paper.yaml", &s, &error)) << error;
  }
}

}  // namespace
}  // namespace depbench::suites
