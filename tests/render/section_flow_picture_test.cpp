// SectionFlowPicture: a section flow figure alone in an image, by the section view's own drawing
// (drawSectionFlow in an off-screen ImGui frame): the same pixels as that drawing called directly,
// the same again for a second picture of the session, and the field visible in it.
#include "render/section_flow_picture.hpp"

#include "render/contour.hpp"
#include "render/image.hpp"
#include "render/offscreen_render.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>

namespace sr = ssfsrvm::render;

namespace {

constexpr int kW = 720, kH = 360;

// One positive Gaussian vortex below a rectangle section.
sr::SectionFlowFigure vortexFigure(float strength) {
  sr::SectionFlowFigure f;
  f.title = "Plane 1   vorticity";
  f.y0 = -1.f, f.y1 = 1.f, f.z0 = -1.f, f.z1 = 0.3f;
  f.omega.x0 = -1.0, f.omega.y0 = -1.0, f.omega.nx = 60, f.omega.ny = 39;
  f.omega.dx = 2.0 / 60, f.omega.dy = 1.3 / 39;
  for (int j = 0; j < f.omega.ny; ++j)
    for (int i = 0; i < f.omega.nx; ++i) {
      const double y = f.omega.x0 + (i + 0.5) * f.omega.dx, z = f.omega.y0 + (j + 0.5) * f.omega.dy;
      f.omega.v.push_back(static_cast<float>(strength * std::exp(-((y - 0.3) * (y - 0.3) + (z + 0.6) * (z + 0.6)) / 0.02)));
    }
  f.levels.vmax = 10.f;
  f.body = {{{-0.4f, -0.3f}, {0.4f, -0.3f}, {0.4f, 0.2f}, {-0.4f, 0.2f}}};
  f.surface = {{-1.f, 0.f}, {1.f, 0.f}};
  return f;
}

}  // namespace

TEST(SectionFlowPicture, DrawsTheSectionViewsPixelsAndRepeatsThem) {
  sr::SectionFlowPicture picture(kW, kH);
  EXPECT_EQ(picture.width(), kW);
  EXPECT_EQ(picture.height(), kH);
  const sr::SectionFlowFigure fig = vortexFigure(8.f);
  const sr::Image first = picture.draw(fig);
  const sr::Image second = picture.draw(fig);
  ASSERT_EQ(first.width, kW);
  ASSERT_EQ(first.height, kH);
  EXPECT_EQ(first.rgba, second.rgba) << "a second picture of the same figure differs";

  // drawSectionFlow called directly in a fresh off-screen session over the same rectangle.
  sr::OffscreenUi ui(kW, kH);
  sr::SectionFlowFigure direct = fig;
  direct.middle_band_filled = false;
  const float m = 6.f * ui.fonts().scale;
  const sr::Image reference = ui.render([&] {
    sr::drawSectionFlow(ImGui::GetBackgroundDrawList(), ImVec2(m, m), ImVec2(kW - m, kH - m), direct, ui.fonts());
  });
  EXPECT_EQ(sr::fractionDiffering(first, reference, 0), 0.0);
}

TEST(SectionFlowPicture, TheFieldShowsInItsBandColours) {
  sr::SectionFlowPicture picture(kW, kH);
  const sr::Image strong = picture.draw(vortexFigure(8.f)), none = picture.draw(vortexFigure(0.f));
  // The band holding 8 of +-10 (11 bands): drawn where the vortex is, absent without it.
  const sr::ContourLevels levels{10.f, 11};
  const sr::Rgba c = levels.colour(9);
  const sr::Rgba8 band{static_cast<std::uint8_t>(std::lround(255 * c.r)), static_cast<std::uint8_t>(std::lround(255 * c.g)),
                       static_cast<std::uint8_t>(std::lround(255 * c.b)), 255};
  const sr::PixelRect plot{0, 0, kW * 3 / 4, kH};  // left of the colour bar
  EXPECT_GT(1.0 - sr::fractionDiffering(strong, band, 6, plot), 1e-4);
  EXPECT_EQ(1.0 - sr::fractionDiffering(none, band, 6, plot), 0.0);
}
