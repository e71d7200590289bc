// WriteFileAtomic either replaces the file whole or leaves it as it was, and never leaves
// its temporary behind, whichever step fails.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/common/test_dir.h"
#include "report/atomic_file.h"

namespace depbench::report {
namespace {

namespace fs = std::filesystem;

class AtomicFileGuard : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = depbench::test::FreshTestDir("depbench_atomic_guard");
  }
  void TearDown() override {
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::replace);
    fs::remove_all(dir_);
  }
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  std::string Read(const fs::path& p) const {
    std::string s, error;
    EXPECT_TRUE(ReadFile(p.string(), &s, &error)) << error;
    return s;
  }
  fs::path dir_;
};

TEST_F(AtomicFileGuard, ReplacesWholeAndLeavesNoTemporary) {
  const fs::path target = dir_ / "summary.json";
  std::string error;
  ASSERT_TRUE(WriteFileAtomic(target.string(), "old", &error)) << error;
  ASSERT_TRUE(WriteFileAtomic(target.string(), "new contents", &error)) << error;
  EXPECT_EQ(Read(target), "new contents");
  EXPECT_EQ(Names(), std::vector<std::string>{"summary.json"});
}

TEST_F(AtomicFileGuard, UnwritableFolderKeepsOldContent) {
  const fs::path target = dir_ / "summary.json";
  std::string error;
  ASSERT_TRUE(WriteFileAtomic(target.string(), "old", &error)) << error;
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec, fs::perm_options::replace);
  if (::access(dir_.c_str(), W_OK) == 0) {
    // root (or CAP_DAC_OVERRIDE) writes anyway; the two tests below fail the write and
    // the rename by means root cannot bypass.
    GTEST_SKIP() << "folder permissions do not bind this user (root)";
  }
  EXPECT_FALSE(WriteFileAtomic(target.string(), "new", &error));
  EXPECT_NE(error.find("cannot create"), std::string::npos) << error;
  fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::replace);
  EXPECT_EQ(Read(target), "old");
  EXPECT_EQ(Names(), std::vector<std::string>{"summary.json"});
}

TEST_F(AtomicFileGuard, FailedWriteKeepsOldContentAndRemovesTemporary) {
  // A 16-byte file size limit makes write() fail with EFBIG part-way (SIGXFSZ ignored so
  // the process survives): the disk-full case, which binds root too.
  const fs::path target = dir_ / "summary.json";
  std::string error;
  ASSERT_TRUE(WriteFileAtomic(target.string(), "old", &error)) << error;
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 16;
  auto* old_handler = ::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const bool ok = WriteFileAtomic(target.string(), std::string(4096, 'x'), &error);
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_FALSE(ok);
  EXPECT_NE(error.find("cannot write"), std::string::npos) << error;
  EXPECT_EQ(Read(target), "old");
  EXPECT_EQ(Names(), std::vector<std::string>{"summary.json"});
}

TEST_F(AtomicFileGuard, FailedRenameKeepsTargetAndRemovesTemporary) {
  // The target is a non-empty folder: rename(2) onto it fails (EISDIR) after the
  // temporary was written in full.
  const fs::path target = dir_ / "runs";
  fs::create_directories(target / "keep");
  std::string error;
  EXPECT_FALSE(WriteFileAtomic(target.string(), "data", &error));
  EXPECT_NE(error.find("cannot rename"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_directory(target / "keep"));
  EXPECT_EQ(Names(), std::vector<std::string>{"runs"});
}

}  // namespace
}  // namespace depbench::report
