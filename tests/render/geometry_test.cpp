// Pure computations of the render library: camera fitting, layout, plot ticks, GL table.
#include "render/demo_figure.hpp"
#include "render/detail/section_plot.hpp"
#include "render/figure.hpp"
#include "render/figure_renderer.hpp"
#include "render/gl_api.hpp"
#include "render/scene_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sr = ssfsrvm::render;

TEST(GlApi, NullLoaderReportsEveryEntryPoint) {
  sr::GlApi gl;
  const auto missing = gl.load([](const char*) -> void* { return nullptr; });
  EXPECT_GT(missing.size(), 50u);
  EXPECT_EQ(missing.front(), "glGetError");
  EXPECT_THROW(gl.loadOrThrow([](const char*) -> void* { return nullptr; }), std::runtime_error);
}

TEST(Camera, FitPutsEveryCornerInsideTheFrustum) {
  sr::Bounds3 b;
  b.expand({0.f, -3.f, 0.f});
  b.expand({20.f, 3.f, 3.f});
  for (float az : {-90.f, -50.f, 0.f, 135.f}) {
    for (float el : {0.f, 22.f, 60.f}) {
      for (float aspect : {0.6f, 1.6f, 3.f}) {
        sr::OrbitCamera cam;
        cam.azimuth_deg = az;
        cam.elevation_deg = el;
        const sr::OrbitCamera fit = sr::fitCamera(cam, b, aspect, 0.9f);
        const sr::CameraMatrices m = sr::cameraMatrices(fit, aspect, b);
        float maxNdc = 0.f;
        for (int k = 0; k < 8; ++k) {
          const sr::Vec3f p{(k & 1) ? b.max[0] : b.min[0], (k & 2) ? b.max[1] : b.min[1], (k & 4) ? b.max[2] : b.min[2]};
          const auto c = sr::detail::transform(m.viewProj, p);
          ASSERT_GT(c[3], 0.f);
          maxNdc = std::max({maxNdc, std::abs(c[0] / c[3]), std::abs(c[1] / c[3])});
          EXPECT_LE(std::abs(c[2] / c[3]), 1.f);  // between near and far
        }
        EXPECT_LE(maxNdc, 0.9f + 1e-4f) << az << " " << el << " " << aspect;
        EXPECT_GT(maxNdc, 0.85f) << "the fit should be tight: " << az << " " << el << " " << aspect;
      }
    }
  }
}

TEST(Camera, AzimuthConvention) {
  sr::OrbitCamera cam;
  cam.azimuth_deg = -90.f;  // from starboard
  cam.elevation_deg = 0.f;
  cam.distance = 10.f;
  const auto f = sr::detail::cameraFrame(cam);
  EXPECT_NEAR(f.eye[1], -10.f, 1e-4f);
  EXPECT_NEAR(f.right[0], 1.f, 1e-5f);  // seen from starboard the bow (+x) is to the right
  EXPECT_NEAR(f.up[2], 1.f, 1e-5f);
}

TEST(Layout, PartsDoNotOverlapAndStayOnScreen) {
  const sr::HullFigure fig = sr::makeDemoHullFigure(2);
  for (auto [w, h] : {std::pair{640.f, 400.f}, std::pair{1280.f, 800.f}, std::pair{1920.f, 1080.f}}) {
    const sr::FigureLayout l = sr::computeFigureLayout(fig, sr::ViewState{}, w, h, sr::uiScaleForDisplay(w, h));
    EXPECT_TRUE(l.info_visible && l.sections_visible);
    EXPECT_GT(l.view3d.w, 0.5f * w);
    EXPECT_GT(l.view3d.h, 0.4f * h);
    EXPECT_LE(l.view3d.x + l.view3d.w, l.info.x);
    EXPECT_LE(l.view3d.y + l.view3d.h, l.sections.y);
    EXPECT_LE(l.info.y + l.info.h, l.sections.y);
    EXPECT_LE(l.info.x + l.info.w, w);
    EXPECT_LE(l.sections.y + l.sections.h, h);
  }
  sr::ViewState bare;
  bare.show_info = false;
  bare.show_sections = false;
  const sr::FigureLayout l = sr::computeFigureLayout(fig, bare, 800.f, 600.f, 1.f);
  EXPECT_FLOAT_EQ(l.view3d.w, 800.f);
  EXPECT_FLOAT_EQ(l.view3d.h, 600.f);
}

TEST(SectionPlot, NiceSteps) {
  EXPECT_DOUBLE_EQ(sr::detail::niceStep(1.0), 1.0);
  EXPECT_DOUBLE_EQ(sr::detail::niceStep(0.37), 0.5);
  EXPECT_DOUBLE_EQ(sr::detail::niceStep(1.2), 2.0);
  EXPECT_DOUBLE_EQ(sr::detail::niceStep(3.0), 5.0);
  EXPECT_DOUBLE_EQ(sr::detail::niceStep(6.0), 10.0);
  EXPECT_NEAR(sr::detail::niceStep(0.012), 0.02, 1e-12);
}

TEST(SectionPlot, RangeCoversCurvesAndWaterline) {
  sr::SectionPanel p;
  p.waterline_z = 5.f;
  sr::Polyline2 c;
  c.xy = {-3.f, 0.f, 3.f, 2.f};
  p.curves.push_back(c);
  const auto r = sr::detail::sectionRange(p);
  ASSERT_TRUE(r.valid);
  EXPECT_LT(r.y0, -3.f);
  EXPECT_GT(r.y1, 3.f);
  EXPECT_LT(r.z0, 0.f);
  EXPECT_GT(r.z1, 5.f);
  EXPECT_FALSE(sr::detail::sectionRange(sr::SectionPanel{}).valid);
}

TEST(DemoFigure, IsWellFormed) {
  const sr::HullFigure f = sr::makeDemoHullFigure(3);
  ASSERT_GE(f.meshes.size(), 2u);
  for (const auto& m : f.meshes) EXPECT_EQ(m.xyz.size() % 9, 0u) << m.name;
  EXPECT_EQ(f.sections.size(), 3u);
  EXPECT_EQ(sr::makeDemoHullFigure(2).sections.size(), 2u);
  EXPECT_FALSE(f.info_lines.empty());
  const sr::Bounds3 b = sr::figureBounds(f);
  ASSERT_TRUE(b.valid);
  EXPECT_LE(b.min[0], 0.f);
  EXPECT_GE(b.max[0], 20.f);
}
