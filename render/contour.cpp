#include "render/contour.hpp"

#include "render/detail/plot_style.hpp"
#include "render/detail/section_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ssfsrvm::render {

namespace {

using namespace detail;  // the shared palette and fonts (plot_style.hpp)

struct Vtx {
  float x, y, v;
};

/// The part of a convex polygon where v >= level (keepAbove) or v <= level.
int clipPolygon(const Vtx* in, int n, float level, bool keepAbove, Vtx* out) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Vtx& a = in[i];
    const Vtx& b = in[(i + 1) % n];
    const bool ina = keepAbove ? a.v >= level : a.v <= level;
    const bool inb = keepAbove ? b.v >= level : b.v <= level;
    if (ina) out[m++] = a;
    if (ina != inb) {
      const float t = (level - a.v) / (b.v - a.v);
      out[m++] = Vtx{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), level};
    }
  }
  return m;
}

void fillConvex(ImDrawList* dl, const Vtx* p, int n, ImU32 col, ImVec2 uv) {
  if (n < 3) return;
  // Raw triangles, no anti-aliasing fringe: neighbouring pieces share edges exactly.
  dl->PrimReserve((n - 2) * 3, n);
  const auto base = static_cast<ImDrawIdx>(dl->_VtxCurrentIdx);
  for (int i = 0; i < n; ++i) dl->PrimWriteVtx(ImVec2(p[i].x, p[i].y), uv, col);
  for (int i = 1; i + 1 < n; ++i) {
    dl->PrimWriteIdx(base);
    dl->PrimWriteIdx(static_cast<ImDrawIdx>(base + i));
    dl->PrimWriteIdx(static_cast<ImDrawIdx>(base + i + 1));
  }
}

void fillTriangleBands(ImDrawList* dl, const Vtx tri[3], const ContourLevels& lv, const std::vector<ImU32>& cols,
                       ImVec2 uv, int skip) {
  const float lo = std::min({tri[0].v, tri[1].v, tri[2].v});
  const float hi = std::max({tri[0].v, tri[1].v, tri[2].v});
  const float w = 2.f * lv.vmax / static_cast<float>(lv.bands);
  auto bandOf = [&](float v) {
    return std::clamp(static_cast<int>(std::floor((v + lv.vmax) / w)), 0, lv.bands - 1);
  };
  const int b0 = bandOf(lo), b1 = bandOf(hi);
  if (b0 == b1) {
    if (b0 != skip) fillConvex(dl, tri, 3, cols[static_cast<std::size_t>(b0)], uv);
    return;
  }
  Vtx bufA[8], bufB[8];
  for (int b = b0; b <= b1; ++b) {
    int n = 3;
    const Vtx* poly = tri;
    if (b > b0) {  // the first band has no lower cut (values below -vmax join it)
      n = clipPolygon(poly, n, lv.edge(b), true, bufA);
      poly = bufA;
    }
    if (b < b1) {
      n = clipPolygon(poly, n, lv.edge(b + 1), false, bufB);
      poly = bufB;
    }
    if (b != skip) fillConvex(dl, poly, n, cols[static_cast<std::size_t>(b)], uv);
  }
}

double cross2(const std::array<float, 2>& o, const std::array<float, 2>& a, const std::array<float, 2>& b) {
  return (static_cast<double>(a[0]) - o[0]) * (static_cast<double>(b[1]) - o[1]) -
         (static_cast<double>(a[1]) - o[1]) * (static_cast<double>(b[0]) - o[0]);
}

std::string legendTick(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0.0;
  char buf[32];
  const double a = std::abs(step);
  if (a >= 1e4 || a < 1e-3) std::snprintf(buf, sizeof buf, "%.1e", v);
  else std::snprintf(buf, sizeof buf, "%.*f", std::max(0, static_cast<int>(std::ceil(-std::log10(a) - 1e-9))), v);
  return buf;
}

}  // namespace

Rgba divergingColour(float t) {
  // Moreland's cool-warm end points and white centre, interpolated linearly on each side
  // (close to the perceptual original at this resolution, and easy to state).
  t = std::clamp(t, -1.f, 1.f);
  const Rgba cold{0.230f, 0.299f, 0.754f, 1.f}, mid{0.970f, 0.970f, 0.970f, 1.f}, warm{0.706f, 0.016f, 0.150f, 1.f};
  const Rgba& e = t < 0.f ? cold : warm;
  const float a = std::abs(t);
  return Rgba{mid.r + (e.r - mid.r) * a, mid.g + (e.g - mid.g) * a, mid.b + (e.b - mid.b) * a, 1.f};
}

