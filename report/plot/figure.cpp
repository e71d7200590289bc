#include "report/plot/internal/figure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace depbench::report {

Rgb Viridis(double u) {
  // Nine samples of matplotlib's viridis at u = 0, 1/8, ..., 1, interpolated linearly.
  static constexpr std::array<std::array<int, 3>, 9> kStops = {{{68, 1, 84},
                                                               {71, 44, 122},
                                                               {59, 81, 139},
                                                               {44, 113, 142},
                                                               {33, 144, 141},
                                                               {39, 173, 129},
                                                               {92, 200, 99},
                                                               {170, 220, 50},
                                                               {253, 231, 37}}};
  if (!std::isfinite(u)) u = 0.0;
  u = std::clamp(u, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(u));
  const double f = u - i;
  auto mix = [&](int c) {
    return static_cast<std::uint8_t>(
        std::lround(kStops[i][c] + f * (kStops[i + 1][c] - kStops[i][c])));
  };
  return {mix(0), mix(1), mix(2)};
}

bool PlotOptions::Validate(std::string* error) const {
  auto fail = [&](const std::string& m) {
    *error = "plot options: " + m;
    return false;
  };
  // Below 800 px the 18 px design tick labels would fall under 9 px.
  if (width_px < 800 || width_px > 8000) {
    return fail("width_px = " + std::to_string(width_px) + ", allowed 800 to 8000");
  }
  if (height_px != 0 && (height_px < 300 || height_px > 16000)) {
    return fail("height_px = " + std::to_string(height_px) + ", allowed 0 (auto) or 300 to 16000");
  }
  if (supersample < 1 || supersample > 4) {
    return fail("supersample = " + std::to_string(supersample) + ", allowed 1 to 4");
  }
  if (!std::isfinite(footprint_every_s) || footprint_every_s < 0.0) {
    return fail("footprint_every_s = " + std::to_string(footprint_every_s) +
                ", allowed a finite value >= 0 (0 = no footprints)");
  }
  if (view) {
    const auto& [lo, hi] = *view;
    if (!planners::IsFinite(lo) || !planners::IsFinite(hi) || !(lo.x() < hi.x()) ||
        !(lo.y() < hi.y())) {
      return fail("view: must be finite with min below max in x and in y");
    }
  }
  if (comparison_columns < 0 || comparison_columns > 8) {
    return fail("comparison_columns = " + std::to_string(comparison_columns) +
                ", allowed 0 (auto) to 8");
  }
  return true;
}

namespace plot_internal {

double NiceStep(double range, int max_ticks) {
  if (!(range > 0.0) || !std::isfinite(range)) return 1.0;
  const double raw = range / std::max(1, max_ticks);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw * (1.0 - 1e-9)) return m * p;
  }
  return 10.0 * p;
}

