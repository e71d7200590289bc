// Scene building of report/plot, and the OSMesa geometry pass: triangles -> OSMesa (llvmpipe)
// -> box filter, used when PlotOptions::rasterizer asks for it (the built-in pass is
// raster.cpp). OSMesa is loaded at its first picture (internal/gl_api.h), so processes that
// draw with the built-in rasteriser never map it.
#include "report/plot/internal/canvas.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>

#include "report/plot/internal/gl_api.h"

namespace depbench::report::plot_internal {
namespace {

// One OSMesa context for the process, reused under a mutex: Mesa's OSMesa front end keeps
// global state and contexts are current per thread, so renders are serialised; and creating
// a context plus a fresh supersampled buffer (70 MB at 1600 x 1200 x 9 samples) per picture
// cost more than drawing it (page faults). The text pass and PNG encoding run outside the
// lock. Every piece of GL state we use is set on each render, so reuse cannot leak state.
struct GlCache {
  std::mutex mutex;
  OSMesaContext ctx = nullptr;
  // Left uninitialised and never copied when it grows: glClear writes every byte before
  // anything reads it, and zero-filling (then copying) 60-75 MB cost more than drawing.
  std::unique_ptr<std::uint8_t[]> buffer;
  std::size_t capacity = 0;
};

GlCache& Gl() {
  static GlCache* cache = new GlCache;  // never destroyed: renders may run during exit
  return *cache;
}

// Segments for a circle of `radius` px: chords at most about 1 px long (in final pixels,
// so supersampled edges stay round), at least 16.
int CircleSegments(double radius) {
  const double n = std::ceil(2.0 * std::numbers::pi * radius / 1.0);
  return static_cast<int>(std::clamp(n, 16.0, 256.0));
}

Vec2 Perp(const Vec2& d) { return Vec2(-d.y(), d.x()); }

// Vertices a stroke can drop: those within 0.05 px of the segment that replaces them (a fifth
// of a sample at supersample 4, so coverage barely changes), checked against every dropped
// vertex, at most 32 in a row. Paths come in at about 1 px spacing, each vertex a round join
// of 16+ triangles: straight and gently curved stretches were most of a picture's triangles.
std::vector<Vec2> Simplified(const std::vector<Vec2>& p) {
  constexpr double kTolerance = 0.05;
  constexpr std::size_t kMaxDropped = 32;
  if (p.size() <= 2) return p;
  std::vector<Vec2> out{p[0]};
  std::size_t anchor = 0;
  for (std::size_t j = 2; j < p.size(); ++j) {
    const Vec2 a = p[anchor], d = p[j] - a;
    const double len2 = d.squaredNorm();
    bool ok = j - anchor - 1 <= kMaxDropped && len2 > 1e-18 && std::isfinite(len2);
    for (std::size_t k = anchor + 1; ok && k < j; ++k) {
      const Vec2 e = p[k] - a;
      const double along = e.dot(d);
      const double across = d.x() * e.y() - d.y() * e.x();
      ok = along >= 0.0 && along <= len2 && across * across <= kTolerance * kTolerance * len2;
    }
    if (!ok) {
      out.push_back(p[j - 1]);
      anchor = j - 1;
    }
  }
  out.push_back(p.back());
  return out;
}

}  // namespace

// The vertex buffers of the last Scene of this thread, reused with their capacity: growing
// fresh ones for every picture (copies and page faults) was a tenth of a picture's time.
namespace {
struct VertexPool {
  std::vector<double> xy;
  std::vector<std::uint8_t> rgba;
};
thread_local VertexPool vertex_pool;
}  // namespace

Scene::Scene(int width_px, int height_px, Rgb background)
    : width_(width_px), height_(height_px), background_(background),
      xy_(std::move(vertex_pool.xy)), rgba_(std::move(vertex_pool.rgba)) {
  xy_.clear();
  rgba_.clear();
  batches_.push_back(Batch{});
}

Scene::~Scene() {
  if (xy_.capacity() > vertex_pool.xy.capacity()) vertex_pool.xy = std::move(xy_);
  if (rgba_.capacity() > vertex_pool.rgba.capacity()) vertex_pool.rgba = std::move(rgba_);
}

Scene::Batch& Scene::Current() { return batches_.back(); }

void Scene::SetClip(const PixelRect& rect) {
  Batch b;
  b.first = xy_.size() / 2;
  b.clipped = true;
  b.clip = rect;
  batches_.push_back(b);
}

void Scene::ClearClip() {
  Batch b;
  b.first = xy_.size() / 2;
  batches_.push_back(b);
}

void Scene::Vertex(const Vec2& p, Rgba c) {
  xy_.push_back(p.x());
  xy_.push_back(p.y());
  rgba_.push_back(c.r);
  rgba_.push_back(c.g);
  rgba_.push_back(c.b);
  rgba_.push_back(c.a);
  ++Current().count;
}

void Scene::Triangle(const Vec2& a, const Vec2& b, const Vec2& c, Rgba color) {
  if (!planners::IsFinite(a) || !planners::IsFinite(b) || !planners::IsFinite(c)) return;
  Vertex(a, color);
  Vertex(b, color);
  Vertex(c, color);
}

void Scene::Rect(double x0, double y0, double x1, double y1, Rgba color) {
  Triangle({x0, y0}, {x1, y0}, {x1, y1}, color);
  Triangle({x0, y0}, {x1, y1}, {x0, y1}, color);
}

void Scene::RectOutline(double x0, double y0, double x1, double y1, double w, Rgba color) {
  const double h = 0.5 * w;
  Rect(x0 - h, y0 - h, x1 + h, y0 + h, color);
  Rect(x0 - h, y1 - h, x1 + h, y1 + h, color);
  Rect(x0 - h, y0 + h, x0 + h, y1 - h, color);
  Rect(x1 - h, y0 + h, x1 + h, y1 - h, color);
}

void Scene::ConvexPolygon(const std::vector<Vec2>& points, Rgba color) {
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    Triangle(points[0], points[i], points[i + 1], color);
  }
}