Rgba ContourLevels::colour(int b) const {
  const float c = (static_cast<float>(b) + 0.5f) / static_cast<float>(bands);  // 0..1
  return divergingColour(2.f * c - 1.f);
}

ImVec4 contourArea(const PlotFrame& f, const ScalarGrid& g) {
  if (g.nx < 2 || g.ny < 2) return ImVec4(0, 0, 0, 0);
  const float xa = std::max(f.min.x, f.sx(g.x0 + 0.5 * g.dx)), xb = std::min(f.max.x, f.sx(g.x0 + (g.nx - 0.5) * g.dx));
  const float ya = std::max(f.min.y, f.sy(g.y0 + (g.ny - 0.5) * g.dy)), yb = std::min(f.max.y, f.sy(g.y0 + 0.5 * g.dy));
  return ImVec4(xa, ya, std::max(xa, xb), std::max(ya, yb));
}

void drawFilledContours(ImDrawList* dl, const PlotFrame& f, const ScalarGrid& g, const ContourLevels& lvIn, bool skipMiddle) {
  if (g.nx < 2 || g.ny < 2 || g.v.size() < static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny)) return;
  ContourLevels lv = lvIn;
  lv.bands = std::max(2, lv.bands);
  if (!(lv.vmax > 0.f)) lv.vmax = 1.f;
  std::vector<ImU32> cols;
  for (int b = 0; b < lv.bands; ++b) cols.push_back(toU32(lv.colour(b)));
  const ImVec2 uv = ImGui::GetFontTexUvWhitePixel();
  const ImDrawListFlags saved = dl->Flags;
  dl->Flags &= ~ImDrawListFlags_AntiAliasedFill;
  dl->PushClipRect(f.min, f.max, true);
  // Screen positions of the cell centres, computed once per row and column.
  std::vector<float> xs(static_cast<std::size_t>(g.nx)), ys(static_cast<std::size_t>(g.ny));
  for (int i = 0; i < g.nx; ++i) xs[static_cast<std::size_t>(i)] = f.sx(g.x0 + (i + 0.5) * g.dx);
  for (int j = 0; j < g.ny; ++j) ys[static_cast<std::size_t>(j)] = f.sy(g.y0 + (j + 0.5) * g.dy);
  const float w = 2.f * lv.vmax / static_cast<float>(lv.bands);
  const int skip = skipMiddle && lv.bands % 2 == 1 ? lv.bands / 2 : -1;
  auto bandOf = [&](float v) { return std::clamp(static_cast<int>(std::floor((v + lv.vmax) / w)), 0, lv.bands - 1); };
  // Cells whose four corners lie in one band are merged into one quad per run along the row:
  // most of a vorticity field is the quiet middle band, and the rasteriser (llvmpipe on these
  // machines) pays per triangle.
  auto uniformBand = [&](int i, int j) {
    const int b = bandOf(g.at(i, j));
    return bandOf(g.at(i + 1, j)) == b && bandOf(g.at(i, j + 1)) == b && bandOf(g.at(i + 1, j + 1)) == b ? b : -1;
  };
  for (int j = 0; j + 1 < g.ny; ++j) {
    for (int i = 0; i + 1 < g.nx; ++i) {
      const int band = uniformBand(i, j);
      if (band >= 0) {
        int k = i;
        while (k + 2 < g.nx && uniformBand(k + 1, j) == band) ++k;
        const float x0 = xs[static_cast<std::size_t>(i)], x1 = xs[static_cast<std::size_t>(k + 1)];
        const float y0 = ys[static_cast<std::size_t>(j)], y1 = ys[static_cast<std::size_t>(j + 1)];
        const Vtx quad[4] = {{x0, y0, 0.f}, {x1, y0, 0.f}, {x1, y1, 0.f}, {x0, y1, 0.f}};
        if (band != skip) fillConvex(dl, quad, 4, cols[static_cast<std::size_t>(band)], uv);
        i = k;
        continue;
      }
      const Vtx a{xs[static_cast<std::size_t>(i)], ys[static_cast<std::size_t>(j)], g.at(i, j)};
      const Vtx b{xs[static_cast<std::size_t>(i + 1)], ys[static_cast<std::size_t>(j)], g.at(i + 1, j)};
      const Vtx c{xs[static_cast<std::size_t>(i + 1)], ys[static_cast<std::size_t>(j + 1)], g.at(i + 1, j + 1)};
      const Vtx d{xs[static_cast<std::size_t>(i)], ys[static_cast<std::size_t>(j + 1)], g.at(i, j + 1)};
      const Vtx t1[3] = {a, b, c};
      const Vtx t2[3] = {a, c, d};
      fillTriangleBands(dl, t1, lv, cols, uv, skip);
      fillTriangleBands(dl, t2, lv, cols, uv, skip);
    }
  }
  dl->PopClipRect();
  dl->Flags = saved;
}

