// Built-in geometry pass of report/plot: the scene's flat-coloured triangles rasterised at
// ss x ss samples per pixel and box-filtered down, in bands of rows so the supersampled
// samples of a band stay in cache (docs/plots.md, "Rasteriser"). It follows OpenGL's rules
// for what OSMesa drew before: a sample is covered when its centre is inside the triangle
// (left and top edges inclusive, right and bottom exclusive), scissor rectangles clip, and
// each sample is blended with (alpha, 1 - alpha) in submission order. Plain integer and
// double arithmetic, no threads: the same scene gives the same bytes on every machine.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "report/plot/internal/canvas.h"

namespace depbench::report::plot_internal {
namespace {

// Final rows per band: 8 rows at ss = 3 are 24 sample rows, 460 KB at 1600 px, about an L2.
constexpr int kBandRows = 8;

struct Point {
  double x;
  double y;
};

struct Tri {
  Point v[3];        // supersampled pixels, sorted by y (then x)
  std::uint8_t rgba[4];
  int row0, row1;    // sample rows [row0, row1) whose centres lie in the y range (clipped)
  int col0, col1;    // sample columns allowed by the clip
};

// x of the edge p -> q (p above q) at height y. Every triangle sharing the edge has the same
// p and q (sorted the same way), so neighbours get the same x and share no sample.
inline double EdgeX(const Point& p, const Point& q, double y) {
  return p.x + (y - p.y) * (q.x - p.x) / (q.y - p.y);
}

// First integer i with i + 0.5 >= x, clamped into [lo, hi].
inline int FirstCentreAtOrAfter(double x, int lo, int hi) {
  const double c = std::ceil(x - 0.5);
  if (!(c > lo)) return lo;  // also NaN
  if (c > hi) return hi;
  return static_cast<int>(c);
}

inline bool Before(const Point& a, const Point& b) {
  return a.y < b.y || (a.y == b.y && a.x < b.x);
}

}  // namespace

void Scene::RasterizeBuiltIn(int ss, Image* out) const {
  const int ws = width_ * ss, hs = height_ * ss;
  const int band_rows = kBandRows * ss;
  const int bands = (height_ + kBandRows - 1) / kBandRows;

  // Kept per thread between pictures: fresh buffers of this size cost more in page faults
  // than the drawing (perf).
  thread_local std::vector<Tri> tris;
  thread_local std::vector<std::uint32_t> bin_start, bin_index;
  thread_local std::vector<std::uint32_t> band;
  thread_local std::vector<std::uint16_t> column_sum;

  // Triangle setup once; then binned by band, in submission order within each band.
  tris.clear();
  for (const Batch& b : batches_) {
    int clip_c0 = 0, clip_c1 = ws, clip_r0 = 0, clip_r1 = hs;
    if (b.clipped) {
      clip_c0 = std::clamp(b.clip.left * ss, 0, ws);
      clip_c1 = std::clamp(b.clip.right * ss, 0, ws);
      clip_r0 = std::clamp(b.clip.top * ss, 0, hs);
      clip_r1 = std::clamp(b.clip.bottom * ss, 0, hs);
    }
    if (clip_c0 >= clip_c1 || clip_r0 >= clip_r1) continue;
    for (std::size_t k = b.first; k + 3 <= b.first + b.count; k += 3) {
      Tri t;
      for (int i = 0; i < 3; ++i) {
        t.v[i] = {xy_[2 * (k + i)] * ss, xy_[2 * (k + i) + 1] * ss};
      }
      if (Before(t.v[1], t.v[0])) std::swap(t.v[0], t.v[1]);
      if (Before(t.v[2], t.v[1])) std::swap(t.v[1], t.v[2]);
      if (Before(t.v[1], t.v[0])) std::swap(t.v[0], t.v[1]);
      const double area = (t.v[1].x - t.v[0].x) * (t.v[2].y - t.v[0].y) -
                          (t.v[2].x - t.v[0].x) * (t.v[1].y - t.v[0].y);
      if (!(area != 0.0) || !std::isfinite(area)) continue;  // empty, or not finite
      std::memcpy(t.rgba, &rgba_[4 * k], 4);
      if (t.rgba[3] == 0) continue;
      t.row0 = FirstCentreAtOrAfter(t.v[0].y, clip_r0, clip_r1);
      t.row1 = FirstCentreAtOrAfter(t.v[2].y, clip_r0, clip_r1);
      const double xmin = std::min({t.v[0].x, t.v[1].x, t.v[2].x});
      const double xmax = std::max({t.v[0].x, t.v[1].x, t.v[2].x});
      t.col0 = FirstCentreAtOrAfter(xmin, clip_c0, clip_c1);
      t.col1 = FirstCentreAtOrAfter(xmax, clip_c0, clip_c1);
      if (t.row0 >= t.row1 || t.col0 >= t.col1) continue;
      tris.push_back(t);
    }
  }
  bin_start.assign(static_cast<std::size_t>(bands) + 1, 0);
  for (const Tri& t : tris) {
    for (int bi = t.row0 / band_rows; bi <= (t.row1 - 1) / band_rows; ++bi) {
      ++bin_start[static_cast<std::size_t>(bi) + 1];
    }
  }
  for (std::size_t bi = 1; bi < bin_start.size(); ++bi) bin_start[bi] += bin_start[bi - 1];
  bin_index.resize(bin_start.back());
  {
    std::vector<std::uint32_t> fill(bin_start.begin(), bin_start.end() - 1);
    for (std::size_t i = 0; i < tris.size(); ++i) {
      for (int bi = tris[i].row0 / band_rows; bi <= (tris[i].row1 - 1) / band_rows; ++bi) {
        bin_index[fill[static_cast<std::size_t>(bi)]++] = static_cast<std::uint32_t>(i);
      }
    }
  }

  // Samples as RGBX bytes, so an opaque span is a fill of 32-bit words.
  std::uint32_t background_word = 0;
  {
    const std::uint8_t bg[4] = {background_.r, background_.g, background_.b, 255};
    std::memcpy(&background_word, bg, 4);
  }
  band.resize(static_cast<std::size_t>(ws) * band_rows);
  column_sum.resize(static_cast<std::size_t>(ws) * 4);
  // (sum + n / 2) / n for every possible sum: a runtime divisor is a hardware division per
  // channel, which was the box filter's largest cost.
  const unsigned n = static_cast<unsigned>(ss * ss);
  std::vector<std::uint8_t> mean(255u * n + 1u);
  for (unsigned sum = 0; sum < mean.size(); ++sum) {
    mean[sum] = static_cast<std::uint8_t>((sum + n / 2) / n);
  }
  out->width = width_;
  out->height = height_;
  out->rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);  // every byte written below

