// PNG encoding with libpng's simplified API: 8-bit RGB, and no tIME, tEXt or other chunk
// that could vary between runs, so the same pixels give the same bytes.
#include <png.h>

#include "report/atomic_file.h"
#include "report/plot/internal/canvas.h"
#include "report/plot/plot.h"

namespace depbench::report {
namespace plot_internal {

bool EncodePng(const Image& image, std::vector<unsigned char>* png, std::string* error) {
  png_image info{};
  info.version = PNG_IMAGE_VERSION;
  info.width = static_cast<png_uint_32>(image.width);
  info.height = static_cast<png_uint_32>(image.height);
  info.format = PNG_FORMAT_RGB;
  const png_int_32 stride = image.width * 3;
  png_alloc_size_t size = 0;
  // First call sizes the output, the second writes it.
  if (!png_image_write_to_memory(&info, nullptr, &size, 0, image.rgb.data(), stride, nullptr)) {
    *error = std::string("plot: PNG encoding failed: ") + info.message;
    png_image_free(&info);
    return false;
  }
  png->resize(size);
  if (!png_image_write_to_memory(&info, png->data(), &size, 0, image.rgb.data(), stride,
                                 nullptr)) {
    *error = std::string("plot: PNG encoding failed: ") + info.message;
    png_image_free(&info);
    return false;
  }
  png->resize(size);
  png_image_free(&info);
  return true;
}

}  // namespace plot_internal

bool WritePngFile(const std::string& path, const std::vector<unsigned char>& png,
                  std::string* error) {
  return WriteFileAtomic(
      path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), error);
}

}  // namespace depbench::report
