// Success rate against world difficulty: one line per planner over the difficulty bins of a
// suite summary, each point with its 95 % Wilson interval.
#include <algorithm>
#include <array>
#include <cmath>

#include "report/plot/internal/canvas.h"
#include "report/plot/internal/figure.h"
#include "report/plot/plot.h"

namespace depbench::report {
namespace {

using plot_internal::HAlign;
using plot_internal::Opaque;
using plot_internal::Px;
using plot_internal::Scene;
using plot_internal::VAlign;
using plot_internal::WithAlpha;
using planners::Vec2;

// The title line, then a line with each bin's world count above the plot area.
constexpr double kTitleBand = 96.0;
constexpr double kLeftMargin = 118.0;
constexpr double kLegendColumn = 330.0;
constexpr double kBottomMargin = 96.0;
// Auto height: a plot area about 0.55 times as tall as the picture is wide.
constexpr double kAspect = 0.55;
// Narrowest bin band (px at width 1600) that fits an "n = 60" label; narrower gets "60".
constexpr double kCountLabelMin = 90.0;

// Okabe & Ito's colours without yellow (too pale on white) for the planners, in order.
constexpr std::array<Rgb, 7> kPlannerColors = {{{0, 114, 178},
                                                {213, 94, 0},
                                                {0, 158, 115},
                                                {204, 121, 167},
                                                {230, 159, 0},
                                                {86, 180, 233},
                                                {0, 0, 0}}};

// Past the seventh planner the colours come round again: those lines are dashed and their
// markers hollow.
bool SecondRound(std::size_t planner) { return (planner / kPlannerColors.size()) % 2 == 1; }

void Line(Scene& scene, const std::vector<Vec2>& points, double u, Rgb color, bool dashed) {
  if (dashed) {
    scene.DashedPolyline(points, 3.0 * u, 12.0 * u, 7.0 * u, Opaque(color));
  } else {
    scene.Polyline(points, 3.0 * u, Opaque(color));
  }
}

// Disc, square, diamond, triangle: planners differ in shape as well as colour.
void Marker(Scene& scene, int shape, const Vec2& c, double r, Rgb color) {
  const plot_internal::Rgba fill = Opaque(color);
  switch (shape % 4) {
    case 0:
      scene.Disc(c, r, fill);
      break;
    case 1:
      scene.Rect(c.x() - 0.85 * r, c.y() - 0.85 * r, c.x() + 0.85 * r, c.y() + 0.85 * r, fill);
      break;
    case 2:
      scene.ConvexPolygon({c + Vec2(1.2 * r, 0), c + Vec2(0, 1.2 * r), c + Vec2(-1.2 * r, 0),
                           c + Vec2(0, -1.2 * r)},
                          fill);
      break;
    default:
      scene.ConvexPolygon({c + Vec2(0, -1.2 * r), c + Vec2(1.1 * r, 0.8 * r), c + Vec2(-1.1 * r, 0.8 * r)},
                          fill);
      break;
  }
}

}  // namespace

bool RenderSuccessByDifficultyPng(const SuccessByDifficulty& data, const PlotOptions& o,
                                  std::vector<unsigned char>* png, std::string* error) {
  if (!o.Validate(error)) return false;
  if (data.bins.empty() || data.planners.empty()) {
    *error = "plot: success against difficulty needs at least one bin and one planner";
    return false;
  }
  const double u = plot_internal::Unit(o);
  const int title = Px(kTitleBand, u), left = Px(kLeftMargin, u), bottom = Px(kBottomMargin, u);
  const int legend = o.show_legend ? Px(kLegendColumn, u) : Px(40.0, u);
  const int height = o.height_px > 0 ? o.height_px : title + Px(kAspect * 1600.0, u) + bottom;
  const PixelRect f{left, title, o.width_px - legend, height - bottom};
  if (f.height() < 100) {
    *error = "plot: height_px = " + std::to_string(o.height_px) + " leaves " +
             std::to_string(f.height()) + " px for the plot; use 0 (auto) or more";
    return false;
  }

  // x: the bins' index range with 6 % padding each side.
  double x_lo = data.bins.front().index_low, x_hi = data.bins.back().index_high;
  for (const auto& b : data.bins) {
    if (std::isfinite(b.index_low)) x_lo = std::min(x_lo, b.index_low);
    if (std::isfinite(b.index_high)) x_hi = std::max(x_hi, b.index_high);
  }
  if (!std::isfinite(x_lo) || !std::isfinite(x_hi)) x_lo = x_hi = 0.0;
  if (!(x_hi - x_lo > 1e-9)) {
    x_lo -= 0.5;
    x_hi += 0.5;
  }
  const double pad = 0.06 * (x_hi - x_lo);
  x_lo -= pad;
  x_hi += pad;
  auto to_px = [&](double x, double rate) {
    return Vec2(f.left + f.width() * (x - x_lo) / (x_hi - x_lo), f.bottom - f.height() * rate);
  };

  int min_count = data.bins.front().worlds, max_count = min_count;
  for (const auto& b : data.bins) {
    min_count = std::min(min_count, b.worlds);
    max_count = std::max(max_count, b.worlds);
  }
  const bool equal_counts = min_count == max_count;

  Scene scene(o.width_px, height, plot_colors::kBackground);
  // Bin boundaries, halfway between neighbouring bins, as faint bands of alternating shade.
  for (std::size_t b = 0; b < data.bins.size(); ++b) {
    const double lo = b == 0 ? x_lo : 0.5 * (data.bins[b - 1].index_high + data.bins[b].index_low);
    const double hi = b + 1 == data.bins.size()
                          ? x_hi
                          : 0.5 * (data.bins[b].index_high + data.bins[b + 1].index_low);
    if (b % 2 == 1) {
      scene.Rect(to_px(lo, 0).x(), f.top, to_px(hi, 0).x(), f.bottom, Opaque({245, 245, 245}));
    }
    // Equal counts are said once, in the note; a band too narrow for "n = k" gets "k".
    if (!equal_counts) {
      const double band = to_px(hi, 0).x() - to_px(lo, 0).x();
      const std::string count = std::to_string(data.bins[b].worlds);
      scene.Text({band >= kCountLabelMin * u ? "n = " + count : count,
                  {0.5 * (to_px(lo, 0).x() + to_px(hi, 0).x()), f.top - 8.0 * u},
                  plot_internal::kTickSize * u, plot_internal::kMuted, HAlign::kCenter,
                  VAlign::kBaseline, false});
    }
  }
  // Grid, ticks, labels.
  for (int k = 0; k <= 10; k += 2) {
    plot_internal::DrawYGridTick(scene, f, to_px(0.0, k / 10.0).y(),
                                 plot_internal::FormatTick(k / 10.0, 0.2), plot_internal::kGrid, u);
  }
  const double step = plot_internal::NiceStep(x_hi - x_lo, 8);
  for (double x = std::ceil(x_lo / step) * step; x <= x_hi + 1e-9 * step; x += step) {
    plot_internal::DrawXGridTick(scene, f, to_px(x, 0).x(), plot_internal::FormatTick(x, step), u);
  }
  plot_internal::DrawXAxisTitle(
      scene, f, "difficulty index (mean of the five metrics' z-scores, signed: higher is harder)", u);
  plot_internal::DrawYAxisTitle(scene, f, "success rate", u);

  // Lines with Wilson bars; planners are spread a little sideways so their bars do not overlap.
  const double dodge = 0.012 * f.width();
  const double first = -0.5 * double(data.planners.size() - 1);
  scene.SetClip(f);
  for (std::size_t p = 0; p < data.planners.size(); ++p) {
    const auto& q = data.planners[p];
    const Rgb color = kPlannerColors[p % kPlannerColors.size()];
    const double dx = (first + double(p)) * dodge;
    std::vector<Vec2> line;
    for (std::size_t b = 0; b < data.bins.size(); ++b) {
      if (!std::isfinite(q.success_rate[b]) || !std::isfinite(data.bins[b].index_median)) continue;
      const Vec2 c = to_px(data.bins[b].index_median, q.success_rate[b]) + Vec2(dx, 0.0);
      const double y_lo = to_px(0.0, q.wilson_low[b]).y(), y_hi = to_px(0.0, q.wilson_high[b]).y();
      scene.Segment({c.x(), y_lo}, {c.x(), y_hi}, 2.0 * u, WithAlpha(color, 0.55));
      scene.Segment({c.x() - 5.0 * u, y_lo}, {c.x() + 5.0 * u, y_lo}, 2.0 * u, WithAlpha(color, 0.55));
      scene.Segment({c.x() - 5.0 * u, y_hi}, {c.x() + 5.0 * u, y_hi}, 2.0 * u, WithAlpha(color, 0.55));
      line.push_back(c);
    }
    if (line.size() >= 2) Line(scene, line, u, color, SecondRound(p));
    for (const Vec2& c : line) {
      Marker(scene, int(p), c, 7.0 * u, color);
      if (SecondRound(p)) Marker(scene, int(p), c, 3.6 * u, plot_colors::kBackground);
    }
  }
  scene.ClearClip();
  scene.RectOutline(f.left, f.top, f.right, f.bottom, 1.4 * u, Opaque(plot_internal::kFrame));

  if (o.show_legend) {
    const double x = f.right + 28.0 * u, row = 34.0 * u;
    double y = f.top;
    for (std::size_t p = 0; p < data.planners.size(); ++p) {
      const Rgb color = kPlannerColors[p % kPlannerColors.size()];
      const double cy = y + 0.5 * row;
      Line(scene, {{x, cy}, {x + 44.0 * u, cy}}, u, color, SecondRound(p));
      Marker(scene, int(p), {x + 22.0 * u, cy}, 7.0 * u, color);
      if (SecondRound(p)) Marker(scene, int(p), {x + 22.0 * u, cy}, 3.6 * u, plot_colors::kBackground);
      scene.Text({data.planners[p].label, {x + 56.0 * u, cy}, plot_internal::kLegendSize * u,
                  plot_colors::kText, HAlign::kLeft, VAlign::kMiddle, false});
      y += row;
    }
    y += 0.5 * row;
    const std::string counts =
        equal_counts ? std::to_string(min_count) + " worlds each"
                     : std::to_string(min_count) + "-" + std::to_string(max_count) + " worlds";
    for (const std::string& line : {std::string("bars: 95 % Wilson"), std::string("interval; bins hold"), counts}) {
      scene.Text({line, {x, y + 0.5 * row}, plot_internal::kTickSize * u, plot_internal::kMuted,
                  HAlign::kLeft, VAlign::kMiddle, false});
      y += 0.8 * row;
    }
  }
  int worlds = 0;
  for (const auto& b : data.bins) worlds += b.worlds;
  const std::string heading =
      o.title ? *o.title
              : "success rate against difficulty  \u00b7  " + std::to_string(worlds) + " worlds";
  scene.Text({heading, {0.5 * o.width_px, 44.0 * u}, plot_internal::kTitleSize * u,
              plot_colors::kText, HAlign::kCenter, VAlign::kBaseline, false});

  return plot_internal::RenderPng(scene, o.supersample, o.rasterizer, png, error);
}

}  // namespace depbench::report