float colourLegendWidth(const ContourLevels& lv, const UiFonts& fonts) {
  ImFont* font = regularFont(fonts);
  const float small = std::round(font->FontSize * 0.9f);
  const float s = fonts.scale;
  const double step = detail::niceStep(lv.vmax / 2.0);
  const float w = std::max(font->CalcTextSizeA(small, 1e9f, 0.f, legendTick(-lv.vmax, step).c_str()).x,
                           font->CalcTextSizeA(small, 1e9f, 0.f, "[1/s]").x);
  return std::round(14.f * s + 5.f * s + w + 8.f * s);
}

void drawColourLegend(ImDrawList* dl, ImVec2 pmin, ImVec2 pmax, const ContourLevels& lvIn, const std::string& label,
                      const UiFonts& fonts) {
  ContourLevels lv = lvIn;
  lv.bands = std::max(2, lv.bands);
  if (!(lv.vmax > 0.f)) lv.vmax = 1.f;
  const float s = fonts.scale;
  ImFont* font = regularFont(fonts);
  const float small = std::round(font->FontSize * 0.9f);
  const float barW = 14.f * s;
  const float top = pmin.y + small + 6.f * s;
  const float bottom = pmax.y - 0.5f * small;
  if (bottom <= top) return;
  dl->AddText(font, small, ImVec2(pmin.x, pmin.y), IM_COL32(96, 104, 116, 255), label.c_str());
  const float h = (bottom - top) / static_cast<float>(lv.bands);
  for (int b = 0; b < lv.bands; ++b) {
    const float y1 = std::round(bottom - h * static_cast<float>(b));
    const float y0 = std::round(bottom - h * static_cast<float>(b + 1));
    dl->AddRectFilled(ImVec2(pmin.x, y0), ImVec2(pmin.x + barW, y1), toU32(lv.colour(b)));
  }
  dl->AddRect(ImVec2(pmin.x, std::round(top)), ImVec2(pmin.x + barW, std::round(bottom)), IM_COL32(120, 128, 140, 255));
  const double step = detail::niceStep(lv.vmax / 2.0);
  for (double v = -std::floor(lv.vmax / step + 1e-6) * step; v <= lv.vmax * (1 + 1e-6); v += step) {
    const float y = std::round(bottom - static_cast<float>((v + lv.vmax) / (2.0 * lv.vmax)) * (bottom - top));
    // Ticks inside the bar: outside, a short tick reads as a minus sign before the label.
    dl->AddLine(ImVec2(pmin.x + barW - 4.f * s, y), ImVec2(pmin.x + barW, y), IM_COL32(60, 64, 72, 255));
    const std::string t = legendTick(v, step);
    dl->AddText(font, small, ImVec2(pmin.x + barW + 5.f * s, y - 0.5f * small), IM_COL32(30, 34, 40, 255), t.c_str());
  }
}

float symmetricRange(const std::vector<float>& values, float floor) {
  float m = 0.f;
  for (float v : values)
    if (std::isfinite(v)) m = std::max(m, std::abs(v));
  m = std::max(m, floor);
  return static_cast<float>(detail::niceStep(static_cast<double>(m)));
}

std::vector<int> triangulatePolygon(const std::vector<std::array<float, 2>>& in) {
  std::vector<int> out;
  std::vector<int> idx;
  for (std::size_t i = 0; i < in.size(); ++i) {
    // Drop repeated points (a closing duplicate in particular).
    if (!idx.empty() && in[i] == in[static_cast<std::size_t>(idx.back())]) continue;
    idx.push_back(static_cast<int>(i));
  }
  if (idx.size() > 1 && in[static_cast<std::size_t>(idx.front())] == in[static_cast<std::size_t>(idx.back())]) idx.pop_back();
  if (idx.size() < 3) return out;
  double area = 0;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    const auto& a = in[static_cast<std::size_t>(idx[i])];
    const auto& b = in[static_cast<std::size_t>(idx[(i + 1) % idx.size()])];
    area += static_cast<double>(a[0]) * b[1] - static_cast<double>(b[0]) * a[1];
  }
  const double sign = area >= 0 ? 1.0 : -1.0;
  auto pt = [&](int k) -> const std::array<float, 2>& { return in[static_cast<std::size_t>(k)]; };
  std::size_t guard = 0;
  while (idx.size() > 3 && guard < 4 * in.size() * in.size() + 16) {
    bool clipped = false;
    const std::size_t n = idx.size();
    for (std::size_t i = 0; i < n; ++i, ++guard) {
      const int ia = idx[(i + n - 1) % n], ib = idx[i], ic = idx[(i + 1) % n];
      if (sign * cross2(pt(ia), pt(ib), pt(ic)) <= 0) continue;  // reflex or degenerate
      bool inside = false;
      for (std::size_t k = 0; k < n && !inside; ++k) {
        const int ik = idx[k];
        if (ik == ia || ik == ib || ik == ic) continue;
        inside = sign * cross2(pt(ia), pt(ib), pt(ik)) >= 0 && sign * cross2(pt(ib), pt(ic), pt(ik)) >= 0 &&
                 sign * cross2(pt(ic), pt(ia), pt(ik)) >= 0;
      }
      if (inside) continue;
      out.insert(out.end(), {ia, ib, ic});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
      break;
    }
    if (!clipped) break;  // not simple (self-touching): leave the rest unfilled
  }
  if (idx.size() == 3) out.insert(out.end(), {idx[0], idx[1], idx[2]});
  return out;
}

