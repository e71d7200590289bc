// `suite --shard K/N` and `merge`: the real depbench binary splits a small suite into shards,
// merges them, and must get the unsharded summary; every refusal is exit 2 with one line.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "report/atomic_file.h"
#include "report/suite_summary.h"
#include "suites/merge.h"
#include "suites/runner.h"
#include "suites/suite_file.h"
#include "tests/suite/small_suite_cli.h"

namespace depbench::suites {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(ParseShard, AcceptsKOfNFromOne) {
  ShardSpec s;
  std::string error;
  ASSERT_TRUE(ParseShard("3/3", &s, &error)) << error;
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 3);
  ASSERT_TRUE(ParseShard("1/1", &s, &error)) << error;
  EXPECT_EQ(s.index, 1);
  for (const char* bad : {"0/3", "4/3", "1/0", "1/100001", "a/b", "1/3x", " 1/3", "1-3", "/3",
                          "1/", "-1/3", "1/3/3", "+1/3", ""}) {
    EXPECT_FALSE(ParseShard(bad, &s, &error)) << bad;
    EXPECT_NE(error.find("--shard: must be K/N"), std::string::npos) << error;
  }
}

TEST(ShardJobCount, SplitsEveryJobOnce) {
  // Job k is in shard k % N (0-based): 16 jobs over 3 shards are 0,3,..,15 / 1,..,13 / 2,..,14.
  EXPECT_EQ(ShardJobCount(16, 0, 3), 6u);
  EXPECT_EQ(ShardJobCount(16, 1, 3), 5u);
  EXPECT_EQ(ShardJobCount(16, 2, 3), 5u);
  EXPECT_EQ(ShardJobCount(16, 0, 1), 16u);
  EXPECT_EQ(ShardJobCount(2, 3, 4), 0u);  // more shards than jobs: the last ones are empty
  EXPECT_EQ(ShardJobCount(0, 0, 2), 0u);
}

class ShardCli : public test::SmallSuiteCli {
 protected:
  ShardCli() : SmallSuiteCli("depbench_shard_cli") {}

  json Read(const fs::path& p) {
    std::string text;
    EXPECT_TRUE(report::ReadFile(p.string(), &text, nullptr)) << p;
    return json::parse(text);
  }
  std::string Dir(const std::string& name) { return (dir_ / name).string(); }
  // "s<k>", appended piece by piece: "lit" + std::string trips GCC 12's false -Wrestrict.
  static std::string ShardName(int k) {
    std::string s = "s";
    s += std::to_string(k);
    return s;
  }
  // " DIR/s1 DIR/s2 DIR/s3"
  std::string ThreeDirs() {
    std::string out;
    for (int k = 1; k <= 3; ++k) {
      out += ' ';
      out += Dir(ShardName(k));
    }
    return out;
  }
  // Runs shard K of N of `suite` into DIR/<name>.
  int Shard(int k, int n, const std::string& name, const std::string& suite = "") {
    return Cli("suite " + (suite.empty() ? suite_ : suite) + " -j 1 --no-png --shard " +
               std::to_string(k) + "/" + std::to_string(n) + " --out " + Dir(name));
  }
  void ThreeShards() {
    for (int k = 1; k <= 3; ++k) ASSERT_EQ(Shard(k, 3, ShardName(k)), 0) << Stderr();
  }
  // "depbench: <one line>\n"
  void ExpectOneLine(const std::string& needle) {
    const std::string e = Stderr();
    EXPECT_NE(e.find(needle), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), e.size() - 1) << e;
    EXPECT_EQ(e.rfind("depbench: ", 0), 0u) << e;
  }
};

