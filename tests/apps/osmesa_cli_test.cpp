// The `depbench` binary never loads libOSMesa (or libLLVM behind it): its pictures use
// report/plot's built-in rasteriser (docs/plots.md, "Rasteriser"). Observed with glibc's
// loader log (LD_DEBUG=files), which names every object the process maps: at start and at
// each dlopen.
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

// Pictures are drawn by report/plot's own rasteriser: libOSMesa (kept as the reference
// renderer of the library, PlotOptions::rasterizer) is never loaded by the CLI.
TEST_F(OsMesaCli, APictureNeverMapsOsMesa) {
  const Result r = Run("", RunArgs(""));
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_NE(r.loader.find("libpng"), std::string::npos) << r.loader;
  EXPECT_EQ(r.loader.find("libOSMesa"), std::string::npos) << r.loader;
  EXPECT_EQ(r.loader.find("libLLVM"), std::string::npos) << r.loader;
  EXPECT_TRUE(fs::exists(dir_ / "run" / "trajectory.png"));
  EXPECT_TRUE(fs::exists(dir_ / "run" / "timeseries.png"));
}

TEST_F(OsMesaCli, PicturesNeedNoOsMesa) {
  const Result r = Run("DEPBENCH_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8", RunArgs(""));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "run" / "trajectory.png"));
}

// `render --rasterizer osmesa` is the one way in: it maps libOSMesa and writes a picture of the
// same size; a missing library is one line and exit 3 (an I/O failure, not bad input).
TEST_F(OsMesaCli, RenderThroughOsMesaOnRequest) {
  ASSERT_EQ(Run("", RunArgs("--no-png")).code, 0);
  const std::string run_json = (dir_ / "run" / "run.json").string();
  const Result builtin = Run("", "render " + run_json + " --out " + (dir_ / "a.png").string());
  ASSERT_EQ(builtin.code, 0) << builtin.err;
  EXPECT_EQ(builtin.loader.find("libOSMesa"), std::string::npos);
  fs::remove_all(dir_ / "ld");
  fs::create_directories(dir_ / "ld");
  const Result gl = Run("", "render " + run_json + " --rasterizer osmesa --out " +
                                (dir_ / "b.png").string());
  ASSERT_EQ(gl.code, 0) << gl.err;
  EXPECT_NE(gl.loader.find("libOSMesa"), std::string::npos);
  // PNG IHDR: width and height at bytes 16-23, the same for both.
  const std::string a = Slurp(dir_ / "a.png"), b = Slurp(dir_ / "b.png");
  ASSERT_GT(a.size(), 24u);
  ASSERT_GT(b.size(), 24u);
  EXPECT_EQ(a.substr(16, 8), b.substr(16, 8));
  const Result missing = Run("DEPBENCH_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8",
                             "render " + run_json + " --rasterizer osmesa --out " +
                                 (dir_ / "c.png").string());
  EXPECT_NE(missing.code, 0);
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  EXPECT_FALSE(fs::exists(dir_ / "c.png"));
}

}  // namespace
