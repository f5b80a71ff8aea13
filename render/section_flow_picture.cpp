#include "render/section_flow_picture.hpp"

#include <imgui.h>

namespace ssfsrvm::render {

SectionFlowPicture::SectionFlowPicture(int width, int height, const OffscreenRenderOptions& options)
    : ui_(std::make_unique<OffscreenUi>(width, height, options)) {}

SectionFlowPicture::~SectionFlowPicture() = default;

int SectionFlowPicture::width() const { return ui_->width(); }
int SectionFlowPicture::height() const { return ui_->height(); }

Image SectionFlowPicture::draw(const SectionFlowFigure& figure) {
  SectionFlowFigure f = figure;
  f.middle_band_filled = false;  // no GL fill under the ImGui quads here: every band is drawn
  const float margin = 6.f * ui_->fonts().scale;
  const ImVec2 p1(static_cast<float>(ui_->width()) - margin, static_cast<float>(ui_->height()) - margin);
  return ui_->render([&] { drawSectionFlow(ImGui::GetBackgroundDrawList(), ImVec2(margin, margin), p1, f, ui_->fonts()); });
}

}  // namespace ssfsrvm::render
