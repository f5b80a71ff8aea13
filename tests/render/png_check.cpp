// ssfsrvm_png_check FILE.png [--width W] [--height H] [--min-fraction F] [--tolerance T] [--has x,y,w,h,r,g,b]...
// Exit 0 when the PNG exists, has the expected size and is not blank: at least F (default 0.2)
// of its pixels differ from its most frequent colour, and its colours vary; every --has rectangle
// holds at least 20 pixels within T (default 40) of the colour r,g,b in every channel (a panel's
// typical colour is drawn there).
#include "render/image.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE.png [--width W] [--height H] [--min-fraction F] [--tolerance T] [--has x,y,w,h,r,g,b]\n", argv[0]);
    return 2;
  }
  int width = -1;
  int height = -1;
  double minFraction = 0.2;
  int tolerance = 40;
  struct Has { int x, y, w, h, r, g, b; };
  std::vector<Has> has;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--width") width = std::atoi(argv[i + 1]);
    else if (a == "--height") height = std::atoi(argv[i + 1]);
    else if (a == "--min-fraction") minFraction = std::atof(argv[i + 1]);
    else if (a == "--tolerance") tolerance = std::atoi(argv[i + 1]);
    else if (a == "--has") {
      Has h{};
      if (std::sscanf(argv[i + 1], "%d,%d,%d,%d,%d,%d,%d", &h.x, &h.y, &h.w, &h.h, &h.r, &h.g, &h.b) != 7) return 2;
      has.push_back(h);
    }
    else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  try {
    const ssfsrvm::render::Image img = ssfsrvm::render::readPng(argv[1]);
    const ssfsrvm::render::Rgba8 bg = ssfsrvm::render::mostFrequentColour(img);
    const double fraction = ssfsrvm::render::fractionDiffering(img, bg, 10);
    const auto sd = ssfsrvm::render::channelStdDev(img);
    std::printf("%s: %dx%d, background %u,%u,%u, %.1f %% of pixels differ, std dev %.1f %.1f %.1f\n", argv[1],
                img.width, img.height, bg.r, bg.g, bg.b, 100.0 * fraction, sd[0], sd[1], sd[2]);
    if ((width > 0 && img.width != width) || (height > 0 && img.height != height)) {
      std::fprintf(stderr, "unexpected size, wanted %dx%d\n", width, height);
      return 1;
    }
    if (fraction < minFraction || sd[0] + sd[1] + sd[2] < 15.0) {
      std::fprintf(stderr, "the image looks blank\n");
      return 1;
    }
    for (const Has& h : has) {
      int n = 0;
      for (int y = h.y; y < std::min(img.height, h.y + h.h); ++y)
        for (int x = h.x; x < std::min(img.width, h.x + h.w); ++x) {
          const auto p = img.at(x, y);
          if (std::abs(p.r - h.r) <= tolerance && std::abs(p.g - h.g) <= tolerance && std::abs(p.b - h.b) <= tolerance) ++n;
        }
      std::printf("  region %d,%d %dx%d: %d pixels within %d of %d,%d,%d\n", h.x, h.y, h.w, h.h, n, tolerance, h.r, h.g, h.b);
      if (n < 20) {
        std::fprintf(stderr, "expected colour %d,%d,%d missing in region %d,%d %dx%d\n", h.r, h.g, h.b, h.x, h.y, h.w, h.h);
        return 1;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
