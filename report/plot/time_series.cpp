// Time-series picture: speeds, clearance and planner time of one run against time.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "report/metrics.h"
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

constexpr double kTitleBand = 64.0;
constexpr double kLeftMargin = 118.0;
constexpr double kRightMargin = 40.0;
constexpr double kBottomMargin = 84.0;
constexpr double kGap = 26.0;
// Auto panel height: 0.19 * width, so four panels and the margins make about a 1600 x 1400
// picture, each panel about as tall as a third of a page column is wide.
constexpr double kPanelAspect = 0.19;

struct Series {
  std::vector<Vec2> points;  // (t s, value)
  bool as_points = false;    // one dot per sample instead of a line
};

struct Range {
  double lo = 0.0;
  double hi = 1.0;
};

// Data range with 6 % headroom, always including zero (speeds, clearance and times are read
// against zero), and never empty.
Range DataRange(const std::vector<Vec2>& pts, double extra) {
  double lo = 0.0, hi = 0.0;
  for (const Vec2& p : pts) {
    if (!std::isfinite(p.y())) continue;
    lo = std::min(lo, p.y());
    hi = std::max(hi, p.y());
  }
  hi = std::max(hi, extra);
  if (!(hi - lo > 1e-12)) hi = lo + 1.0;
  const double pad = 0.06 * (hi - lo);
  return {lo < 0.0 ? lo - pad : lo, hi > 0.0 ? hi + pad : hi};
}

}  // namespace

bool ComputeTimeSeriesLayout(const PlotOptions& o, TimeSeriesLayout* layout,
                             std::string* error, bool with_movers) {
  if (!o.Validate(error)) return false;
  const int panels = with_movers ? 5 : 4;  // the distance to the nearest mover is the fifth
  const double u = plot_internal::Unit(o);
  const int title = Px(kTitleBand, u), left = Px(kLeftMargin, u), right = Px(kRightMargin, u);
  const int bottom = Px(kBottomMargin, u), gap = Px(kGap, u);
  int panel_h = Px(kPanelAspect * 1600.0, u);
  if (o.height_px > 0) {
    panel_h = (o.height_px - title - bottom - (panels - 1) * gap) / panels;
    if (panel_h < 60) {
      *error = "plot: height_px = " + std::to_string(o.height_px) + " leaves " +
               std::to_string(panel_h) + " px per time-series panel; use 0 (auto) or more";
      return false;
    }
  }
  layout->width_px = o.width_px;
  layout->height_px =
      o.height_px > 0 ? o.height_px : title + panels * panel_h + (panels - 1) * gap + bottom;
  layout->title = {0, 0, o.width_px, title};
  layout->panels.clear();
  for (int i = 0; i < panels; ++i) {
    const int top = title + i * (panel_h + gap);
    layout->panels.push_back({left, top, o.width_px - right, top + panel_h});
  }
  return true;
}