PlotFrame drawSectionFlow(ImDrawList* dl, ImVec2 pmin, ImVec2 pmax, const SectionFlowFigure& fig,
                          const UiFonts& fonts) {
  const float s = fonts.scale;
  ContourLevels lv = fig.levels;
  if (!(lv.vmax > 0.f)) lv.vmax = symmetricRange(fig.omega.v);
  const float legendW = fig.show_contours ? colourLegendWidth(lv, fonts) : 0.f;
  const ScalarGrid& g = fig.omega;
  const bool hole = fig.show_contours && fig.middle_band_filled && lv.bands % 2 == 1 && g.nx >= 2 && g.ny >= 2;
  const std::array<double, 4> area{g.x0 + 0.5 * g.dx, g.x0 + (g.nx - 0.5) * g.dx, g.y0 + 0.5 * g.dy, g.y0 + (g.ny - 0.5) * g.dy};
  const PlotFrame f = drawPlotAxes(dl, pmin, pmax, fig.title, "y [m]", "z [m]", fig.y0, fig.y1, fig.z0, fig.z1, fonts,
                                   true, true, legendW, fig.opaque_fill, hole ? &area : nullptr);
  if (fig.show_contours) drawFilledContours(dl, f, fig.omega, lv, hole);

  dl->PushClipRect(f.min, f.max, true);
  // Air above the free surface is left white-ish so the surface reads as a boundary.
  if (fig.surface.size() >= 2) {
    std::vector<ImVec2> pts;
    for (const auto& p : fig.surface) pts.emplace_back(f.sx(p[0]), f.sy(p[1]));
    pts = simplifyPolyline(pts);
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(24, 96, 214, 255), 0, std::max(1.f, 1.8f * s));
  }
  const ImU32 bodyFill = IM_COL32(176, 182, 192, 255);
  const ImU32 bodyLine = IM_COL32(40, 44, 52, 255);
  const ImVec2 uv = ImGui::GetFontTexUvWhitePixel();
  for (const auto& loop : fig.body) {
    if (loop.size() < 3) continue;
    const std::vector<int> tris = triangulatePolygon(loop);
    if (!tris.empty()) {
      dl->PrimReserve(static_cast<int>(tris.size()), static_cast<int>(tris.size()));
      for (int k : tris) {
        const auto& p = loop[static_cast<std::size_t>(k)];
        dl->PrimVtx(ImVec2(f.sx(p[0]), f.sy(p[1])), uv, bodyFill);
      }
    }
    std::vector<ImVec2> pts;
    for (const auto& p : loop) pts.emplace_back(f.sx(p[0]), f.sy(p[1]));
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), bodyLine, ImDrawFlags_Closed, std::max(1.f, 1.6f * s));
  }
  if (fig.show_blobs) {
    const float r = std::max(1.f, 1.6f * s);
    for (const auto& b : fig.blobs) {
      const ImU32 c = b[2] >= 0.f ? IM_COL32(150, 10, 30, 255) : IM_COL32(20, 40, 150, 255);
      dl->AddRectFilled(ImVec2(f.sx(b[0]) - r, f.sy(b[1]) - r), ImVec2(f.sx(b[0]) + r, f.sy(b[1]) + r), c);
    }
  }
  dl->PopClipRect();
  if (fig.show_contours)
    drawColourLegend(dl, ImVec2(f.max.x + 8.f * s, f.min.y - std::round(fonts.regular ? fonts.regular->FontSize * 0.9f : 12.f) - 6.f * s),
                     ImVec2(pmax.x - 4.f * s, f.max.y), lv, fig.legend_label, fonts);
  return f;
}

}  // namespace ssfsrvm::render