std::string Format(const char* fmt, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

std::string FormatTick(double value, double step) {
  int decimals = 0;
  while (decimals < 6 && std::fabs(step * std::pow(10.0, decimals) -
                                   std::round(step * std::pow(10.0, decimals))) > 1e-6) {
    ++decimals;
  }
  if (std::fabs(value) < 0.5 * step * 1e-6) value = 0.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  if (s.size() > 1 && s[0] == '-' && std::all_of(s.begin() + 1, s.end(), [](char c) {
        return c == '0' || c == '.';
      })) {
    s.erase(0, 1);
  }
  // A true minus sign reads better than a hyphen in tick labels.
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

void DrawCollisionMarker(Scene& scene, const Vec2& c, double u) {
  const double r = 10.0 * u;
  scene.Disc(c, r, Opaque(plot_colors::kCollision));
  scene.Ring(c, r, 2.0 * u, Opaque({0, 0, 0}));
  const double k = 0.55 * r;
  scene.Segment(c + Vec2(-k, -k), c + Vec2(k, k), 2.4 * u, Opaque({0, 0, 0}));
  scene.Segment(c + Vec2(-k, k), c + Vec2(k, -k), 2.4 * u, Opaque({0, 0, 0}));
}

void DrawGoalMarker(Scene& scene, const Vec2& c, double u) {
  const double r = 13.0 * u, ri = r - 2.8 * u;
  scene.ConvexPolygon({c + Vec2(r, 0), c + Vec2(0, r), c + Vec2(-r, 0), c + Vec2(0, -r)},
                      Opaque({0, 0, 0}));
  scene.ConvexPolygon({c + Vec2(ri, 0), c + Vec2(0, ri), c + Vec2(-ri, 0), c + Vec2(0, -ri)},
                      Opaque(plot_colors::kGoal));
}

double DrawLegend(Scene& scene, double x, double y, double u,
                  const std::vector<LegendEntry>& entries) {
  const double row = 34.0 * u, sw = 44.0 * u;
  for (const LegendEntry& e : entries) {
    const double cy = y + 0.5 * row;
    const Vec2 mid(x + 0.5 * sw, cy);
    switch (e.swatch) {
      case Swatch::kLine:
        scene.Segment({x, cy}, {x + sw, cy}, 3.5 * u, Opaque(e.color));
        break;
      case Swatch::kDashed:
        scene.DashedPolyline({{x, cy}, {x + sw, cy}}, 2.5 * u, 10.0 * u, 6.0 * u, Opaque(e.color));
        break;
      case Swatch::kDisc:
        scene.Disc(mid, 5.0 * u, WithAlpha(e.color, 0.85));
        break;
      case Swatch::kStart:
        scene.Disc(mid, 10.0 * u, Opaque({0, 0, 0}));
        scene.Disc(mid, 7.8 * u, Opaque(e.color));
        break;
      case Swatch::kDiamond:
        DrawGoalMarker(scene, mid, u);
        break;
      case Swatch::kSquare:
        scene.Rect(x + 8.0 * u, cy - 10.0 * u, x + sw - 8.0 * u, cy + 10.0 * u, Opaque(e.color));
        break;
      case Swatch::kFootprint:
      case Swatch::kContactFootprint: {
        const double x0 = x + 10.0 * u, x1 = x + sw - 10.0 * u, y0 = cy - 11.0 * u,
                     y1 = cy + 11.0 * u;
        if (e.swatch == Swatch::kContactFootprint) {
          scene.Rect(x0, y0, x1, y1, WithAlpha(plot_colors::kCollision, 0.55));
        } else {
          scene.Rect(x0, y0, x1, y1, WithAlpha({0, 0, 0}, 0.05));
        }
        scene.ThinPolyline({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, 1.6 * u,
                           WithAlpha({30, 30, 30}, 0.7), true);
        break;
      }
      case Swatch::kCollision:
        DrawCollisionMarker(scene, mid, u);
        break;
      case Swatch::kFadingLine:
        for (int i = 0; i < 4; ++i) {
          scene.Segment({x + sw * i / 4.0, cy}, {x + sw * (i + 1) / 4.0, cy}, 3.0 * u,
                        WithAlpha(e.color, 0.15 + 0.7 * i / 3.0));
        }
        break;
      case Swatch::kMoverShape:
        scene.Disc(mid, 11.0 * u, WithAlpha(e.color, 0.35));
        scene.Ring(mid, 11.0 * u, 2.2 * u, Opaque(e.color));
        break;
      case Swatch::kViridisDots:
        for (int i = 0; i < 4; ++i) {
          const Vec2 p(x + (5.5 + 11.0 * i) * u, cy);
          scene.Disc(p, 4.6 * u, Opaque({40, 40, 40}));
          scene.Disc(p, 3.6 * u, Opaque(Viridis(i / 3.0)));
        }
        break;
    }
    scene.Text({e.label, {x + sw + 12.0 * u, cy}, kLegendSize * u, plot_colors::kText,
                HAlign::kLeft, VAlign::kMiddle, false});
    y += row;
  }
  return y;
}

void DrawColorBar(Scene& scene, double x, double y, double w, double h, double t0, double t1,
                  const std::string& label, double u) {
  scene.Text({label, {x, y}, kLegendSize * u, plot_colors::kText, HAlign::kLeft, VAlign::kTop,
              false});
  const double top = y + 34.0 * u;
  const int steps = std::max(1, static_cast<int>(h));
  for (int i = 0; i < steps; ++i) {  // one band per pixel row, bottom = t0
    const double v0 = top + h * i / steps, v1 = top + h * (i + 1) / steps;
    scene.Rect(x, v0, x + w, v1, Opaque(Viridis(1.0 - (i + 0.5) / steps)));
  }
  scene.RectOutline(x, top, x + w, top + h, 1.2 * u, Opaque(kFrame));
  if (!(t1 > t0)) t1 = t0 + 1.0;
  const double step = NiceStep(t1 - t0, 5);
  for (double t = std::ceil(t0 / step) * step; t <= t1 + 1e-9 * step; t += step) {
    const double py = top + h * (1.0 - (t - t0) / (t1 - t0));
    scene.Segment({x + w, py}, {x + w + 7.0 * u, py}, 1.2 * u, Opaque(kFrame));
    scene.Text({FormatTick(t, step), {x + w + 11.0 * u, py}, kTickSize * u, plot_colors::kText,
                HAlign::kLeft, VAlign::kMiddle, false});
  }
}

void DrawXGridTick(Scene& scene, const PixelRect& f, double x, const std::string& label,
                   double unit) {
  const double u = unit;
  scene.Segment({x, f.top + 0.0}, {x, f.bottom + 0.0}, 1.0 * u, Opaque(kGrid));
  scene.Segment({x, f.bottom + 0.0}, {x, f.bottom + 7.0 * u}, 1.4 * u, Opaque(kFrame));
  if (label.empty()) return;
  scene.Text({label, {x, f.bottom + 11.0 * u}, kTickSize * u, plot_colors::kText,
              HAlign::kCenter, VAlign::kTop, false});
}

void DrawYGridTick(Scene& scene, const PixelRect& f, double y, const std::string& label,
                   Rgb grid, double unit) {
  const double u = unit;
  scene.Segment({f.left + 0.0, y}, {f.right + 0.0, y}, 1.0 * u, Opaque(grid));
  scene.Segment({f.left - 7.0 * u, y}, {f.left + 0.0, y}, 1.4 * u, Opaque(kFrame));
  scene.Text({label, {f.left - 11.0 * u, y}, kTickSize * u, plot_colors::kText, HAlign::kRight,
              VAlign::kMiddle, false});
}

void DrawXAxisTitle(Scene& scene, const PixelRect& f, const std::string& title, double unit) {
  scene.Text({title, {0.5 * (f.left + f.right), f.bottom + 48.0 * unit}, kLabelSize * unit,
              plot_colors::kText, HAlign::kCenter, VAlign::kTop, false});
}

void DrawYAxisTitle(Scene& scene, const PixelRect& f, const std::string& title, double unit) {
  scene.Text({title, {f.left - 84.0 * unit, 0.5 * (f.top + f.bottom)}, kLabelSize * unit,
              plot_colors::kText, HAlign::kCenter, VAlign::kBaseline, true});
}

bool RenderPng(const Scene& scene, int supersample, Rasterizer rasterizer,
               std::vector<unsigned char>* png, std::string* error) {
  thread_local Image image;  // reused: its buffer keeps its pages
  if (!scene.Render(supersample, rasterizer, &image, error)) return false;
  return EncodePng(image, png, error);
}

}  // namespace plot_internal
}  // namespace depbench::report
