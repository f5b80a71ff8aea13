#pragma once
// RGBA8 images, PNG input/output and the pixel statistics the render tests use.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ssfsrvm::render {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

/// 8-bit RGBA, rows stored top-down (row 0 is the top of the picture), no row padding.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

  Image() = default;
  Image(int w, int h, Rgba8 fill = {});

  [[nodiscard]] bool empty() const { return width <= 0 || height <= 0; }
  [[nodiscard]] Rgba8 at(int x, int y) const;
  void set(int x, int y, Rgba8 c);
};

/// A pixel rectangle; a negative width/height means "to the right/bottom edge".
struct PixelRect {
  int x = 0, y = 0, w = -1, h = -1;
};

/// Reverses the row order in place (glReadPixels returns bottom-up rows).
void flipRows(Image& image);

/// Writes an 8-bit RGBA PNG. Throws std::runtime_error on failure.
void writePng(const Image& image, const std::string& path);

/// Reads any image stb_image understands as RGBA8. Throws std::runtime_error on failure.
Image readPng(const std::string& path);

/// The colour that occurs most often inside `region` (ties: the first one met, row-major).
Rgba8 mostFrequentColour(const Image& image, PixelRect region = {});

/// Fraction of pixels in `region` whose largest RGB channel difference from `reference`
/// exceeds `tolerance`.
double fractionDiffering(const Image& image, Rgba8 reference, int tolerance = 8,
                         PixelRect region = {});

/// Fraction of pixels in `region` where two equally sized images differ by more than
/// `tolerance` in some RGB channel. Throws std::invalid_argument on a size mismatch.
double fractionDiffering(const Image& a, const Image& b, int tolerance = 8, PixelRect region = {});

/// Per-channel standard deviation (R, G, B, A) over `region`, in 0..255 units.
std::array<double, 4> channelStdDev(const Image& image, PixelRect region = {});

}  // namespace ssfsrvm::render
