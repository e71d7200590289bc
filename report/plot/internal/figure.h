// Internal pieces shared by the map and time-series pictures: layout unit, ticks, number
// formats, legend swatches.
#pragma once

#include <string>
#include <vector>

#include "report/plot/internal/canvas.h"
#include "report/plot/plot.h"

namespace depbench::report::plot_internal {

/// Layout unit in pixels: every size is designed at width 1600 and scales with the width.
inline double Unit(const PlotOptions& o) { return o.width_px / 1600.0; }
inline int Px(double design_px, double unit) { return static_cast<int>(design_px * unit + 0.5); }

// Text sizes in design pixels (at width 1600).
inline constexpr double kTitleSize = 30.0;
inline constexpr double kPanelTitleSize = 24.0;
inline constexpr double kLabelSize = 21.0;
inline constexpr double kTickSize = 18.0;
inline constexpr double kLegendSize = 19.0;

inline constexpr Rgb kGrid{222, 222, 222};
inline constexpr Rgb kFrame{40, 40, 40};
inline constexpr Rgb kMuted{90, 90, 90};

/// 1, 2 or 5 times a power of ten, the smallest such step giving at most `max_ticks`
/// intervals over `range`.
double NiceStep(double range, int max_ticks);

/// A tick value with as many decimals as `step` needs ("-0" printed as "0").
std::string FormatTick(double value, double step);

/// printf-style formatting into a std::string.
std::string Format(const char* fmt, double value);

enum class Swatch { kLine, kDashed, kDisc, kStart, kDiamond, kSquare, kFootprint, kContactFootprint,
                    kCollision, kViridisDots, kFadingLine, kMoverShape };

struct LegendEntry {
  Swatch swatch = Swatch::kLine;
  Rgb color;
  std::string label;
};

/// Draws the entries top-down from (x, y) (top-left, final pixels); returns the y below them.
double DrawLegend(Scene& scene, double x, double y, double unit,
                  const std::vector<LegendEntry>& entries);

/// A vertical viridis bar from t0 (bottom) to t1 (top) with labelled ticks on its right.
void DrawColorBar(Scene& scene, double x, double y, double width, double height, double t0,
                  double t1, const std::string& label, double unit);

/// A grid line across `f` at x = `x` (final pixels) with its tick below the frame and, unless
/// `label` is empty, the label under the tick.
void DrawXGridTick(Scene& scene, const PixelRect& f, double x, const std::string& label,
                   double unit);

/// A grid line in `grid` across `f` at y = `y` with its tick left of the frame and the label
/// left of the tick.
void DrawYGridTick(Scene& scene, const PixelRect& f, double y, const std::string& label,
                   Rgb grid, double unit);

/// The axis titles of a plot area: below it, and left of it turned a quarter.
void DrawXAxisTitle(Scene& scene, const PixelRect& f, const std::string& title, double unit);
void DrawYAxisTitle(Scene& scene, const PixelRect& f, const std::string& title, double unit);

/// Renders `scene` at `supersample` x with `rasterizer` and encodes it as PNG.
bool RenderPng(const Scene& scene, int supersample, Rasterizer rasterizer,
               std::vector<unsigned char>* png, std::string* error);

/// The collision marker: yellow disc, black ring and cross.
void DrawCollisionMarker(Scene& scene, const Vec2& center, double unit);

/// The goal marker: orange diamond with a black outline.
void DrawGoalMarker(Scene& scene, const Vec2& center, double unit);

}  // namespace depbench::report::plot_internal
