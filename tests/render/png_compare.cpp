// ssfsrvm_png_compare A.png B.png [--tolerance T] [--max-fraction F] [--ignore x,y,w,h]...
// Exit 0 when the images have the same size and at most F (default 0.002) of the pixels outside
// the ignored rectangles differ by more than T (default 8) in some channel.
#include "render/image.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  namespace sr = ssfsrvm::render;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s A.png B.png [--tolerance T] [--max-fraction F] [--ignore x,y,w,h]...\n", argv[0]);
    return 2;
  }
  int tol = 8;
  double maxFraction = 0.002;
  std::vector<sr::PixelRect> ignore;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--tolerance") tol = std::atoi(argv[i + 1]);
    else if (a == "--max-fraction") maxFraction = std::atof(argv[i + 1]);
    else if (a == "--ignore") {
      sr::PixelRect r;
      if (std::sscanf(argv[i + 1], "%d,%d,%d,%d", &r.x, &r.y, &r.w, &r.h) != 4) return 2;
      ignore.push_back(r);
    } else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  try {
    const sr::Image a = sr::readPng(argv[1]);
    const sr::Image b = sr::readPng(argv[2]);
    if (a.width != b.width || a.height != b.height) {
      std::fprintf(stderr, "sizes differ: %dx%d and %dx%d\n", a.width, a.height, b.width, b.height);
      return 1;
    }
    long long counted = 0, differ = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        bool skip = false;
        for (const auto& r : ignore) skip = skip || (x >= r.x && x < r.x + r.w && y >= r.y && y < r.y + r.h);
        if (skip) continue;
        ++counted;
        const sr::Rgba8 p = a.at(x, y), q = b.at(x, y);
        if (std::abs(p.r - q.r) > tol || std::abs(p.g - q.g) > tol || std::abs(p.b - q.b) > tol) ++differ;
      }
    const double f = counted > 0 ? static_cast<double>(differ) / static_cast<double>(counted) : 0.0;
    std::printf("%s vs %s: %lld of %lld compared pixels differ (%.4f %%, allowed %.4f %%)\n", argv[1], argv[2], differ,
                counted, 100.0 * f, 100.0 * maxFraction);
    return f <= maxFraction ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
