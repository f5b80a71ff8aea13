#pragma once
// Mouse handling for the orbit camera of a hull view (shared by the hull-only window and the
// run workbench).
#include "render/detail/math.hpp"
#include "render/figure_renderer.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace ssfsrvm::workbench {

/// Mouse handling for the orbit camera: left drag orbits, right or middle drag pans, the wheel
/// zooms, a double click returns to the fitted view. Only input over the 3-D area that ImGui
/// does not want counts; a drag keeps going when the pointer leaves the area.
class CameraController {
 public:
  /// `inPanel`: the 3-D area is an ImGui window's content that the caller found hovered
  /// (then ImGui wanting the mouse does not block the camera).
  void update(render::ViewState& view, const render::FigureRenderer& renderer, bool inPanel = false) {
    const ImGuiIO& io = ImGui::GetIO();
    const render::RectF& area = renderer.lastLayout().view3d;
    const bool over = (inPanel || !io.WantCaptureMouse) && area.contains(io.MousePos.x, io.MousePos.y);
    if (button_ >= 0 && !io.MouseDown[button_]) button_ = -1;
    if (over && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
      const render::OrbitCamera defaults;
      view.auto_fit = true;
      view.camera.azimuth_deg = defaults.azimuth_deg;
      view.camera.elevation_deg = defaults.elevation_deg;
      button_ = -1;
      return;
    }
    for (int b = 0; b < 3 && button_ < 0; ++b)
      if (over && io.MouseClicked[b]) button_ = b;

    auto takeOver = [&] {
      if (view.auto_fit) {
        view.camera = renderer.lastCamera();
        view.auto_fit = false;
      }
    };
    const float dx = io.MouseDelta.x;
    const float dy = io.MouseDelta.y;
    if (button_ == 0 && (dx != 0.f || dy != 0.f)) {
      takeOver();
      view.camera.azimuth_deg = std::fmod(view.camera.azimuth_deg - 0.4f * dx, 360.f);
      view.camera.elevation_deg = std::clamp(view.camera.elevation_deg + 0.4f * dy, -89.f, 89.f);
    } else if ((button_ == 1 || button_ == 2) && (dx != 0.f || dy != 0.f) && area.h > 0.f) {
      takeOver();
      const render::detail::CameraFrame f = render::detail::cameraFrame(view.camera);
      const float metresPerPixel =
          2.f * view.camera.distance * std::tan(render::detail::radians(view.camera.fov_y_deg) * 0.5f) / area.h;
      const auto shift = render::detail::add(render::detail::scale(f.right, -dx * metresPerPixel),
                                             render::detail::scale(f.up, dy * metresPerPixel));
      view.camera.target = render::detail::add(view.camera.target, shift);
    }
    if (over && io.MouseWheel != 0.f) {
      takeOver();
      view.camera.distance = std::clamp(view.camera.distance * std::pow(0.88f, io.MouseWheel), 0.1f, 1.0e5f);
    }
  }

 private:
  int button_ = -1;
};

}  // namespace ssfsrvm::workbench