TEST_F(ShardCli, ThreeShardsMergeToTheUnshardedSummary) {
  ASSERT_EQ(Cli("suite " + suite_ + " -j 2 --no-png --out " + Dir("whole")), 0) << Stderr();
  ThreeShards();
  // Each shard records K/N, its share (6, 5, 5 of 16) and the suite's fingerprint, and writes
  // no summary of its fraction.
  const std::size_t share[] = {6, 5, 5};
  for (int k = 1; k <= 3; ++k) {
    const fs::path s = dir_ / ShardName(k);
    const json rec = Read(s / "shard.json");
    EXPECT_EQ(rec["shard"], k);
    EXPECT_EQ(rec["of"], 3);
    EXPECT_EQ(rec["jobs"], share[k - 1]);
    EXPECT_EQ(rec["complete"], true);
    EXPECT_EQ(Read(s / "fingerprint.json"), Read(dir_ / "whole" / "fingerprint.json"));
    EXPECT_FALSE(fs::exists(s / "summary.json"));
  }
  // Shards in any order.
  ASSERT_EQ(Cli("merge --no-png --out " + Dir("merged") + " " + Dir("s3") + " " + Dir("s1") + " " +
                Dir("s2")),
            0)
      << Stderr();
  const json whole = Read(dir_ / "whole" / "summary.json");
  const json merged = Read(dir_ / "merged" / "summary.json");
  EXPECT_EQ(merged["runs"], 16);
  EXPECT_EQ(merged["groups"].size(), 4u);
  EXPECT_EQ(report::WithoutTiming(whole).dump(), report::WithoutTiming(merged).dump());
  EXPECT_TRUE(merged["groups"][0]["cpu"].contains("planner_us_median"));
  for (const char* f : {"summary.md", "summary.csv", "report.html", "fingerprint.json"}) {
    EXPECT_TRUE(fs::is_regular_file(dir_ / "merged" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir_ / "merged" / "shard.json"));
  // The merged folder is the unsharded suite's: --resume accepts it and runs nothing more.
  ASSERT_EQ(Cli("suite " + suite_ + " -j 1 --no-png --resume --out " + Dir("merged")), 0) << Stderr();
  EXPECT_EQ(report::WithoutTiming(Read(dir_ / "merged" / "summary.json")).dump(),
            report::WithoutTiming(whole).dump());
}

TEST_F(ShardCli, MergeRefusesMissingRepeatedForeignAndUnfinishedShards) {
  ThreeShards();
  const std::string out = " --no-png --out " + Dir("m");
  EXPECT_EQ(Cli("merge" + out + " " + Dir("s1") + " " + Dir("s2")), 2);
  ExpectOneLine("missing shard 3 of 3");
  EXPECT_EQ(Cli("merge" + out + " " + Dir("s1") + " " + Dir("s2") + " " + Dir("s1")), 2);
  ExpectOneLine("shard 1/3 again");
  // The same suite split in two: shard 2/2 does not belong to a split in three.
  ASSERT_EQ(Shard(2, 2, "half2"), 0) << Stderr();
  EXPECT_EQ(Cli("merge" + out + " " + Dir("s1") + " " + Dir("s2") + " " + Dir("s3") + " " +
                Dir("half2")),
            2);
  ExpectOneLine("shard 2/2, but");
  // Another suite (another seed): named by its first difference.
  std::string other = test::kSmallSuite;
  other.replace(other.find("seed: 11"), 8, "seed: 12");
  std::ofstream(dir_ / "other.yaml") << other;
  ASSERT_EQ(Shard(3, 3, "o3", Dir("other.yaml")), 0) << Stderr();
  EXPECT_EQ(Cli("merge" + out + " " + Dir("s1") + " " + Dir("s2") + " " + Dir("o3")), 2);
  ExpectOneLine("a different suite or binary than " + Dir("s1") + ": seed: 11 -> 12");
  // A shard that did not finish.
  json rec = Read(dir_ / "s2" / "shard.json");
  rec["complete"] = false;
  std::ofstream(dir_ / "s2" / "shard.json") << rec.dump();
  EXPECT_EQ(Cli("merge" + out + " " + Dir("s1") + " " + Dir("s2") + " " + Dir("s3")), 2);
  ExpectOneLine("shard 2/3 did not finish");
  rec["complete"] = true;
  rec["jobs"] = 4;
  std::ofstream(dir_ / "s2" / "shard.json") << rec.dump();
  EXPECT_EQ(Cli("merge" + out + " " + Dir("s1") + " " + Dir("s2") + " " + Dir("s3")), 2);
  ExpectOneLine("records 4 runs, its share of the suite's 16 is 5");
  // An unsharded suite folder is not a shard.
  ASSERT_EQ(Cli("suite " + suite_ + " -j 2 --no-png --out " + Dir("whole")), 0) << Stderr();
  EXPECT_EQ(Cli("merge" + out + " " + Dir("whole")), 2);
  ExpectOneLine("not a shard folder");
  // Nothing was written by any refusal.
  EXPECT_FALSE(fs::exists(dir_ / "m"));
}

TEST_F(ShardCli, MergeNeverOverwritesWithoutForce) {
  ThreeShards();
  const std::string shards = ThreeDirs();
  fs::create_directories(dir_ / "m");
  std::ofstream(dir_ / "m" / "keep.txt") << "x";
  EXPECT_EQ(Cli("merge --no-png --out " + Dir("m") + shards), 2);
  ExpectOneLine("folder is not empty");
  EXPECT_FALSE(fs::exists(dir_ / "m" / "summary.json"));
  // Into a shard, or around one: refused even with --force.
  EXPECT_EQ(Cli("merge --no-png --force --out " + Dir("s1/sub") + shards), 2);
  ExpectOneLine("inside the shard folder");
  EXPECT_EQ(Cli("merge --no-png --force --out " + dir_.string() + shards), 2);
  ExpectOneLine("holds or lies inside the shard folder");
  // --force replaces the earlier results and keeps the user's other files.
  ASSERT_EQ(Cli("merge --no-png --force --out " + Dir("m") + shards), 0) << Stderr();
  EXPECT_EQ(Read(dir_ / "m" / "summary.json")["runs"], 16);
  EXPECT_TRUE(fs::exists(dir_ / "m" / "keep.txt"));
  ASSERT_EQ(Cli("merge --no-png --force --out " + Dir("m") + shards), 0) << Stderr();
  EXPECT_EQ(Read(dir_ / "m" / "summary.json")["runs"], 16);
}

TEST_F(ShardCli, ShardResumesOnlyAsTheSameShard) {
  ASSERT_EQ(Shard(2, 3, "s2"), 0) << Stderr();
  EXPECT_EQ(Cli("suite " + suite_ + " --no-png --resume --shard 1/3 --out " + Dir("s2")), 2);
  ExpectOneLine("the folder holds shard 2/3; resume it with --shard 2/3");
  EXPECT_EQ(Cli("suite " + suite_ + " --no-png --resume --out " + Dir("s2")), 2);
  ExpectOneLine("the folder holds shard 2/3 of the suite");
  ASSERT_EQ(Cli("suite " + suite_ + " --no-png --resume --shard 2/3 --out " + Dir("s2")), 0)
      << Stderr();
  EXPECT_EQ(Read(dir_ / "s2" / "shard.json")["complete"], true);
  EXPECT_EQ(Cli("suite " + suite_ + " --no-png --shard 4/3 --out " + Dir("s4")), 2);
  ExpectOneLine("--shard: must be K/N");
}

}  // namespace
}  // namespace depbench::suites
