// PNG encoding with libpng: 8-bit RGB, and no tIME, tEXt or other chunk that could vary
// between runs, so the same pixels give the same bytes (zlib is deterministic for a given
// level, strategy and window).
//
// zlib level 2 and the "Up" row filter (docs/plots.md, "PNG encoding"): a plot is mostly flat
// areas and straight lines, so a row minus the row above is mostly zeros, which the fast
// levels compress nearly as well as the slow ones. Against libpng's defaults (level 6, a
// filter chosen per row by trying all five) it encodes about 4x faster for files about 1.2x
// larger.
#include <png.h>

#include <csetjmp>

#include "report/atomic_file.h"
#include "report/plot/internal/canvas.h"
#include "report/plot/plot.h"

namespace depbench::report {
namespace plot_internal {
namespace {

void Append(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}

void NoFlush(png_structp) {}

// libpng reports an error by longjmp after this returns; the message is kept for the caller.
void OnError(png_structp png, png_const_charp message) {
  auto* text = static_cast<std::string*>(png_get_error_ptr(png));
  if (text) *text = message ? message : "unknown libpng error";
}

void OnWarning(png_structp, png_const_charp) {}

}  // namespace

bool EncodePng(const Image& image, std::vector<unsigned char>* png, std::string* error) {
  png->clear();
  // Plots compress to under a tenth of their pixels' bytes; reserving that avoids growing
  // (and copying) the output at every chunk.
  png->reserve(static_cast<std::size_t>(image.width) * image.height * 3 / 10 + 4096);
  std::string message;
  png_structp write = png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, OnError, OnWarning);
  png_infop info = write ? png_create_info_struct(write) : nullptr;
  if (write == nullptr || info == nullptr) {
    png_destroy_write_struct(&write, &info);
    *error = "plot: PNG encoding failed: out of memory";
    return false;
  }
  // Nothing with a destructor is created between here and the end of libpng's calls, so a
  // longjmp back here skips no cleanup.
  if (setjmp(png_jmpbuf(write))) {
    png_destroy_write_struct(&write, &info);
    *error = "plot: PNG encoding failed: " + message;
    return false;
  }
  png_set_write_fn(write, png, Append, NoFlush);
  png_set_IHDR(write, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(write, kPngZlibLevel);
  png_set_filter(write, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(write, info);
  const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y) {
    png_write_row(write, image.rgb.data() + stride * static_cast<std::size_t>(y));
  }
  png_write_end(write, info);
  png_destroy_write_struct(&write, &info);
  return true;
}

}  // namespace plot_internal

bool WritePngFile(const std::string& path, const std::vector<unsigned char>& png,
                  std::string* error) {
  return WriteFileAtomic(
      path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), error);
}

}  // namespace depbench::report
