#include "sim/occupancy_map.h"

#include <png.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "planners/error.h"

namespace depbench::sim {
namespace {

using planners::Fail;
using planners::Vec2;

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The largest image file read, bytes: a P2 file of kMaxMapSide^2 pixels at "255 " each.
constexpr std::size_t kMaxImageBytes = std::size_t(kMaxMapSide) * kMaxMapSide * 4 + 4096;

bool ReadBytes(const std::string& path, std::string* bytes, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Fail(error, path + ": cannot open the map image (" + std::strerror(errno) + ")");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) return Fail(error, path + ": cannot read the map image (not a regular file)");
  if (static_cast<std::size_t>(size) > kMaxImageBytes) {
    return Fail(error, path + ": the map image is " + std::to_string(size) +
                           " bytes (allowed: at most " + std::to_string(kMaxImageBytes) + ")");
  }
  in.seekg(0);
  bytes->resize(static_cast<std::size_t>(size));
  in.read(bytes->data(), size);
  if (in.gcount() != size) return Fail(error, path + ": cannot read the map image");
  return true;
}

bool CheckSide(const std::string& path, long long w, long long h, std::string* error) {
  if (w < 1 || h < 1 || w > kMaxMapSide || h > kMaxMapSide) {
    return Fail(error, path + ": the map image is " + std::to_string(w) + " x " +
                           std::to_string(h) + " pixels (allowed: 1 to " +
                           std::to_string(kMaxMapSide) + " on each side)");
  }
  return true;
}

// PGM header and pixels (netpbm's format: whitespace-separated fields, '#' comments).
class PgmReader {
 public:
  PgmReader(const std::string& path, const std::string& bytes) : path_(path), b_(bytes) {}

  bool Read(MapImage* image, std::string* error) {
    const bool ascii = b_[1] == '2';
    pos_ = 2;
    long long w = 0, h = 0, maxval = 0;
    if (!Field(&w, "width", error) || !Field(&h, "height", error) ||
        !Field(&maxval, "maxval", error)) {
      return false;
    }
    if (!CheckSide(path_, w, h, error)) return false;
    if (maxval < 1 || maxval > 255) {
      return Fail(error, path_ + ": PGM maxval " + std::to_string(maxval) +
                             " (allowed: 1 to 255, 8-bit images)");
    }
    const std::size_t n = std::size_t(w) * std::size_t(h);
    image->width = int(w);
    image->height = int(h);
    image->channels = 1;
    image->pixels.assign(n, 0);
    if (!ascii) {
      ++pos_;  // the single whitespace byte after maxval
      if (b_.size() < pos_ + n) {
        return Fail(error, path_ + ": truncated PGM data: " + std::to_string(w) + " x " +
                               std::to_string(h) + " needs " + std::to_string(n) +
                               " pixel bytes, the file has " +
                               std::to_string(b_.size() > pos_ ? b_.size() - pos_ : 0));
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      long long v = 0;
      if (ascii) {
        if (!Number(&v)) {
          return Fail(error, path_ + ": truncated PGM data: " + std::to_string(n) +
                                 " pixel values needed, found " + std::to_string(i));
        }
        if (v > maxval) {
          return Fail(error, path_ + ": PGM pixel " + std::to_string(i) + " is " +
                                 std::to_string(v) + " (allowed: 0 to maxval " +
                                 std::to_string(maxval) + ")");
        }
      } else {
        v = static_cast<unsigned char>(b_[pos_ + i]);
        if (v > maxval) {
          return Fail(error, path_ + ": PGM pixel " + std::to_string(i) + " is " +
                                 std::to_string(v) + " (allowed: 0 to maxval " +
                                 std::to_string(maxval) + ")");
        }
      }
      // Scaled to 0-255 as map_server sees an 8-bit image (exact when maxval is 255).
      image->pixels[i] = static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);
    }
    return true;
  }

 private:
  void SkipSpace() {
    while (pos_ < b_.size()) {
      const char c = b_[pos_];
      if (c == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n') ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
        ++pos_;
      } else {
        return;
      }
    }
  }

  bool Number(long long* out) {
    SkipSpace();
    const std::size_t start = pos_;
    long long v = 0;
    while (pos_ < b_.size() && b_[pos_] >= '0' && b_[pos_] <= '9' && pos_ - start < 9) {
      v = v * 10 + (b_[pos_] - '0');
      ++pos_;
    }
    if (pos_ == start) return false;
    if (pos_ < b_.size() && b_[pos_] >= '0' && b_[pos_] <= '9') return false;  // too long
    *out = v;
    return true;
  }