void Scene::Disc(const Vec2& center, double radius, Rgba color) {
  const int n = CircleSegments(radius);
  Vec2 prev = center + Vec2(radius, 0.0);
  for (int i = 1; i <= n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    const Vec2 p = center + radius * Vec2(std::cos(a), std::sin(a));
    Triangle(center, prev, p, color);
    prev = p;
  }
}

void Scene::Ring(const Vec2& center, double radius, double w, Rgba color) {
  const int n = CircleSegments(radius + 0.5 * w);
  const double ri = std::max(0.0, radius - 0.5 * w), ro = radius + 0.5 * w;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / n, a1 = 2.0 * std::numbers::pi * (i + 1) / n;
    const Vec2 u0(std::cos(a0), std::sin(a0)), u1(std::cos(a1), std::sin(a1));
    Triangle(center + ri * u0, center + ro * u0, center + ro * u1, color);
    Triangle(center + ri * u0, center + ro * u1, center + ri * u1, color);
  }
}

void Scene::Segment(const Vec2& a, const Vec2& b, double w, Rgba color) {
  const Vec2 d = b - a;
  const double len = d.norm();
  if (!(len > 1e-9)) return;
  const Vec2 n = Perp(d / len) * (0.5 * w);
  Triangle(a + n, b + n, b - n, color);
  Triangle(a + n, b - n, a - n, color);
}

void Scene::Polyline(const std::vector<Vec2>& input, double w, Rgba color, bool closed) {
  const std::vector<Vec2> points = closed ? input : Simplified(input);
  const std::size_t n = points.size();
  if (n < 2) return;
  for (std::size_t i = 0; i + 1 < n; ++i) Segment(points[i], points[i + 1], w, color);
  if (closed) Segment(points[n - 1], points[0], w, color);
  const std::size_t first = closed ? 0 : 1, last = closed ? n : n - 1;
  for (std::size_t i = first; i < last; ++i) Disc(points[i], 0.5 * w, color);
}

