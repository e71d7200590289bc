#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "report/difficulty.h"
#include "suites/gate.h"
#include "report/suite_summary.h"
#include "tests/common/test_dir.h"

namespace depbench::report {
namespace {

// Wilson with z = 1.959963984540054, z^2 = 3.841459, n = 10, z^2/n = 0.3841459,
// denominator 1 + z^2/n = 1.3841459.
TEST(Wilson, EightOfTen) {
  // p = 0.8: centre (0.8 + 0.19207) / 1.38415 = 0.716743;
  // half = 1.959964 / 1.38415 * sqrt(0.016 + 3.841459/400) = 1.415999 * 0.160012 = 0.226577.
  const Interval ci = WilsonInterval(8, 10);
  EXPECT_NEAR(ci.low, 0.4902, 1e-4);
  EXPECT_NEAR(ci.high, 0.9433, 1e-4);
}

TEST(Wilson, ZeroOfTen) {
  // p = 0: centre 0.19207 / 1.38415 = 0.138767; half = 1.415999 * sqrt(0.0096036) = 0.138767.
  // low = 0, high = 0.277535.
  const Interval ci = WilsonInterval(0, 10);
  EXPECT_NEAR(ci.low, 0.0, 1e-12);
  EXPECT_NEAR(ci.high, 0.2775, 1e-4);
}

TEST(Wilson, TenOfTen) {
  // Mirror of 0/10: [1 - 0.277535, 1].
  const Interval ci = WilsonInterval(10, 10);
  EXPECT_NEAR(ci.low, 0.7225, 1e-4);
  EXPECT_NEAR(ci.high, 1.0, 1e-12);
}

TEST(Wilson, NoTrialsIsTheWholeRange) {
  const Interval ci = WilsonInterval(0, 0);
  EXPECT_EQ(ci.low, 0.0);
  EXPECT_EQ(ci.high, 1.0);
}

TEST(Quartiles, HandData) {
  // Sorted: 1 2 3 4 10; type 7, h = (n - 1) q = 4q.
  // median h = 2 -> 3; q1 h = 1 -> 2; q3 h = 3 -> 4; IQR 2.
  const QuartileSummary q = Quartiles({10.0, 2.0, 4.0, 1.0, 3.0});
  EXPECT_EQ(q.n, 5);
  EXPECT_DOUBLE_EQ(q.median, 3.0);
  EXPECT_DOUBLE_EQ(q.q1, 2.0);
  EXPECT_DOUBLE_EQ(q.q3, 4.0);
  EXPECT_DOUBLE_EQ(q.iqr, 2.0);
}

TEST(Quartiles, InterpolatesBetweenOrderStatistics) {
  // 1 2 3 4: h = 3q. median h = 1.5 -> 2.5; q1 h = 0.75 -> 1.75; q3 h = 2.25 -> 3.25.
  const QuartileSummary q = Quartiles({4.0, 3.0, 2.0, 1.0});
  EXPECT_DOUBLE_EQ(q.median, 2.5);
  EXPECT_DOUBLE_EQ(q.q1, 1.75);
  EXPECT_DOUBLE_EQ(q.q3, 3.25);
  EXPECT_DOUBLE_EQ(q.iqr, 1.5);
}

TEST(Quartiles, EmptyIsNaN) {
  const QuartileSummary q = Quartiles({});
  EXPECT_EQ(q.n, 0);
  EXPECT_TRUE(std::isnan(q.median));
}

TEST(Gate, MinPassingSuccesses) {
  // n = 10, min 0.8: 5/10 has upper bound 0.7634 (< 0.8), 6/10 has 0.8312 (>= 0.8).
  // 5/10: p = .5, centre (.5 + .19207)/1.38415 = .5; half 1.415999*sqrt(.025+.0096036) = .26335
  // -> .76335. 6/10: centre (.6+.19207)/1.38415 = .57224, half 1.416*sqrt(.024+.0096036)=.25953
  // -> .83177.
  EXPECT_EQ(suites::MinPassingSuccesses(10, 0.8), 6);
  EXPECT_NEAR(WilsonInterval(5, 10).high, 0.76335, 1e-4);
  EXPECT_NEAR(WilsonInterval(6, 10).high, 0.83177, 1e-4);
  EXPECT_EQ(suites::MinPassingSuccesses(10, 0.0), 0);
  // 0/10 reaches 0.2775: a minimum of 0.25 passes even with no success.
  EXPECT_EQ(suites::MinPassingSuccesses(10, 0.25), 0);
}

// A run file as the suite writes it, with the fields the summary reads.
void WriteRun(const std::filesystem::path& dir, const std::string& label, const std::string& scenario,
              int trial, bool success, double barn_score, const nlohmann::json& difficulty) {
  const std::filesystem::path d = dir / "runs" / label / scenario;
  std::filesystem::create_directories(d);
  nlohmann::json j;
  j["planner"] = label;
  j["outcome"] = success ? "success" : "collision";
  j["metrics"] = {{"time_s", 10.0}, {"spl", success ? 0.9 : 0.0}, {"barn_score", barn_score}};
  j["difficulty"] = difficulty;
  std::ofstream(d / ("trial_" + std::to_string(trial) + ".json")) << j.dump();
}

nlohmann::json Difficulty(double tortuosity) {
  // Only tortuosity differs between worlds, so the other z-scores are 0.
  return {{"distance_to_closest_obstacle_m", 1.0}, {"average_visibility_m", 3.0},
          {"dispersion", 1.0}, {"characteristic_dimension_m", 4.0}, {"tortuosity", tortuosity}};
}

class SummaryDir : public depbench::test::FreshDirTest {
 protected:
  SummaryDir() : FreshDirTest("depbench_summary") {}
};

TEST_F(SummaryDir, DifficultyBinsByHand) {
  // Five worlds (trials 0-4) with tortuosity 1..5: mean 3, population sd sqrt(2), z = -1.414,
  // -0.707, 0, 0.707, 1.414; tortuosity is "higher is harder" and the other four z-scores are
  // 0, so the index is z / 5: -0.28284 ... 0.28284. Five bins of one world each. Planner a
  // succeeds in trials 0-2, b in trial 0 only; a sixth world with a null metric is left out.
  for (int t = 0; t < 5; ++t) {
    WriteRun(dir_, "a", "w", t, t <= 2, 0.25, Difficulty(1.0 + t));
    WriteRun(dir_, "b", "w", t, t == 0, 0.5, Difficulty(1.0 + t));
  }
  nlohmann::json broken = Difficulty(2.0);
  broken["dispersion"] = nullptr;
  WriteRun(dir_, "a", "w", 5, true, 0.25, broken);
  WriteRun(dir_, "b", "w", 5, true, 0.5, broken);
  nlohmann::json s;
  std::string error;
  ASSERT_TRUE(SummarizeRuns(dir_.string(), "t", &s, &error)) << error;
  const nlohmann::json& bins = s["difficulty_bins"];
  EXPECT_EQ(bins["worlds"], 5);
  ASSERT_EQ(bins["bins"].size(), 5u);
  const double step = std::sqrt(2.0) / 2.0 / 5.0;  // 0.141421
  for (int b = 0; b < 5; ++b) {
    EXPECT_EQ(bins["bins"][b]["worlds"], 1);
    EXPECT_NEAR(bins["bins"][b]["index_median"].get<double>(), (b - 2) * step, 1e-12);
  }
  ASSERT_EQ(bins["planners"].size(), 2u);
  EXPECT_EQ(bins["planners"][0]["planner"], "a");
  EXPECT_EQ(bins["planners"][0]["successes"], (std::vector<int>{1, 1, 1, 0, 0}));
  EXPECT_EQ(bins["planners"][1]["successes"], (std::vector<int>{1, 0, 0, 0, 0}));
  EXPECT_EQ(bins["planners"][1]["n"], (std::vector<int>{1, 1, 1, 1, 1}));
  EXPECT_NEAR(bins["planners"][1]["wilson_low"][0].get<double>(), WilsonInterval(1, 1).low, 1e-12);
  // The group: BARN score the mean over its 6 runs (a: 0.25 each), difficulty quartiles over
  // the worlds with that metric (tortuosity 1, 2, 2, 3, 4, 5: median 2.5; dispersion 5 worlds).
  const nlohmann::json& a = s["groups"][0];
  EXPECT_NEAR(a["barn_score"].get<double>(), 0.25, 1e-12);
  EXPECT_NEAR(a["difficulty"]["tortuosity"]["median"].get<double>(), 2.5, 1e-12);
  EXPECT_EQ(a["difficulty"]["dispersion"]["n"], 5);
  // The plain-data view the picture uses, and the Markdown table.
  SuccessByDifficulty data;
  ASSERT_TRUE(ReadSuccessByDifficulty(s, &data, &error)) << error;
  ASSERT_EQ(data.bins.size(), 5u);
  EXPECT_NEAR(data.planners[0].success_rate[2], 1.0, 1e-12);
  EXPECT_NEAR(data.planners[0].success_rate[3], 0.0, 1e-12);
  const std::string md = SummaryMarkdown(s);
  EXPECT_NE(md.find("| 1 | 1 | -0.28 to -0.28 | 1.00 ["), std::string::npos) << md;
  EXPECT_NE(md.find("| w | 6 |"), std::string::npos) << md;
}

TEST_F(SummaryDir, TwelveWorldsMakeFiveNearlyEqualBins) {
  // Bin b holds worlds floor(12 b / 5) .. floor(12 (b + 1) / 5) - 1: 2, 2, 3, 2, 3.
  for (int t = 0; t < 12; ++t) WriteRun(dir_, "a", "w", t, true, 0.5, Difficulty(1.0 + t));
  nlohmann::json s;
  std::string error;
  ASSERT_TRUE(SummarizeRuns(dir_.string(), "t", &s, &error)) << error;
  std::vector<int> sizes;
  for (const auto& b : s["difficulty_bins"]["bins"]) sizes.push_back(b["worlds"].get<int>());
  EXPECT_EQ(sizes, (std::vector<int>{2, 2, 3, 2, 3}));
}

TEST_F(SummaryDir, NoDifficultyNoBins) {
  WriteRun(dir_, "a", "w", 0, true, 0.5, nullptr);
  nlohmann::json s;
  std::string error;
  ASSERT_TRUE(SummarizeRuns(dir_.string(), "t", &s, &error)) << error;
  EXPECT_TRUE(s["difficulty_bins"].is_null());
  SuccessByDifficulty data;
  EXPECT_FALSE(ReadSuccessByDifficulty(s, &data, &error));
  EXPECT_NE(error.find("no difficulty bins"), std::string::npos) << error;
}

}  // namespace
}  // namespace depbench::report
