#include "render/image.hpp"

// libstb ships the compiled implementations of stb_image and stb_image_write
// (nm -D libstb.so lists stbi_write_png and stbi_load), so only the declarations are used here.
#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>

namespace ssfsrvm::render {

namespace {

struct Bounds {
  int x0, y0, x1, y1;  // half-open
  [[nodiscard]] long long count() const {
    return static_cast<long long>(x1 - x0) * static_cast<long long>(y1 - y0);
  }
};

Bounds clampRegion(const Image& img, PixelRect r) {
  Bounds b{};
  b.x0 = std::clamp(r.x, 0, img.width);
  b.y0 = std::clamp(r.y, 0, img.height);
  b.x1 = r.w < 0 ? img.width : std::clamp(r.x + r.w, b.x0, img.width);
  b.y1 = r.h < 0 ? img.height : std::clamp(r.y + r.h, b.y0, img.height);
  return b;
}

std::size_t offsetOf(const Image& img, int x, int y) {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) +
          static_cast<std::size_t>(x)) * 4u;
}

int maxRgbDifference(const std::uint8_t* p, const std::uint8_t* q) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{p[c]} - int{q[c]}));
  return d;
}

}  // namespace

Image::Image(int w, int h, Rgba8 fill) : width(w), height(h) {
  if (w < 0 || h < 0) throw std::invalid_argument("Image: negative size");
  rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4u);
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = fill.r;
    rgba[i + 1] = fill.g;
    rgba[i + 2] = fill.b;
    rgba[i + 3] = fill.a;
  }
}

Rgba8 Image::at(int x, int y) const {
  const std::uint8_t* p = rgba.data() + offsetOf(*this, x, y);
  return Rgba8{p[0], p[1], p[2], p[3]};
}

void Image::set(int x, int y, Rgba8 c) {
  std::uint8_t* p = rgba.data() + offsetOf(*this, x, y);
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
  p[3] = c.a;
}

void flipRows(Image& image) {
  const std::size_t stride = static_cast<std::size_t>(image.width) * 4u;
  std::vector<std::uint8_t> tmp(stride);
  for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom) {
    std::uint8_t* a = image.rgba.data() + static_cast<std::size_t>(top) * stride;
    std::uint8_t* b = image.rgba.data() + static_cast<std::size_t>(bottom) * stride;
    std::memcpy(tmp.data(), a, stride);
    std::memcpy(a, b, stride);
    std::memcpy(b, tmp.data(), stride);
  }
}

void writePng(const Image& image, const std::string& path) {
  if (image.empty() || image.rgba.size() != static_cast<std::size_t>(image.width) *
                                                static_cast<std::size_t>(image.height) * 4u) {
    throw std::invalid_argument("writePng: empty or inconsistent image");
  }
  const int ok = stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(),
                                image.width * 4);
  if (ok == 0) throw std::runtime_error("writePng: cannot write '" + path + "'");
}

Image readPng(const std::string& path) {
  int w = 0;
  int h = 0;
  int channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (data == nullptr) {
    const char* why = stbi_failure_reason();
    throw std::runtime_error("readPng: cannot read '" + path + "'" +
                             (why != nullptr ? std::string(": ") + why : std::string{}));
  }
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4u);
  stbi_image_free(data);
  return img;
}

Rgba8 mostFrequentColour(const Image& image, PixelRect region) {
  const Bounds b = clampRegion(image, region);
  std::map<std::uint32_t, std::pair<long long, long long>> counts;  // colour -> (count, first index)
  long long index = 0;
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x, ++index) {
      const std::uint8_t* p = image.rgba.data() + offsetOf(image, x, y);
      const std::uint32_t key = (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) |
                                (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
      auto [it, inserted] = counts.try_emplace(key, 0, index);
      ++it->second.first;
    }
  }
  std::uint32_t best = 0;
  long long bestCount = -1;
  long long bestFirst = 0;
  for (const auto& [key, cf] : counts) {
    if (cf.first > bestCount || (cf.first == bestCount && cf.second < bestFirst)) {
      best = key;
      bestCount = cf.first;
      bestFirst = cf.second;
    }
  }
  return Rgba8{static_cast<std::uint8_t>(best >> 24), static_cast<std::uint8_t>(best >> 16),
               static_cast<std::uint8_t>(best >> 8), static_cast<std::uint8_t>(best)};
}

double fractionDiffering(const Image& image, Rgba8 reference, int tolerance, PixelRect region) {
  const Bounds b = clampRegion(image, region);
  if (b.count() == 0) return 0.0;
  const std::uint8_t ref[4] = {reference.r, reference.g, reference.b, reference.a};
  long long n = 0;
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      if (maxRgbDifference(image.rgba.data() + offsetOf(image, x, y), ref) > tolerance) ++n;
    }
  }
  return static_cast<double>(n) / static_cast<double>(b.count());
}

double fractionDiffering(const Image& a, const Image& c, int tolerance, PixelRect region) {
  if (a.width != c.width || a.height != c.height) {
    throw std::invalid_argument("fractionDiffering: images differ in size");
  }
  const Bounds b = clampRegion(a, region);
  if (b.count() == 0) return 0.0;
  long long n = 0;
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      const std::size_t o = offsetOf(a, x, y);
      if (maxRgbDifference(a.rgba.data() + o, c.rgba.data() + o) > tolerance) ++n;
    }
  }
  return static_cast<double>(n) / static_cast<double>(b.count());
}

std::array<double, 4> channelStdDev(const Image& image, PixelRect region) {
  const Bounds b = clampRegion(image, region);
  std::array<double, 4> sd{};
  if (b.count() == 0) return sd;
  std::array<double, 4> sum{};
  std::array<double, 4> sum2{};
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      const std::uint8_t* p = image.rgba.data() + offsetOf(image, x, y);
      for (std::size_t c = 0; c < 4; ++c) {
        const double v = p[c];
        sum[c] += v;
        sum2[c] += v * v;
      }
    }
  }
  const auto n = static_cast<double>(b.count());
  for (std::size_t c = 0; c < 4; ++c) {
    const double mean = sum[c] / n;
    sd[c] = std::sqrt(std::max(0.0, sum2[c] / n - mean * mean));
  }
  return sd;
}

}  // namespace ssfsrvm::render
