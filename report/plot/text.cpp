// Text pass of report/plot: FreeType glyphs blended into the downsampled picture, so text
// gets FreeType's own antialiasing and hinting instead of being supersampled with the
// geometry.
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <utility>

#include "report/plot/internal/canvas.h"

#ifndef DEPBENCH_FONT
#error "DEPBENCH_FONT (path of a TrueType font) must be defined by the build"
#endif

namespace depbench::report::plot_internal {
namespace {

std::vector<char32_t> DecodeUtf8(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = 0;
    char32_t cp = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c >> 5) == 0x6) {
      cp = c & 0x1Fu;
      extra = 1;
    } else if ((c >> 4) == 0xE) {
      cp = c & 0x0Fu;
      extra = 2;
    } else if ((c >> 3) == 0x1E) {
      cp = c & 0x07u;
      extra = 3;
    } else {
      out.push_back(0xFFFD);  // stray continuation byte
      ++i;
      continue;
    }
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      if (i + k >= s.size() || (static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) {
        ok = false;
        break;
      }
      cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3Fu);
    }
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

struct Glyph {
  int left = 0;  // bitmap offset from the pen, px (x right)
  int top = 0;   // bitmap top above the baseline, px
  int width = 0;
  int rows = 0;
  std::vector<std::uint8_t> alpha;
  long advance = 0;  // 26.6 px
  unsigned index = 0;
};

// A line of text rendered into a coverage mask: the pen starts at (origin_x, baseline).
struct Mask {
  int width = 0;
  int height = 0;
  int origin_x = 0;
  int baseline = 0;
  double advance = 0.0;  // px
  std::vector<std::uint8_t> alpha;
};

class Font {
 public:
  ~Font() {
    if (face_ != nullptr) FT_Done_Face(face_);
    if (library_ != nullptr) FT_Done_FreeType(library_);
  }

  bool Open(std::string* error) {
    if (FT_Init_FreeType(&library_) != 0) {
      *error = "plot: FreeType initialisation failed";
      return false;
    }
    if (FT_New_Face(library_, DEPBENCH_FONT, 0, &face_) != 0) {
      *error = std::string("plot: cannot load the font ") + DEPBENCH_FONT +
               " (set DEPBENCH_FONT in CMake to a TrueType file)";
      return false;
    }
    return true;
  }

  bool SetSize(unsigned px) {
    if (px == size_) return true;
    if (FT_Set_Pixel_Sizes(face_, 0, px) != 0) return false;
    size_ = px;
    return true;
  }

  const Glyph& Get(char32_t cp) {
    const auto key = std::make_pair(size_, cp);
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    Glyph g;
    g.index = FT_Get_Char_Index(face_, cp);
    // Light hinting: vertical snapping only, so letter spacing keeps the design's widths.
    if (FT_Load_Glyph(face_, g.index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
      const FT_GlyphSlot slot = face_->glyph;
      g.left = slot->bitmap_left;
      g.top = slot->bitmap_top;
      g.width = static_cast<int>(slot->bitmap.width);
      g.rows = static_cast<int>(slot->bitmap.rows);
      g.advance = slot->advance.x;
      g.alpha.resize(static_cast<std::size_t>(g.width) * g.rows);
      for (int r = 0; r < g.rows; ++r) {
        const unsigned char* src = slot->bitmap.buffer + r * slot->bitmap.pitch;
        std::copy(src, src + g.width, g.alpha.begin() + static_cast<std::ptrdiff_t>(r) * g.width);
      }
    }
    return cache_.emplace(key, std::move(g)).first->second;
  }

  long Kerning(unsigned left, unsigned right) const {
    if (!FT_HAS_KERNING(face_) || left == 0 || right == 0) return 0;
    FT_Vector k;
    if (FT_Get_Kerning(face_, left, right, FT_KERNING_DEFAULT, &k) != 0) return 0;
    return k.x;
  }

  int Ascender() const { return static_cast<int>(face_->size->metrics.ascender >> 6); }
  int Descender() const { return static_cast<int>(face_->size->metrics.descender >> 6); }

  Mask Render(const std::vector<char32_t>& text) {
    struct Placed {
      const Glyph* g;
      int x;
    };
    std::vector<Placed> placed;
    long pen = 0;
    unsigned prev = 0;
    int min_x = 0, max_x = 0, max_top = Ascender(), min_bottom = Descender();
    for (char32_t cp : text) {
      const Glyph& g = Get(cp);
      pen += Kerning(prev, g.index);
      const int x = static_cast<int>((pen + 32) >> 6) + g.left;
      placed.push_back({&g, x});
      min_x = std::min(min_x, x);
      max_x = std::max(max_x, x + g.width);
      max_top = std::max(max_top, g.top);
      min_bottom = std::min(min_bottom, g.top - g.rows);
      pen += g.advance;
      prev = g.index;
    }
    Mask m;
    m.advance = static_cast<double>(pen) / 64.0;
    max_x = std::max(max_x, static_cast<int>((pen + 63) >> 6));
    m.origin_x = -min_x;
    m.baseline = max_top;
    m.width = max_x - min_x;
    m.height = max_top - min_bottom;
    m.alpha.assign(static_cast<std::size_t>(std::max(0, m.width)) * std::max(0, m.height), 0);
    for (const Placed& p : placed) {
      for (int r = 0; r < p.g->rows; ++r) {
        const int my = m.baseline - p.g->top + r;
        for (int c = 0; c < p.g->width; ++c) {
          const int mx = m.origin_x + p.x + c;
          std::uint8_t& dst = m.alpha[static_cast<std::size_t>(my) * m.width + mx];
          dst = std::max(dst, p.g->alpha[static_cast<std::size_t>(r) * p.g->width + c]);
        }
      }
    }
    return m;
  }

  int CapHeight() { return Get(U'H').top; }

 private:
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
  unsigned size_ = 0;
  std::map<std::pair<unsigned, char32_t>, Glyph> cache_;
};

unsigned PixelSize(double size_px) {
  return static_cast<unsigned>(std::clamp(std::lround(size_px), 4L, 400L));
}

void Blend(Image* image, int x, int y, Rgb c, std::uint8_t a) {
  if (a == 0 || x < 0 || y < 0 || x >= image->width || y >= image->height) return;
  std::uint8_t* p = image->rgb.data() + (static_cast<std::size_t>(y) * image->width + x) * 3;
  const unsigned ia = 255u - a;
  p[0] = static_cast<std::uint8_t>((c.r * a + p[0] * ia + 127u) / 255u);
  p[1] = static_cast<std::uint8_t>((c.g * a + p[1] * ia + 127u) / 255u);
  p[2] = static_cast<std::uint8_t>((c.b * a + p[2] * ia + 127u) / 255u);
}

// One font per thread, kept for the thread's life with its glyph cache: opening the face
// and rendering every glyph again for each picture was a visible part of a picture's time.
// FreeType objects must not be shared between threads, hence one per thread.
Font* ThreadFont(std::string* error) {
  thread_local std::unique_ptr<Font> font;
  thread_local std::string open_error;
  if (font == nullptr && open_error.empty()) {
    auto f = std::make_unique<Font>();
    if (f->Open(&open_error)) font = std::move(f);
  }
  if (font == nullptr) *error = open_error;
  return font.get();
}

}  // namespace