void Scene::ThinPolyline(const std::vector<Vec2>& points, double w, Rgba color, bool closed) {
  const std::size_t n = points.size();
  if (n < 2) return;
  // Each edge is shortened by half the width at both ends and the corners are filled by
  // one square per vertex, so no pixel is covered twice (translucent strokes stay even).
  const double h = 0.5 * w;
  for (std::size_t i = 0; i < n; ++i) {
    if (!closed && i + 1 == n) break;
    const Vec2 a = points[i], b = points[(i + 1) % n];
    const Vec2 d = b - a;
    const double len = d.norm();
    if (len <= w) continue;
    const Vec2 u = d / len;
    Segment(a + h * u, b - h * u, w, color);
  }
  for (std::size_t i = 0; i < n; ++i) Rect(points[i].x() - h, points[i].y() - h,
                                           points[i].x() + h, points[i].y() + h, color);
}

void Scene::DashedPolyline(const std::vector<Vec2>& input, double w, double on, double off,
                           Rgba color) {
  const std::vector<Vec2> points = Simplified(input);
  const double period = on + off;
  double phase = 0.0;  // distance into the current period, [0, period)
  std::vector<Vec2> dash;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 a = points[i], b = points[i + 1];
    const double len = (b - a).norm();
    if (!(len > 0.0) || !std::isfinite(len)) continue;
    double s = 0.0;
    while (s < len) {
      const bool drawing = phase < on;
      const double remaining = (drawing ? on : period) - phase;
      if (drawing && dash.empty()) dash.push_back(a + (b - a) * (s / len));
      if (len - s < remaining) {  // the segment ends inside this dash or gap
        phase += len - s;
        s = len;
        if (drawing) dash.push_back(b);
      } else {  // the dash or gap ends inside this segment
        s += remaining;
        if (drawing) {
          dash.push_back(a + (b - a) * (s / len));
          Polyline(dash, w, color);
          dash.clear();
        }
        phase = drawing ? on : 0.0;
      }
    }
  }
  if (dash.size() >= 2) Polyline(dash, w, color);
}

void Scene::Arrow(const Vec2& tail, const Vec2& tip, double w, double head, Rgba color) {
  const Vec2 d = tip - tail;
  const double len = d.norm();
  if (!(len > 1e-9)) return;
  const Vec2 u = d / len;
  const double hl = std::min(head, len);
  Segment(tail, tip - 0.8 * hl * u, w, color);
  const Vec2 base = tip - hl * u;
  Triangle(tip, base + Perp(u) * (0.45 * hl), base - Perp(u) * (0.45 * hl), color);
}

bool Scene::Render(int ss, Rasterizer rasterizer, Image* out, std::string* error) const {
  if (rasterizer == Rasterizer::kOsMesa) {
    if (!RasterizeOsMesa(ss, out, error)) return false;
  } else {
    RasterizeBuiltIn(ss, out);
  }
  return DrawTexts(texts_, out, error);
}

