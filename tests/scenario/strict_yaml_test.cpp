// The strict YAML helper all three loaders share (sim/strict_yaml.h): bounded file reading,
// one document, strict scalars, one-line messages.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/strict_yaml.h"
#include "tests/common/test_dir.h"

namespace depbench::sim::yaml {
namespace {

namespace fs = std::filesystem;

YAML::Node Scalar(const std::string& text) {
  YAML::Node root;
  Problem p;
  EXPECT_TRUE(Parse("v: " + text + "\n", Limits{}, &root, &p)) << p.message;
  return root["v"];
}

class StrictYamlFiles : public depbench::test::FreshDirTest {
 protected:
  StrictYamlFiles() : FreshDirTest("depbench_strict_yaml") {}
};

TEST_F(StrictYamlFiles, DevicesFifosAndFoldersAreRefusedWithoutReading) {
  std::string text, error;
  EXPECT_FALSE(ReadFile("/dev/zero", 1024, "suite", &text, &error));
  EXPECT_EQ(error, "/dev/zero:1:1: suite: is not a regular file (allowed: a regular file; not a "
                   "device, FIFO or socket)");
  // A FIFO with no writer: opened without blocking, then refused (a plain open would wait
  // for a writer forever).
  const fs::path fifo = dir_ / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(ReadFile(fifo.string(), 1024, "scenario", &text, &error));
  EXPECT_NE(error.find("fifo.yaml:1:1: scenario: is not a regular file"), std::string::npos)
      << error;
  EXPECT_FALSE(ReadFile(dir_.string(), 1024, "baseline", &text, &error));
  EXPECT_NE(error.find("baseline: is a directory, not a file"), std::string::npos) << error;
}

TEST_F(StrictYamlFiles, SizeIsCheckedBeforeReading) {
  // A sparse 64 GiB file: reading it first (as the suite and baseline loaders once did)
  // would take minutes and all the memory; the size check answers at once.
  const fs::path big = dir_ / "big.yaml";
  std::ofstream(big) << "a: 1\n";
  fs::resize_file(big, std::uintmax_t{64} << 30);
  std::string text, error;
  EXPECT_FALSE(ReadFile(big.string(), SuiteLimits().max_bytes, "suite", &text, &error));
  EXPECT_EQ(error, big.string() + ":1:1: suite: file is 68719476736 bytes (allowed: at most "
                                  "4194304 bytes, 4 MiB)");
  EXPECT_TRUE(text.empty());
  // A file at the limit is read whole.
  fs::resize_file(big, 4096);
  ASSERT_TRUE(ReadFile(big.string(), 4096, "suite", &text, &error)) << error;
  EXPECT_EQ(text.size(), 4096u);
}

TEST_F(StrictYamlFiles, ProcFilesWhoseSizeIsZeroAreStillBounded) {
  // /proc files report size 0 but have content: the limit holds while reading.
  std::string text, error;
  EXPECT_FALSE(ReadFile("/proc/self/maps", 16, "suite", &text, &error));
  EXPECT_NE(error.find("suite: file is more than 16 bytes"), std::string::npos) << error;
}

TEST(StrictYaml, MessagesAreOneLine) {
  EXPECT_EQ(Escape("a\nb\tc\rd\x01" "e\x7f"), "a\\nb\\tc\\rd\\x01e\\x7f");
  Problem p;
  p.message = "ke\ny: unknown key";
  EXPECT_EQ(Format("f.yaml", p), "f.yaml:1:1: ke\\ny: unknown key");
}

TEST(StrictYaml, OneDocumentOnly) {
  YAML::Node root;
  Problem p;
  Limits limits;
  limits.what = "baseline";
  EXPECT_FALSE(Parse("groups: []\n---\ngroups: [x]\n", limits, &root, &p));
  EXPECT_EQ(p.message, "baseline: a second YAML document (allowed: one document per file)");
  EXPECT_EQ(p.mark.line, 1);  // the "---" line
  EXPECT_FALSE(Parse("a: &x 1\nb: *x\n", limits, &root, &p));
  EXPECT_NE(p.message.find("aliases (*name) are not supported"), std::string::npos);
  EXPECT_FALSE(Parse("# only a comment\n", limits, &root, &p));
  EXPECT_NE(p.message.find("baseline: empty file"), std::string::npos);
}

TEST(StrictYaml, WholeNumbersAreNeverWrappedOrSaturated) {
  std::int64_t i = 0;
  std::uint64_t u = 0;
  std::string why;
  EXPECT_TRUE(ToInt64(Scalar("9223372036854775807"), &i, &why));
  EXPECT_EQ(i, INT64_MAX);
  EXPECT_TRUE(ToInt64(Scalar("-9223372036854775808"), &i, &why));
  EXPECT_EQ(i, INT64_MIN);
  EXPECT_FALSE(ToInt64(Scalar("9223372036854775808"), &i, &why));
  EXPECT_EQ(why, "9223372036854775808");
  EXPECT_FALSE(ToInt64(Scalar("1.0"), &i, &why));
  EXPECT_FALSE(ToInt64(Scalar("'3'"), &i, &why));
  EXPECT_FALSE(ToInt64(Scalar("0x10"), &i, &why));
  EXPECT_TRUE(ToUint64(Scalar("18446744073709551615"), &u, &why));
  EXPECT_EQ(u, UINT64_MAX);
  EXPECT_FALSE(ToUint64(Scalar("18446744073709551616"), &u, &why));
  EXPECT_FALSE(ToUint64(Scalar("-1"), &u, &why));
  EXPECT_TRUE(ParseUint64Text("+7", &u));
  EXPECT_EQ(u, 7u);
  EXPECT_FALSE(ParseUint64Text("-1", &u));
  EXPECT_FALSE(ParseUint64Text("", &u));
  EXPECT_FALSE(ParseUint64Text("1 ", &u));
}

TEST(StrictYaml, NumbersAreFiniteDecimals) {
  double d = 0.0;
  std::string why;
  EXPECT_TRUE(ToNumber(Scalar("+2.5e-3"), &d, &why));
  EXPECT_EQ(d, 2.5e-3);
  EXPECT_FALSE(ToNumber(Scalar(".nan"), &d, &why));
  EXPECT_EQ(why, ".nan (not finite)");
  EXPECT_FALSE(ToNumber(Scalar("1e999"), &d, &why));
  EXPECT_EQ(why, "1e999 (out of the range of a double)");
  EXPECT_FALSE(ToNumber(Scalar("0x10"), &d, &why));
  EXPECT_FALSE(ToNumber(Scalar("true"), &d, &why));
  EXPECT_FALSE(ToNumber(Scalar("\"1\""), &d, &why));
  EXPECT_EQ(why, "the string \"1\"");
  EXPECT_TRUE(ParseNumberText("0.25", &d));
  EXPECT_EQ(d, 0.25);
  for (const char* bad : {"nan", "-inf", "inf", "1e400", "0x1p3", "", "1,5"}) {
    EXPECT_FALSE(ParseNumberText(bad, &d)) << bad;
  }
}

TEST(StrictYaml, SafeNamesCannotLeaveAFolder) {
  for (const std::string& ok : {std::string("a"), std::string("u_shape"), std::string("dep-2"),
                               std::string("v1.2"), std::string("..a"), std::string(100, 'x')}) {
    EXPECT_TRUE(SafeName(ok)) << ok;
  }
  for (const std::string& bad : {std::string(), std::string("."), std::string(".."),
                                std::string("a/b"), std::string("a b"), std::string(101, 'x'),
                                std::string("a\nb")}) {
    EXPECT_FALSE(SafeName(bad)) << bad;
  }
}

}  // namespace
}  // namespace depbench::sim::yaml