  bool Field(long long* out, const char* name, std::string* error) {
    if (!Number(out)) {
      return Fail(error, path_ + ": bad PGM header: " + name +
                             " missing or not a whole number of up to 9 digits");
    }
    return true;
  }

  const std::string& path_;
  const std::string& b_;
  std::size_t pos_ = 0;
};

bool ReadPng(const std::string& path, const std::string& bytes, MapImage* image,
             std::string* error) {
  png_image info{};
  info.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&info, bytes.data(), bytes.size())) {
    const std::string why = info.message;
    png_image_free(&info);
    return Fail(error, path + ": bad PNG (truncated or corrupt): " + why);
  }
  if (!CheckSide(path, info.width, info.height, error)) {
    png_image_free(&info);
    return false;
  }
  // Keep the file's colour and alpha, 8 bits per channel, so the channels average as
  // map_server averages them (not a luminance).
  const bool color = (info.format & PNG_FORMAT_FLAG_COLOR) != 0;
  const bool alpha = (info.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  info.format = color ? (alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB)
                      : (alpha ? PNG_FORMAT_GA : PNG_FORMAT_GRAY);
  image->width = int(info.width);
  image->height = int(info.height);
  image->channels = int(PNG_IMAGE_PIXEL_CHANNELS(info.format));
  image->pixels.assign(PNG_IMAGE_SIZE(info), 0);
  if (!png_image_finish_read(&info, nullptr, image->pixels.data(), 0, nullptr)) {
    const std::string why = info.message;
    png_image_free(&info);
    return Fail(error, path + ": bad PNG (truncated or corrupt): " + why);
  }
  png_image_free(&info);
  return true;
}

}  // namespace

bool MapConfig::Validate(std::string* error) const {
  if (image.empty()) return Fail(error, "world.map.image: missing (the map image, PGM or PNG)");
  if (!(resolution >= 0.01 && resolution <= 100.0)) {
    return Fail(error, "world.map.resolution: must be a number in [0.01, 100] m (a cell edge; "
                       "0.01 m is Box2D's smallest obstacle), got " + Num(resolution));
  }
  for (const double v : {origin.x, origin.y}) {
    if (!(std::abs(v) <= 1000.0)) {
      return Fail(error, "world.map.origin: x and y must be in [-1000, 1000] m, got " + Num(v));
    }
  }
  if (!(std::abs(origin.theta) <= 6.283185307179586)) {
    return Fail(error, "world.map.origin: yaw must be in [-6.283185307179586, "
                       "6.283185307179586] rad, got " + Num(origin.theta));
  }
  if (!(occupied_thresh >= 0.0 && occupied_thresh <= 1.0)) {
    return Fail(error, "world.map.occupied_thresh: must be a number in [0, 1], got " +
                           Num(occupied_thresh));
  }
  if (!(free_thresh >= 0.0 && free_thresh < occupied_thresh)) {
    return Fail(error, "world.map.free_thresh: must be a number in [0, occupied_thresh = " +
                           Num(occupied_thresh) + "), got " + Num(free_thresh));
  }
  return true;
}

bool ReadMapImage(const std::string& path, MapImage* image, std::string* error) {
  std::string bytes;
  if (!ReadBytes(path, &bytes, error)) return false;
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5')) {
    return PgmReader(path, bytes).Read(image, error);
  }
  if (bytes.size() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0) {
    return ReadPng(path, bytes, image, error);
  }
  std::string magic;
  for (std::size_t i = 0; i < std::min<std::size_t>(2, bytes.size()); ++i) {
    const unsigned char c = static_cast<unsigned char>(bytes[i]);
    if (c >= 0x20 && c < 0x7f) {
      magic += char(c);
    } else {
      static const char* hex = "0123456789abcdef";
      magic += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
  }
  return Fail(error, path + ": bad magic '" + magic +
                         "': not a PGM (P2, P5) or PNG image (allowed: .pgm or .png)");
}

