// Off-screen rendering of the hull view: OSMesa, no display server.
#include "render/demo_figure.hpp"
#include "render/figure_renderer.hpp"
#include "render/imgui_setup.hpp"
#include "render/offscreen_context.hpp"
#include "render/offscreen_render.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdlib>
#include <string>

namespace sr = ssfsrvm::render;

namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 400;

sr::PixelRect toPixels(const sr::RectF& r) {
  return sr::PixelRect{static_cast<int>(r.x), static_cast<int>(r.y), static_cast<int>(r.w), static_cast<int>(r.h)};
}

/// Pixels in `region` that are clearly of the given hue family (for "is this colour drawn").
double fractionWhere(const sr::Image& img, sr::PixelRect region, bool (*pred)(sr::Rgba8)) {
  long long n = 0, total = 0;
  const int x1 = region.w < 0 ? img.width : region.x + region.w;
  const int y1 = region.h < 0 ? img.height : region.y + region.h;
  for (int y = region.y; y < y1; ++y)
    for (int x = region.x; x < x1; ++x, ++total)
      if (pred(img.at(x, y))) ++n;
  return total > 0 ? static_cast<double>(n) / static_cast<double>(total) : 0.0;
}

bool isOrange(sr::Rgba8 c) { return c.r > 170 && c.g > 60 && c.g < 160 && c.b < 90; }
bool isStrongBlue(sr::Rgba8 c) { return c.b > 150 && c.r < 90 && c.b > c.g + 30; }

class OffscreenRender : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("DISPLAY"); }  // must not need an X server
};

}  // namespace

TEST_F(OffscreenRender, ContextProvidesGl33Core) {
  const auto ctx = sr::OffscreenContext::create(64, 32);
  ASSERT_NE(ctx, nullptr);
  EXPECT_EQ(ctx->width(), 64);
  EXPECT_EQ(ctx->height(), 32);
  sr::GlApi gl;
  EXPECT_TRUE(gl.load(ctx->procLoader()).empty());
  EXPECT_NO_THROW(gl.loadOrThrow(ctx->procLoader()));
  EXPECT_FALSE(gl.versionString().empty());

  gl.ClearColor(1.f, 0.f, 0.f, 1.f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(0, 0, 64, 8);  // GL origin: the bottom 8 rows
  gl.ClearColor(0.f, 0.f, 1.f, 1.f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  const sr::Image img = ctx->readPixels();
  EXPECT_EQ(img.at(10, 0), (sr::Rgba8{255, 0, 0, 255}));   // top row red
  EXPECT_EQ(img.at(10, 31), (sr::Rgba8{0, 0, 255, 255}));  // bottom row blue: image is top-down
}

TEST_F(OffscreenRender, DemoFigureIsNotBlank) {
  const sr::HullFigure figure = sr::makeDemoHullFigure(2);
  const sr::ViewState view;
  const sr::Image img = sr::renderHullFigureOffscreen(figure, view, kWidth, kHeight);
  ASSERT_EQ(img.width, kWidth);
  ASSERT_EQ(img.height, kHeight);
  sr::writePng(img, "render_demo_640x400.png");  // kept in the test's working directory for inspection

  // The empty figure shows only the background gradient.
  const sr::Image blank = sr::renderHullFigureOffscreen(sr::HullFigure{}, view, kWidth, kHeight);
  const auto blankSd = sr::channelStdDev(blank);
  for (int c = 0; c < 3; ++c) EXPECT_LT(blankSd[static_cast<std::size_t>(c)], 12.0);

  EXPECT_GT(sr::fractionDiffering(img, blank, 10), 0.30);
  EXPECT_GT(sr::fractionDiffering(img, sr::mostFrequentColour(img), 10), 0.50);

  const sr::FigureLayout layout = sr::computeFigureLayout(figure, view, static_cast<float>(kWidth),
                                                          static_cast<float>(kHeight),
                                                          sr::uiScaleForDisplay(kWidth, kHeight));
  ASSERT_TRUE(layout.sections_visible);
  ASSERT_TRUE(layout.info_visible);
  const sr::PixelRect view3d = toPixels(layout.view3d);
  const sr::PixelRect panels = toPixels(layout.sections);

  // 3-D area: the hull differs from the background over a good part of it, with shading and
  // colour (orange bilge keels, blue waterline).
  EXPECT_GT(sr::fractionDiffering(img, blank, 10, view3d), 0.15);
  const auto sd3d = sr::channelStdDev(img, view3d);
  for (int c = 0; c < 3; ++c) EXPECT_GT(sd3d[static_cast<std::size_t>(c)], 10.0) << "channel " << c;
  EXPECT_GT(fractionWhere(img, view3d, isOrange), 0.0005);
  EXPECT_GT(fractionWhere(img, view3d, isStrongBlue), 0.001);

  // Sections window: panels with curves, labels and the blue waterline.
  EXPECT_GT(sr::fractionDiffering(img, blank, 10, panels), 0.5);
  const auto sdPanels = sr::channelStdDev(img, panels);
  for (int c = 0; c < 3; ++c) EXPECT_GT(sdPanels[static_cast<std::size_t>(c)], 15.0) << "channel " << c;
  EXPECT_GT(fractionWhere(img, panels, isStrongBlue), 0.001);

  // Info window: text on a light background.
  const sr::PixelRect info = toPixels(layout.info);
  EXPECT_GT(sr::fractionDiffering(img, sr::mostFrequentColour(img, info), 40, info), 0.02);
}

TEST_F(OffscreenRender, IsDeterministic) {
  const sr::HullFigure figure = sr::makeDemoHullFigure(2);
  sr::ViewState view;
  view.camera.azimuth_deg = -120.f;
  view.camera.elevation_deg = 30.f;
  const sr::Image a = sr::renderHullFigureOffscreen(figure, view, kWidth, kHeight);
  const sr::Image b = sr::renderHullFigureOffscreen(figure, view, kWidth, kHeight);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_TRUE(a.rgba == b.rgba) << "fraction differing: " << sr::fractionDiffering(a, b, 0);
}

TEST_F(OffscreenRender, ViewChangesThePicture) {
  const sr::HullFigure figure = sr::makeDemoHullFigure(2);
  sr::ViewState side;
  side.camera.azimuth_deg = -90.f;
  side.camera.elevation_deg = 5.f;
  sr::ViewState above = side;
  above.camera.elevation_deg = 70.f;
  const sr::Image a = sr::renderHullFigureOffscreen(figure, side, kWidth, kHeight);
  const sr::Image b = sr::renderHullFigureOffscreen(figure, above, kWidth, kHeight);
  EXPECT_GT(sr::fractionDiffering(a, b, 10), 0.05);
}

TEST_F(OffscreenRender, RestoresCallersImGuiContext) {
  ImGuiContext* mine = ImGui::CreateContext();
  ImGui::SetCurrentContext(mine);
  (void)sr::renderHullFigureOffscreen(sr::makeDemoHullFigure(1), sr::ViewState{}, 320, 200);
  EXPECT_EQ(ImGui::GetCurrentContext(), mine);
  ImGui::DestroyContext(mine);
}

TEST_F(OffscreenRender, LargeFrameAndMissingFontFallback) {
  sr::OffscreenRenderOptions options;
  options.font_path = "/nonexistent/font.ttf";  // falls back to ImGui's built-in font
  const sr::Image img =
      sr::renderHullFigureOffscreen(sr::makeDemoHullFigure(3), sr::ViewState{}, 1280, 800, options);
  ASSERT_EQ(img.width, 1280);
  EXPECT_GT(sr::fractionDiffering(img, sr::mostFrequentColour(img), 10), 0.4);
}