bool Scene::RasterizeOsMesa(int ss, Image* out, std::string* error) const {
  const int w = width_ * ss, h = height_ * ss;
  out->width = width_;
  out->height = height_;
  out->rgb.assign(static_cast<std::size_t>(width_) * height_ * 3, 0);
  GlCache& gl = Gl();
  std::lock_guard<std::mutex> lock(gl.mutex);
  const GlApi* api = LoadGlApi(error);
  if (api == nullptr) return false;
  if (gl.ctx == nullptr) {
    gl.ctx = api->CreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (gl.ctx == nullptr) {
      *error = "plot: OSMesaCreateContextExt failed (no software OpenGL?)";
      return false;
    }
  }
  const std::size_t bytes = static_cast<std::size_t>(w) * h * 4;
  if (bytes > gl.capacity) {
    gl.buffer.reset();  // the old one goes first: the two never coexist
    gl.buffer.reset(new std::uint8_t[bytes]);
    gl.capacity = bytes;
  }
  if (!api->MakeCurrent(gl.ctx, gl.buffer.get(), GL_UNSIGNED_BYTE, w, h)) {
    *error = "plot: OSMesaMakeCurrent failed for " + std::to_string(w) + " x " +
             std::to_string(h) + " px (supersampled); lower width_px or supersample";
    return false;
  }
  // Rows top first, so image row y is buffer row y.
  api->PixelStore(OSMESA_Y_UP, 0);
  api->Viewport(0, 0, w, h);
  api->MatrixMode(GL_PROJECTION);
  api->LoadIdentity();
  api->Ortho(0.0, w, h, 0.0, -1.0, 1.0);
  api->MatrixMode(GL_MODELVIEW);
  api->LoadIdentity();
  api->Disable(GL_DEPTH_TEST);
  api->Disable(GL_DITHER);  // dithering would add position-dependent noise to blends
  api->Enable(GL_BLEND);
  api->BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  api->Disable(GL_SCISSOR_TEST);
  api->ClearColor(background_.r / 255.0f, background_.g / 255.0f, background_.b / 255.0f, 1.0f);
  api->Clear(GL_COLOR_BUFFER_BIT);

  std::vector<float> xy(xy_.size());
  for (std::size_t i = 0; i < xy_.size(); ++i) xy[i] = static_cast<float>(xy_[i] * ss);
  api->EnableClientState(GL_VERTEX_ARRAY);
  api->EnableClientState(GL_COLOR_ARRAY);
  api->VertexPointer(2, GL_FLOAT, 0, xy.data());
  api->ColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba_.data());
  for (const Batch& b : batches_) {
    if (b.count == 0) continue;
    if (b.clipped) {
      api->Enable(GL_SCISSOR_TEST);
      // GL's scissor origin is the bottom-left corner of the window.
      api->Scissor(b.clip.left * ss, h - b.clip.bottom * ss, b.clip.width() * ss,
                   b.clip.height() * ss);
    } else {
      api->Disable(GL_SCISSOR_TEST);
    }
    api->DrawArrays(GL_TRIANGLES, static_cast<GLint>(b.first), static_cast<GLsizei>(b.count));
  }
  api->Finish();
  api->DisableClientState(GL_VERTEX_ARRAY);
  api->DisableClientState(GL_COLOR_ARRAY);
  const GLenum gl_error = api->GetError();
  if (gl_error != GL_NO_ERROR) {
    *error = "plot: OpenGL error " + std::to_string(gl_error);
    return false;
  }
  const std::uint8_t* buffer = gl.buffer.get();

  // Box filter: the mean of ss x ss samples, rounded to nearest.
  const unsigned n = static_cast<unsigned>(ss * ss);
  std::vector<unsigned> row_sum(static_cast<std::size_t>(width_) * 3);
  for (int y = 0; y < height_; ++y) {
    std::fill(row_sum.begin(), row_sum.end(), 0u);
    for (int sy = 0; sy < ss; ++sy) {
      const std::uint8_t* src = buffer + static_cast<std::size_t>(y * ss + sy) * w * 4;
      for (int x = 0; x < width_; ++x) {
        unsigned* acc = &row_sum[static_cast<std::size_t>(x) * 3];
        for (int sx = 0; sx < ss; ++sx) {
          const std::uint8_t* p = src + static_cast<std::size_t>(x * ss + sx) * 4;
          acc[0] += p[0];
          acc[1] += p[1];
          acc[2] += p[2];
        }
      }
    }
    std::uint8_t* dst = out->rgb.data() + static_cast<std::size_t>(y) * width_ * 3;
    for (std::size_t i = 0; i < row_sum.size(); ++i) {
      dst[i] = static_cast<std::uint8_t>((row_sum[i] + n / 2) / n);
    }
  }
  return true;
}

}  // namespace depbench::report::plot_internal
