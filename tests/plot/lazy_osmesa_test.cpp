// OSMesa (PlotOptions::rasterizer = kOsMesa, the reference renderer) is dlopened at its first
// picture (report/plot/internal/gl_api.h): a process that draws nothing, or draws only with the
// built-in rasteriser, must not map it, the first OSMesa picture must, and a picture drawn right after the load in
// a fresh process must have the bytes of one drawn in a warm process. Each check needs a
// process that has drawn nothing yet, so the parent test re-runs this binary with a filter for
// one "child" test; the child tests skip themselves unless DEPBENCH_LAZY_OSMESA_CHILD is set.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/common/straight_run.h"
#include "tests/common/test_dir.h"
#include "report/plot/plot.h"

namespace depbench::report {
namespace {

namespace fs = std::filesystem;
using planners::Vec2;

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<unsigned char> ReadBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// True when any mapping of this process is a file whose name contains "libOSMesa".
bool OsMesaMapped() { return ReadText("/proc/self/maps").find("libOSMesa") != std::string::npos; }

// An 8 x 4 m room with one box; the robot drives along y = 2 from x = 1 to x = 7 at 0.25 m/s.
sim::Scenario Room() { return test::BoxRoom("lazy_room", Vec2(8.0, 4.0), Vec2(4.0, 3.2)); }

sim::RunRecord RoomRun() {
  // 50 Hz for 24 s: 1 + 24 * 0.25 = 7 m at the end.
  sim::RunRecord r = test::StraightRun("lazy_room", "direct", 2.0, 0.02, 1200);
  r.seed = 1;
  return r;
}

PlotOptions SmallPicture() {
  PlotOptions o;
  o.width_px = 800;  // the smallest allowed: the check is about loading, not the picture
  o.supersample = 2;
  o.rasterizer = Rasterizer::kOsMesa;
  return o;
}

bool IsChild() { return std::getenv("DEPBENCH_LAZY_OSMESA_CHILD") != nullptr; }

struct Child {
  int code = -1;
  std::string output;  // stdout and stderr of the child
};

// Runs this test binary again with only `test` selected and `env` ("NAME=value ...") added.
Child RunChild(const std::string& test, const std::string& env, const fs::path& dir) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const fs::path log = dir / "child.log";
  const std::string cmd = "DEPBENCH_LAZY_OSMESA_CHILD=1 " + env + " '" + self.string() +
                          "' --gtest_filter=" + test + " > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  Child c;
  c.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  c.output = ReadText(log);
  return c;
}

class LazyOsMesa : public depbench::test::FreshDirTest {
 protected:
  LazyOsMesa() : FreshDirTest("depbench_lazy_osmesa") {}
};

// --- children: each runs alone in a fresh process started by a parent test below ---

// Not mapped before the first picture, mapped after it; the picture goes to $..._PNG.
TEST(LazyOsMesaChild, MappedOnlyFromTheFirstPicture) {
  if (!IsChild()) GTEST_SKIP() << "runs in a child process of LazyOsMesa.*";
  EXPECT_FALSE(OsMesaMapped()) << "libOSMesa mapped before any picture:\n"
                               << ReadText("/proc/self/maps");
  std::vector<unsigned char> png;
  std::string error;
  PlotOptions built_in = SmallPicture();
  built_in.rasterizer = Rasterizer::kBuiltIn;
  ASSERT_TRUE(RenderTrajectoryPng(Room(), RoomRun(), built_in, &png, &error)) << error;
  EXPECT_FALSE(OsMesaMapped()) << "the built-in rasteriser mapped libOSMesa";
  ASSERT_TRUE(RenderTrajectoryPng(Room(), RoomRun(), SmallPicture(), &png, &error)) << error;
  EXPECT_TRUE(OsMesaMapped()) << "a picture was drawn without mapping libOSMesa?";
  const char* out = std::getenv("DEPBENCH_LAZY_OSMESA_PNG");
  ASSERT_NE(out, nullptr);
  ASSERT_TRUE(WritePngFile(out, png, &error)) << error;
}

// A library that cannot be loaded: the picture fails with one line naming it, twice (the
// failed load is remembered, not retried into a different message).
TEST(LazyOsMesaChild, MissingLibraryIsOneLine) {
  if (!IsChild()) GTEST_SKIP() << "runs in a child process of LazyOsMesa.*";
  for (int i = 0; i < 2; ++i) {
    std::vector<unsigned char> png;
    std::string error;
    EXPECT_FALSE(RenderTrajectoryPng(Room(), RoomRun(), SmallPicture(), &png, &error));
    EXPECT_EQ(error.rfind("plot: cannot load /nonexistent/libOSMesa.so.8 (", 0), 0u) << error;
    EXPECT_NE(error.find("libosmesa6"), std::string::npos) << error;
    EXPECT_NE(error.find("--no-png"), std::string::npos) << error;
    EXPECT_EQ(std::count(error.begin(), error.end(), '\n'), 0) << error;
  }
  EXPECT_FALSE(OsMesaMapped());
}

// --- parents ---

TEST_F(LazyOsMesa, NotMappedUntilTheFirstPictureWhichHasTheWarmBytes) {
  if (IsChild()) GTEST_SKIP();
  const fs::path png = dir_ / "child.png";
  const Child c = RunChild("LazyOsMesaChild.MappedOnlyFromTheFirstPicture",
                           "DEPBENCH_LAZY_OSMESA_PNG='" + png.string() + "'", dir_);
  ASSERT_EQ(c.code, 0) << c.output;
  ASSERT_NE(c.output.find("[  PASSED  ] 1 test"), std::string::npos) << c.output;
  // The same picture drawn here, twice, after this process loaded OSMesa itself.
  std::vector<unsigned char> warm;
  std::string error;
  ASSERT_TRUE(RenderTrajectoryPng(Room(), RoomRun(), SmallPicture(), &warm, &error)) << error;
  ASSERT_TRUE(RenderTrajectoryPng(Room(), RoomRun(), SmallPicture(), &warm, &error)) << error;
  EXPECT_TRUE(OsMesaMapped());
  EXPECT_EQ(ReadBytes(png), warm);
}

TEST_F(LazyOsMesa, MissingLibraryFailsThePictureWithOneLine) {
  if (IsChild()) GTEST_SKIP();
  const Child c = RunChild("LazyOsMesaChild.MissingLibraryIsOneLine",
                           "DEPBENCH_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8", dir_);
  EXPECT_EQ(c.code, 0) << c.output;
  EXPECT_NE(c.output.find("[  PASSED  ] 1 test"), std::string::npos) << c.output;
}

}  // namespace
}  // namespace depbench::report