bool RenderTimeSeriesPng(const sim::RunRecord& run, const PlotOptions& o,
                         std::vector<unsigned char>* png, std::string* error) {
  const std::size_t movers = static_cast<std::size_t>(std::max(0, run.mover_count));
  const bool with_movers =
      movers > 0 && run.mover_track.size() == run.trajectory.size() * movers;
  TimeSeriesLayout layout;
  if (!ComputeTimeSeriesLayout(o, &layout, error, with_movers)) return false;
  const int panels = static_cast<int>(layout.panels.size());
  const double u = plot_internal::Unit(o);

  double t_end = run.sim_time_s;
  if (!run.trajectory.empty()) t_end = std::max(t_end, run.trajectory.back().t);
  if (!run.cycles.empty()) t_end = std::max(t_end, run.cycles.back().t);
  if (!(t_end > 0.0) || !std::isfinite(t_end)) t_end = 1.0;

  Series v, w, clearance, nearest, planner;
  for (std::size_t i = 0; i < run.trajectory.size(); ++i) {
    const sim::TrajectorySample& s = run.trajectory[i];
    v.points.emplace_back(s.t, s.v);
    w.points.emplace_back(s.t, s.omega);
    clearance.points.emplace_back(s.t, s.clearance);
    if (with_movers) {
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < movers; ++k) d = std::min(d, run.mover_track[i * movers + k].distance);
      nearest.points.emplace_back(s.t, d);
    }
  }
  double max_us = 0.0;
  for (const auto& c : run.cycles) {
    if (std::isfinite(c.wall_us)) max_us = std::max(max_us, c.wall_us);
  }
  // Microseconds until a cycle takes a millisecond, then milliseconds.
  const bool in_ms = max_us >= 1000.0;
  for (const auto& c : run.cycles) {
    planner.points.emplace_back(c.t, in_ms ? c.wall_us / 1000.0 : c.wall_us);
  }
  planner.as_points = true;

  std::vector<std::string> labels = {"linear speed [m/s]", "angular speed [rad/s]", "clearance [m]"};
  std::vector<Series*> series = {&v, &w, &clearance};
  // Which panel shows a distance with a danger line: (threshold, its label format).
  std::vector<double> danger = {0.0, 0.0, run.danger_distance_m};
  std::vector<const char*> danger_label = {"", "", "d_safe = %.2f m"};
  if (with_movers) {
    labels.push_back("nearest mover [m]");
    series.push_back(&nearest);
    danger.push_back(kMoverDangerRadius);
    danger_label.push_back("danger radius = %.2f m");
  }
  labels.push_back(in_ms ? "planner time [ms]" : "planner time [\u00b5s]");
  series.push_back(&planner);
  danger.push_back(0.0);
  danger_label.push_back("");

  Scene scene(layout.width_px, layout.height_px, plot_colors::kBackground);
  const double t_step = plot_internal::NiceStep(t_end, 10);
  for (int i = 0; i < panels; ++i) {
    const PixelRect& f = layout.panels[i];
    const Range r = DataRange(series[i]->points, danger[i]);
    auto to_px = [&](double t, double val) {
      return Vec2(f.left + f.width() * (t / t_end),
                  f.bottom - f.height() * ((val - r.lo) / (r.hi - r.lo)));
    };
    // Grid, ticks and labels.
    const double v_step = plot_internal::NiceStep(r.hi - r.lo, 5);
    for (double t = 0.0; t <= t_end + 1e-9 * t_end; t += t_step) {
      // Only the bottom panel's ticks are labelled.
      plot_internal::DrawXGridTick(scene, f, to_px(t, 0.0).x(),
                                   i == panels - 1 ? plot_internal::FormatTick(t, t_step) : "", u);
    }
    for (double val = std::ceil(r.lo / v_step) * v_step; val <= r.hi + 1e-9 * v_step;
         val += v_step) {
      // The zero line darker than the grid.
      plot_internal::DrawYGridTick(
          scene, f, to_px(0.0, val).y(), plot_internal::FormatTick(val, v_step),
          std::fabs(val) < 1e-9 * v_step ? Rgb{150, 150, 150} : plot_internal::kGrid, u);
    }
    plot_internal::DrawYAxisTitle(scene, f, labels[i], u);

    scene.SetClip(f);
    if (danger[i] > 0.0) {
      // The danger zone: clearance at or below MRPB's d_safe, a mover within its radius.
      const double y = to_px(0.0, danger[i]).y();
      scene.Rect(f.left, y, f.right, to_px(0.0, r.lo).y(), WithAlpha(plot_colors::kTruePath, 0.10));
      scene.DashedPolyline({{f.left + 0.0, y}, {f.right + 0.0, y}}, 2.0 * u, 10.0 * u, 6.0 * u,
                           Opaque(plot_colors::kTruePath));
    }
    std::vector<Vec2> px;
    for (const Vec2& p : series[i]->points) {
      if (std::isfinite(p.x()) && std::isfinite(p.y())) px.push_back(to_px(p.x(), p.y()));
    }
    if (series[i]->as_points) {
      for (const Vec2& p : px) scene.Disc(p, 2.6 * u, WithAlpha(plot_colors::kOdometry, 0.8));
    } else {
      std::vector<Vec2> kept;
      for (std::size_t k = 0; k < px.size(); ++k) {
        if (kept.empty() || (px[k] - kept.back()).norm() >= 0.75 || k + 1 == px.size()) {
          kept.push_back(px[k]);
        }
      }
      scene.Polyline(kept, 2.6 * u, Opaque(plot_colors::kOdometry));
    }
    scene.ClearClip();
    if (danger[i] > 0.0) {
      scene.Text({plot_internal::Format(danger_label[i], danger[i]),
                  {f.right - 10.0 * u, to_px(0.0, danger[i]).y() - 8.0 * u},
                  plot_internal::kTickSize * u, plot_colors::kTruePath, HAlign::kRight,
                  VAlign::kBaseline, false});
    }
    if (run.contacts.count > 0 && run.contacts.first_time >= 0.0) {
      const double x = to_px(run.contacts.first_time, 0.0).x();
      scene.Segment({x, f.top + 0.0}, {x, f.bottom + 0.0}, 2.0 * u, Opaque({0, 0, 0}));
      if (i == 0) {
        scene.Text({"first contact", {x + 6.0 * u, f.top + 6.0 * u}, plot_internal::kTickSize * u,
                    plot_colors::kText, HAlign::kLeft, VAlign::kTop, false});
      }
    }
    scene.RectOutline(f.left, f.top, f.right, f.bottom, 1.4 * u, Opaque(plot_internal::kFrame));
  }
  const PixelRect& last = layout.panels.back();
  plot_internal::DrawXAxisTitle(scene, last, "time [s]", u);
  const std::string title =
      o.title ? *o.title
              : run.scenario + "  \u00b7  " + run.planner + "  \u00b7  " +
                    sim::ToString(run.outcome) + "  \u00b7  " +
                    plot_internal::Format("%.1f s", run.sim_time_s) + "  \u00b7  per-cycle signals";
  scene.Text({title, {0.5 * layout.width_px, layout.title.bottom - 20.0 * u},
              plot_internal::kTitleSize * u, plot_colors::kText, HAlign::kCenter,
              VAlign::kBaseline, false});

  return plot_internal::RenderPng(scene, o.supersample, o.rasterizer, png, error);
}

}  // namespace depbench::report
