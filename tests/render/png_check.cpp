// ssfsrvm_png_check FILE.png [--width W] [--height H] [--min-fraction F]
// Exit 0 when the PNG exists, has the expected size and is not blank: at least F (default 0.2)
// of its pixels differ from its most frequent colour, and its colours vary.
#include "render/image.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE.png [--width W] [--height H] [--min-fraction F]\n", argv[0]);
    return 2;
  }
  int width = -1;
  int height = -1;
  double minFraction = 0.2;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--width") width = std::atoi(argv[i + 1]);
    else if (a == "--height") height = std::atoi(argv[i + 1]);
    else if (a == "--min-fraction") minFraction = std::atof(argv[i + 1]);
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
