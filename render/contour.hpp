#pragma once
// Filled contours of a scalar on a regular grid with a diverging colour map, a colour legend,
// and the section flow view built from them (vorticity, body outlines, free surface, blobs).
// Plain data in, ImDrawList out: the same pixels in the window and off screen.

#include "render/figure.hpp"
#include "render/imgui_setup.hpp"
#include "render/plot.hpp"

#include <array>
#include <string>
#include <vector>

namespace ssfsrvm::render {

/// Values at cell centres x0 + (i + 1/2) dx, y0 + (j + 1/2) dy; v[j * nx + i].
struct ScalarGrid {
  double x0 = 0, y0 = 0, dx = 1, dy = 1;
  int nx = 0, ny = 0;
  std::vector<float> v;
  [[nodiscard]] float at(int i, int j) const {
    return v[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)];
  }
};

/// Diverging map (blue - white - red, after Moreland's cool-warm): t in [-1, 1], clamped.
Rgba divergingColour(float t);

/// `bands` equal bands over [-vmax, vmax]: band b covers [-vmax + b w, -vmax + (b + 1) w].
/// The colour of band b is divergingColour at its centre.
struct ContourLevels {
  float vmax = 1.f;
  int bands = 11;  // odd: zero lies inside the white middle band
  [[nodiscard]] float edge(int b) const { return -vmax + 2.f * vmax * static_cast<float>(b) / static_cast<float>(bands); }
  [[nodiscard]] Rgba colour(int b) const;
};

/// Filled contours: each cell is split into two triangles on which the field is linear, and
/// every triangle is cut into the parts between successive levels (exact band boundaries).
/// Values beyond +-vmax take the end bands. Drawn without anti-aliasing so bands tile exactly.
/// `skipMiddle`: the middle band (odd `bands`) is left out, for an area already filled with its
/// colour (see SectionFlowFigure::middle_band_filled).
void drawFilledContours(ImDrawList* dl, const PlotFrame& frame, const ScalarGrid& grid, const ContourLevels& levels,
                        bool skipMiddle = false);
/// The area the filled contours cover (between the first and last cell centres) in display
/// units, within the frame's data area: (min x, min y, max x, max y).
ImVec4 contourArea(const PlotFrame& frame, const ScalarGrid& grid);

/// Vertical colour bar with tick labels, in [pmin, pmax] (the bar takes the left part).
void drawColourLegend(ImDrawList* dl, ImVec2 pmin, ImVec2 pmax, const ContourLevels& levels,
                      const std::string& label, const UiFonts& fonts);
/// Width the legend needs at this UI scale (bar, labels, margin).
float colourLegendWidth(const ContourLevels& levels, const UiFonts& fonts);

/// A station's flow as the section view shows it (plane coordinates y port, z up, metres).
struct SectionFlowFigure {
  std::string title;
  ScalarGrid omega;          // vorticity, 1/s
  ContourLevels levels;      // vmax <= 0: from the largest |omega| (rounded up to a nice value)
  std::vector<std::vector<std::array<float, 2>>> body;  // closed outlines
  std::vector<std::array<float, 2>> surface;            // free surface (y, eta), increasing y
  std::vector<std::array<float, 3>> blobs;              // y, z, circulation
  float y0 = -1, y1 = 1, z0 = -1, z1 = 1;               // requested view (widened to equal scale)
  bool show_contours = true;
  bool show_blobs = true;
  bool opaque_fill = true;  // see LinePlot::opaque_fill
  /// The caller fills contourArea(frame, omega) with levels.colour(bands / 2) itself (a GL clear
  /// costs a software rasteriser far less than the quads): the quiet middle band and the grid
  /// lines under it are not drawn. Only with an odd band count.
  bool middle_band_filled = false;
  std::string legend_label = "[1/s]";  // the title says what
};

/// The largest |value| rounded up to 1, 2 or 5 times a power of ten (at least `floor`).
float symmetricRange(const std::vector<float>& values, float floor = 1e-6f);

/// Draws the whole view (card, axes with equal scale, contours, water line, body, blobs, legend)
/// into [pmin, pmax]; returns the data frame.
PlotFrame drawSectionFlow(ImDrawList* dl, ImVec2 pmin, ImVec2 pmax, const SectionFlowFigure& fig,
                          const UiFonts& fonts);

/// Triangulates a simple polygon (either orientation) by ear clipping; returns index triples.
std::vector<int> triangulatePolygon(const std::vector<std::array<float, 2>>& pts);

}  // namespace ssfsrvm::render