  for (int bi = 0; bi < bands; ++bi) {
    const int r_begin = bi * band_rows, r_end = std::min(hs, r_begin + band_rows);
    std::fill(band.begin(), band.begin() + static_cast<std::ptrdiff_t>(r_end - r_begin) * ws,
              background_word);
    for (std::uint32_t j = bin_start[static_cast<std::size_t>(bi)];
         j < bin_start[static_cast<std::size_t>(bi) + 1]; ++j) {
      const Tri& t = tris[bin_index[j]];
      std::uint32_t word;
      std::memcpy(&word, t.rgba, 4);
      const unsigned a = t.rgba[3], ia = 255u - a;
      const unsigned cr = t.rgba[0] * a + 127u, cg = t.rgba[1] * a + 127u,
                     cb = t.rgba[2] * a + 127u;
      const int r0 = std::max(t.row0, r_begin), r1 = std::min(t.row1, r_end);
      for (int r = r0; r < r1; ++r) {
        const double yc = r + 0.5;
        const double xa = EdgeX(t.v[0], t.v[2], yc);
        const double xb = yc < t.v[1].y ? EdgeX(t.v[0], t.v[1], yc) : EdgeX(t.v[1], t.v[2], yc);
        const int c0 = FirstCentreAtOrAfter(std::min(xa, xb), t.col0, t.col1);
        const int c1 = FirstCentreAtOrAfter(std::max(xa, xb), t.col0, t.col1);
        if (c0 >= c1) continue;
        std::uint32_t* row = band.data() + static_cast<std::size_t>(r - r_begin) * ws;
        if (a == 255) {
          std::fill(row + c0, row + c1, word);
        } else {
          auto* p = reinterpret_cast<std::uint8_t*>(row + c0);
          for (int c = c0; c < c1; ++c, p += 4) {
            p[0] = static_cast<std::uint8_t>((cr + p[0] * ia) / 255u);
            p[1] = static_cast<std::uint8_t>((cg + p[1] * ia) / 255u);
            p[2] = static_cast<std::uint8_t>((cb + p[2] * ia) / 255u);
          }
        }
      }
    }
    // Box filter: the mean of ss x ss samples, rounded to nearest.
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(band.data());
    const std::size_t row_bytes = static_cast<std::size_t>(ws) * 4;
    for (int y = r_begin / ss; y < r_end / ss; ++y) {
      const std::uint8_t* src = bytes + static_cast<std::size_t>(y * ss - r_begin) * row_bytes;
      for (std::size_t i = 0; i < row_bytes; ++i) column_sum[i] = src[i];
      for (int sy = 1; sy < ss; ++sy) {
        src += row_bytes;
        for (std::size_t i = 0; i < row_bytes; ++i) {
          column_sum[i] = static_cast<std::uint16_t>(column_sum[i] + src[i]);
        }
      }
      std::uint8_t* dst = out->rgb.data() + static_cast<std::size_t>(y) * width_ * 3;
      const std::uint16_t* col = column_sum.data();
      for (int x = 0; x < width_; ++x, dst += 3) {
        unsigned s0 = 0, s1 = 0, s2 = 0;
        for (int sx = 0; sx < ss; ++sx, col += 4) {
          s0 += col[0];
          s1 += col[1];
          s2 += col[2];
        }
        dst[0] = mean[s0];
        dst[1] = mean[s1];
        dst[2] = mean[s2];
      }
    }
  }
}

}  // namespace depbench::report::plot_internal
