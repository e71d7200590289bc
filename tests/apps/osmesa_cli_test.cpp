// The `depbench` binary loads libOSMesa (and libLLVM behind it) only when it draws a picture
// (report/plot/internal/gl_api.h). Observed with glibc's loader log (LD_DEBUG=files), which
// names every object the process maps: at start and at each dlopen.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/common/test_dir.h"

namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// True when one line of `text` contains both `a` and `b`.
bool HasLine(const std::string& text, const std::string& a, const std::string& b) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.find(a) != std::string::npos && line.find(b) != std::string::npos) return true;
  }
  return false;
}

struct Result {
  int code = -1;
  std::string err;
  std::string loader;  // the LD_DEBUG=files log of the depbench process
};

class OsMesaCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = depbench::test::FreshTestDir("depbench_osmesa_cli");
    fs::create_directories(dir_ / "ld");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs depbench with `env` prepended; the loader writes its log to ld/log.<pid>.
  Result Run(const std::string& env, const std::string& args) {
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd = env + " LD_DEBUG=files LD_DEBUG_OUTPUT=" +
                            (dir_ / "ld" / "log").string() + " " + DEPBENCH_CLI + " " + args +
                            " > /dev/null 2> " + err.string();
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = Slurp(err);
    for (const fs::directory_entry& e : fs::directory_iterator(dir_ / "ld")) {
      r.loader += Slurp(e.path());
    }
    return r;
  }

  std::string RunArgs(const std::string& extra) const {
    return "run " + std::string(DEPBENCH_SOURCE_DIR) +
           "/scenarios/open_field.yaml --planner direct --out " + (dir_ / "run").string() + " " +
           extra;
  }

  fs::path dir_;
};

TEST_F(OsMesaCli, NoPngRunNeverMapsOsMesa) {
  const Result r = Run("", RunArgs("--no-png"));
  ASSERT_EQ(r.code, 0) << r.err;
  // The log is real: it names the libraries the binary does link.
  ASSERT_NE(r.loader.find("libbox2d"), std::string::npos) << r.loader;
  EXPECT_EQ(r.loader.find("libOSMesa"), std::string::npos) << r.loader;
  EXPECT_EQ(r.loader.find("libLLVM"), std::string::npos) << r.loader;
  EXPECT_FALSE(fs::exists(dir_ / "run" / "trajectory.png"));
}

TEST_F(OsMesaCli, APictureLoadsOsMesaOnDemand) {
  const Result r = Run("", RunArgs(""));
  ASSERT_EQ(r.code, 0) << r.err;
  // dlopen, not DT_NEEDED: glibc logs "file=<name> [0];  dynamically loaded by <binary>".
  EXPECT_TRUE(HasLine(r.loader, "file=libOSMesa", "dynamically loaded by")) << r.loader;
  EXPECT_FALSE(HasLine(r.loader, "file=libOSMesa", "needed by")) << r.loader;
  EXPECT_TRUE(fs::exists(dir_ / "run" / "trajectory.png"));
  EXPECT_TRUE(fs::exists(dir_ / "run" / "timeseries.png"));
}

TEST_F(OsMesaCli, MissingOsMesaIsOneLineWhenAPictureIsAsked) {
  const Result r = Run("DEPBENCH_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8", RunArgs(""));
  EXPECT_EQ(r.code, 3);  // the existing exit code for a failed output (cmd_run.cpp)
  EXPECT_EQ(r.err.rfind("depbench: plot: cannot load /nonexistent/libOSMesa.so.8 (", 0), 0u)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "run" / "trajectory.png"));
  // Without pictures the same environment is fine.
  const Result ok = Run("DEPBENCH_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8",
                        RunArgs("--no-png --force"));
  EXPECT_EQ(ok.code, 0) << ok.err;
}

}  // namespace