bool ClassifyCells(const MapImage& image, const MapConfig& config,
                   std::vector<std::uint8_t>* occupied, std::string* error) {
  const int w = image.width, h = image.height, n = image.channels;
  const bool has_alpha = n == 2 || n == 4;
  // map_server averages the colour channels; raw mode and opaque images average all of them.
  const int avg_channels = (config.mode == MapMode::kRaw || !has_alpha) ? n : n - 1;
  const bool unknown_blocks = config.unknown == MapUnknown::kObstacle;
  occupied->assign(std::size_t(w) * std::size_t(h), 0);
  for (int row = 0; row < h; ++row) {
    const int y = h - 1 - row;  // the image's top row is the map's highest
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = &image.pixels[(std::size_t(row) * w + x) * n];
      int sum = 0;
      for (int k = 0; k < avg_channels; ++k) sum += p[k];
      double avg = double(sum) / avg_channels;
      const int alpha = has_alpha ? p[n - 1] : 255;
      if (config.negate) avg = 255.0 - avg;
      bool blocked = false;
      if (config.mode == MapMode::kRaw) {
        // The value is the cell's occupancy in percent; 255 is map_server's unknown (-1).
        const double v = avg;
        if (v == 255.0) {
          blocked = unknown_blocks;
        } else if (v <= 100.0 && v == std::floor(v)) {
          blocked = v > 100.0 * config.occupied_thresh;
        } else {
          return Fail(error, config.image + ": pixel (" + std::to_string(x) + ", " +
                                 std::to_string(row) + ") has raw value " + Num(v) +
                                 " (allowed in mode raw: 0 to 100 percent, or 255 unknown)");
        }
      } else {
        const double occ = (255.0 - avg) / 255.0;
        if (occ > config.occupied_thresh) {
          blocked = true;
        } else if (occ < config.free_thresh) {
          blocked = false;
        } else if (config.mode == MapMode::kTrinary || alpha < 1) {
          blocked = unknown_blocks;
        } else {
          blocked = false;  // scale: a graded cell below the occupied threshold is driveable
        }
      }
      (*occupied)[std::size_t(y) * w + x] = blocked ? 1 : 0;
    }
  }
  return true;
}

std::vector<CellRect> MergeCells(std::vector<std::uint8_t>& occupied, int width, int height) {
  std::vector<CellRect> out;
  auto at = [&](int x, int y) -> std::uint8_t& { return occupied[std::size_t(y) * width + x]; };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (!at(x, y)) continue;
      int x1 = x + 1;
      while (x1 < width && at(x1, y)) ++x1;
      int y1 = y + 1;
      while (y1 < height) {
        bool full = true;
        for (int i = x; i < x1 && full; ++i) full = at(i, y1) != 0;
        if (!full) break;
        ++y1;
      }
      for (int j = y; j < y1; ++j) {
        for (int i = x; i < x1; ++i) at(i, j) = 0;
      }
      out.push_back(CellRect{x, y, x1, y1});
      x = x1 - 1;
    }
  }
  return out;
}

Vec2 GridMap::RectCenter(const CellRect& r) const {
  const double res = config.resolution;
  const Vec2 local(0.5 * (r.x0 + r.x1) * res, 0.5 * (r.y0 + r.y1) * res);
  const double c = std::cos(config.origin.theta), s = std::sin(config.origin.theta);
  return config.origin.position() + Vec2(c * local.x() - s * local.y(), s * local.x() + c * local.y());
}

Vec2 GridMap::RectSize(const CellRect& r) const {
  return Vec2((r.x1 - r.x0) * config.resolution, (r.y1 - r.y0) * config.resolution);
}

std::vector<Vec2> GridMap::Corners() const {
  const double c = std::cos(config.origin.theta), s = std::sin(config.origin.theta);
  const double wx = width * config.resolution, hy = height * config.resolution;
  std::vector<Vec2> out;
  for (const Vec2& l : {Vec2(0, 0), Vec2(wx, 0), Vec2(wx, hy), Vec2(0, hy)}) {
    out.push_back(config.origin.position() + Vec2(c * l.x() - s * l.y(), s * l.x() + c * l.y()));
  }
  return out;
}

bool LoadGridMap(const MapConfig& config, GridMap* out, std::string* error) {
  MapImage image;
  if (!ReadMapImage(config.image, &image, error)) return false;
  std::vector<std::uint8_t> occupied;
  if (!ClassifyCells(image, config, &occupied, error)) return false;
  GridMap map;
  map.config = config;
  map.width = image.width;
  map.height = image.height;
  map.rects = MergeCells(occupied, image.width, image.height);
  *out = std::move(map);
  return true;
}

}  // namespace depbench::sim
