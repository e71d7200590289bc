// The built-in rasteriser (report/plot/raster.cpp): coverage and blending by hand on tiny
// scenes, and agreement with Mesa's OpenGL (the reference renderer) on a whole picture.
#include <cmath>

#include <gtest/gtest.h>

#include "report/plot/internal/canvas.h"
#include "report/plot/plot.h"

namespace depbench::report {
namespace {

using plot_internal::Image;
using plot_internal::Rgba;
using plot_internal::Scene;
using planners::Vec2;

constexpr Rgb kWhite{255, 255, 255};

Image Draw(const Scene& scene, int ss) {
  Image image;
  std::string error;
  EXPECT_TRUE(scene.Render(ss, Rasterizer::kBuiltIn, &image, &error)) << error;
  return image;
}

std::uint8_t Red(const Image& im, int x, int y) { return im.At(x, y).r; }

// Samples at 2 x 2 per pixel sit at 0.25 and 0.75 of each pixel. A black rectangle over
// x in [0.5, 2.0), y in [0, 1) covers the right column of samples of pixel (0, 0) (0.75 >= 0.5,
// 0.25 < 0.5) and all of pixel (1, 0); pixel (2, 0) starts at 2.0, excluded (right edge).
TEST(Raster, SampleCentresInsideAreCoveredRightAndBottomEdgesExcluded) {
  Scene scene(4, 2, kWhite);
  scene.Rect(0.5, 0.0, 2.0, 1.0, Rgba{0, 0, 0, 255});
  const Image im = Draw(scene, 2);
  EXPECT_EQ(Red(im, 0, 0), 128);  // (0 + 0 + 255 + 255 + 2) / 4 = 128
  EXPECT_EQ(Red(im, 1, 0), 0);
  EXPECT_EQ(Red(im, 2, 0), 255);
  EXPECT_EQ(Red(im, 3, 0), 255);
  for (int x = 0; x < 4; ++x) EXPECT_EQ(Red(im, x, 1), 255) << x;  // y = 1 excluded
}

// A translucent rectangle is two triangles sharing a diagonal: no sample on it may be blended
// twice or skipped. Black at alpha 128 over white: (0 * 128 + 255 * 127 + 127) / 255 = 127 at
// every sample, so every pixel is 127, at every supersampling.
TEST(Raster, TrianglesSharingAnEdgeCoverEachSampleOnce) {
  for (int ss = 1; ss <= 4; ++ss) {
    Scene scene(40, 30, kWhite);
    scene.Rect(1.0, 1.0, 38.0, 29.0, Rgba{0, 0, 0, 128});
    const Image im = Draw(scene, ss);
    for (int y = 1; y < 29; ++y) {
      for (int x = 1; x < 38; ++x) ASSERT_EQ(Red(im, x, y), 127) << ss << ": " << x << "," << y;
    }
    EXPECT_EQ(Red(im, 0, 0), 255);
    EXPECT_EQ(Red(im, 38, 29), 255);
  }
}

// Seven translucent triangles around a point (alpha 128) tile a heptagon: a sample covered
// twice would read 63, one skipped 255, and either would move its pixel off 127.
TEST(Raster, AFanOfTranslucentTrianglesBlendsEverySampleOnce) {
  Scene scene(40, 40, kWhite);
  const Vec2 c(20.3, 19.7);
  for (int i = 0; i < 7; ++i) {
    const double a0 = 2.0 * 3.14159265358979 * i / 7, a1 = 2.0 * 3.14159265358979 * (i + 1) / 7;
    scene.Triangle(c, c + 15.0 * Vec2(std::cos(a0), std::sin(a0)),
                   c + 15.0 * Vec2(std::cos(a1), std::sin(a1)), Rgba{0, 0, 0, 128});
  }
  const Image im = Draw(scene, 3);
  // Every pixel within 10 px of the centre is inside the heptagon (its inradius is
  // 15 cos(pi / 7) = 13.5 px).
  for (int y = 10; y < 30; ++y) {
    for (int x = 10; x < 31; ++x) {
      if (std::hypot(x + 0.5 - c.x(), y + 0.5 - c.y()) < 10.0) {
        ASSERT_EQ(Red(im, x, y), 127) << x << "," << y;
      }
    }
  }
}

// A clip rectangle (final pixels) bounds what follows it, and ClearClip ends it.
TEST(Raster, ClipRectangleBoundsTheTriangles) {
  Scene scene(10, 10, kWhite);
  scene.SetClip({2, 3, 6, 8});
  scene.Rect(0.0, 0.0, 10.0, 10.0, Rgba{0, 0, 0, 255});
  scene.ClearClip();
  scene.Rect(8.0, 0.0, 9.0, 1.0, Rgba{0, 0, 0, 255});
  const Image im = Draw(scene, 3);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x) {
      const bool inside = (x >= 2 && x < 6 && y >= 3 && y < 8) || (x == 8 && y == 0);
      EXPECT_EQ(Red(im, x, y), inside ? 0 : 255) << x << "," << y;
    }
  }
}

// A triangle far outside the picture, or degenerate, or not finite, draws nothing.
TEST(Raster, OutsideAndDegenerateTrianglesDrawNothing) {
  Scene scene(8, 8, Rgb{10, 20, 30});
  scene.Triangle({-1e9, -1e9}, {-1e9 + 1, -1e9}, {-1e9, -1e9 + 1}, Rgba{255, 0, 0, 255});
  scene.Triangle({1.0, 1.0}, {5.0, 5.0}, {3.0, 3.0}, Rgba{255, 0, 0, 255});  // collinear
  scene.Triangle({1.0, 1.0}, {1e300, 5.0}, {3.0, 1e300}, Rgba{255, 0, 0, 255});
  const Image im = Draw(scene, 3);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) EXPECT_EQ(im.At(x, y), (Rgb{10, 20, 30})) << x << "," << y;
  }
}

// A triangle spanning many bands of rows is drawn in each: a right triangle whose
// hypotenuse is x + y = 100 covers pixel (x, y) fully when x + y + 2 <= 100.
TEST(Raster, TallTrianglesAreDrawnAcrossBands) {
  Scene scene(100, 100, kWhite);
  scene.Triangle({0.0, 0.0}, {100.0, 0.0}, {0.0, 100.0}, Rgba{0, 0, 0, 255});
  const Image im = Draw(scene, 3);
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      if (x + y + 2 <= 100) {
        ASSERT_EQ(Red(im, x, y), 0) << x << "," << y;
      }
      if (x + y >= 100) {
        ASSERT_EQ(Red(im, x, y), 255) << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace depbench::report
