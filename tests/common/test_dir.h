// A fresh, empty folder per test for tests that write files or start the depbench binary:
// named after the prefix, the process and the running test, so parallel ctest processes and
// tests never share one.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <utility>

namespace depbench::test {

/// temp/<prefix>_<pid>_<test name>, emptied and created; the caller removes it in TearDown.
inline std::filesystem::path FreshTestDir(const std::string& prefix) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      (prefix + "_" + std::to_string(::getpid()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// A fixture with a fresh folder `dir_` per test (FreshTestDir(prefix)), removed after it.
class FreshDirTest : public ::testing::Test {
 protected:
  explicit FreshDirTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override { dir_ = FreshTestDir(prefix_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string prefix_;
  std::filesystem::path dir_;
};

}  // namespace depbench::test