bool MeasureText(const std::string& utf8, double size_px, double* width_px, std::string* error) {
  Font* font = ThreadFont(error);
  if (font == nullptr) return false;
  if (!font->SetSize(PixelSize(size_px))) {
    *error = "plot: font size not available";
    return false;
  }
  *width_px = font->Render(DecodeUtf8(utf8)).advance;
  return true;
}

bool DrawTexts(const std::vector<TextItem>& items, Image* image, std::string* error) {
  if (items.empty()) return true;
  Font* font_ptr = ThreadFont(error);
  if (font_ptr == nullptr) return false;
  Font& font = *font_ptr;
  for (const TextItem& item : items) {
    if (item.utf8.empty()) continue;
    if (!font.SetSize(PixelSize(item.size_px))) {
      *error = "plot: font size not available";
      return false;
    }
    const Mask m = font.Render(DecodeUtf8(item.utf8));
    double along = 0.0;  // pen start relative to the anchor, along the text
    if (item.h == HAlign::kCenter) along = -0.5 * m.advance;
    if (item.h == HAlign::kRight) along = -m.advance;
    double down = 0.0;  // baseline relative to the anchor, across the text (down positive)
    if (item.v == VAlign::kMiddle) down = 0.5 * font.CapHeight();
    if (item.v == VAlign::kTop) down = font.Ascender();
    if (item.v == VAlign::kBottom) down = font.Descender();
    if (!item.vertical) {
      const int pen_x = static_cast<int>(std::lround(item.anchor.x() + along));
      const int base_y = static_cast<int>(std::lround(item.anchor.y() + down));
      for (int my = 0; my < m.height; ++my) {
        for (int mx = 0; mx < m.width; ++mx) {
          Blend(image, pen_x + mx - m.origin_x, base_y + my - m.baseline, item.color,
                m.alpha[static_cast<std::size_t>(my) * m.width + mx]);
        }
      }
    } else {
      // Rotated 90 degrees counter-clockwise: text +x is picture -y, text down is picture +x.
      const int pen_y = static_cast<int>(std::lround(item.anchor.y() - along));
      const int base_x = static_cast<int>(std::lround(item.anchor.x() + down));
      for (int my = 0; my < m.height; ++my) {
        for (int mx = 0; mx < m.width; ++mx) {
          Blend(image, base_x + (my - m.baseline), pen_y - (mx - m.origin_x), item.color,
                m.alpha[static_cast<std::size_t>(my) * m.width + mx]);
        }
      }
    }
  }
  return true;
}

}  // namespace depbench::report::plot_internal
