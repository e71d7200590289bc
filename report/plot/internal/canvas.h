// Internal drawing layer of report/plot: a Scene collects triangles (in final-picture pixel
// coordinates, y down) and text items; Render() rasterizes the triangles (raster.cpp, or
// OSMesa in canvas.cpp) at `supersample` times the size, box-filters them down and then draws
// the text with FreeType.
#pragma once

#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <string>
#include <vector>

#include "planners/geometry.h"
#include "report/plot/plot.h"

namespace depbench::report::plot_internal {

using planners::Vec2;

struct Rgba {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;
};

inline Rgba Opaque(Rgb c) { return {c.r, c.g, c.b, 255}; }
inline Rgba WithAlpha(Rgb c, double alpha) {
  return {c.r, c.g, c.b, static_cast<std::uint8_t>(alpha * 255.0 + 0.5)};
}

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kBaseline, kMiddle, kTop, kBottom };  // middle: half the cap height

struct TextItem {
  std::string utf8;
  Vec2 anchor = Vec2::Zero();  // final pixels
  double size_px = 18.0;       // em size
  Rgb color{0, 0, 0};
  HAlign h = HAlign::kLeft;
  VAlign v = VAlign::kBaseline;
  bool vertical = false;  // rotated 90 degrees counter-clockwise (reads bottom to top)
};

/// Leaves elements a resize adds uninitialised: the rasterisers write every byte of a
/// picture before anything reads it, and zeroing megabytes first was measurable.
template <class T>
struct UninitializedAllocator : std::allocator<T> {
  using std::allocator<T>::allocator;
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// An RGB picture, rows top to bottom.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t, UninitializedAllocator<std::uint8_t>> rgb;  // width * height * 3
  Rgb At(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

class Scene {
 public:
  Scene(int width_px, int height_px, Rgb background);
  /// Hands its vertex buffers to the next Scene of this thread (canvas.cpp).
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  /// Triangles after this call are clipped to `rect` (final pixels); ClearClip() ends it.
  void SetClip(const PixelRect& rect);
  void ClearClip();

  void Triangle(const Vec2& a, const Vec2& b, const Vec2& c, Rgba color);
  void Rect(double x0, double y0, double x1, double y1, Rgba color);
  void RectOutline(double x0, double y0, double x1, double y1, double width, Rgba color);
  /// A convex polygon, either winding.
  void ConvexPolygon(const std::vector<Vec2>& points, Rgba color);
  void Disc(const Vec2& center, double radius, Rgba color);
  void Ring(const Vec2& center, double radius, double width, Rgba color);
  /// A straight stroke with flat ends.
  void Segment(const Vec2& a, const Vec2& b, double width, Rgba color);
  /// A polyline with round joins (opaque colours only: joins overlap) and flat ends.
  void Polyline(const std::vector<Vec2>& points, double width, Rgba color, bool closed = false);
  /// A polyline that is translucent-safe: mitre-free strips without join discs.
  void ThinPolyline(const std::vector<Vec2>& points, double width, Rgba color, bool closed);
  /// Dashes of `on` px every `on + off` px along the polyline, the pattern running on across
  /// vertices.
  void DashedPolyline(const std::vector<Vec2>& points, double width, double on, double off,
                      Rgba color);
  /// An arrow from `tail` to `tip` with a filled head of length `head` px.
  void Arrow(const Vec2& tail, const Vec2& tip, double width, double head, Rgba color);

  void Text(TextItem item) { texts_.push_back(std::move(item)); }

  /// Rasterizes at `supersample` x the size, downsamples, draws the text.
  bool Render(int supersample, Rasterizer rasterizer, Image* out, std::string* error) const;

 private:
  struct Batch {
    std::size_t first = 0;  // vertex index
    std::size_t count = 0;
    bool clipped = false;
    PixelRect clip;
  };
  // The geometry and the box filter; Render() adds the text after it. OSMesa: a locked GL
  // section (canvas.cpp); built-in: raster.cpp, no lock.
  bool RasterizeOsMesa(int supersample, Image* out, std::string* error) const;
  void RasterizeBuiltIn(int supersample, Image* out) const;
  void Vertex(const Vec2& p, Rgba c);
  Batch& Current();

  int width_;
  int height_;
  Rgb background_;
  std::vector<double> xy_;  // final pixels, converted to the supersampled frame when drawn
  std::vector<std::uint8_t> rgba_;
  std::vector<Batch> batches_;
  std::vector<TextItem> texts_;
};

/// Advance width in pixels of `utf8` at `size_px`, for layout. False when the font cannot be
/// loaded.
bool MeasureText(const std::string& utf8, double size_px, double* width_px, std::string* error);

/// Draws `items` into `image` with the compiled-in font.
bool DrawTexts(const std::vector<TextItem>& items, Image* image, std::string* error);

/// zlib level of every PNG: 2 of 9, with the "Up" filter (png_io.cpp and docs/plots.md say why).
inline constexpr int kPngZlibLevel = 2;

/// PNG bytes of an RGB image: 8-bit RGB, no time or text chunks.
bool EncodePng(const Image& image, std::vector<unsigned char>* png, std::string* error);

}  // namespace depbench::report::plot_internal
