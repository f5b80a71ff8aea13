#include "render/imgui_setup.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace ssfsrvm::render {

namespace {

ImFont* loadFont(const std::string& path, float px) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::is_regular_file(path, ec)) return nullptr;
  ImFontConfig cfg;
  cfg.OversampleH = 2;
  cfg.OversampleV = 1;
  return ImGui::GetIO().Fonts->AddFontFromFileTTF(path.c_str(), px, &cfg);
}

}  // namespace

float uiScaleForDisplay(float w, float h) {
  const float s = std::min(w / 1280.f, h / 800.f);
  return std::clamp(s, 0.8f, 3.f);
}

UiFonts setupImGuiFontsAndStyle(const UiSetupOptions& o) {
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;

  UiFonts fonts;
  fonts.scale = o.scale;
  const float px = std::round(o.font_px * o.scale);
  fonts.regular = loadFont(o.font_path, px);
  if (fonts.regular == nullptr) {
    ImFontConfig cfg;
    cfg.SizePixels = std::max(13.f, px);
    fonts.regular = io.Fonts->AddFontDefault(&cfg);
  } else {
    fonts.bold = loadFont(o.bold_font_path, px);
  }
  if (fonts.bold == nullptr) fonts.bold = fonts.regular;
  io.FontDefault = fonts.regular;

  ImGuiStyle style;
  ImGui::StyleColorsLight(&style);
  style.WindowRounding = 5.f;
  style.ChildRounding = 4.f;
  style.FrameRounding = 3.f;
  style.WindowBorderSize = 1.f;
  style.WindowPadding = ImVec2(10.f, 8.f);
  style.ItemSpacing = ImVec2(8.f, 5.f);
  style.CellPadding = ImVec2(6.f, 2.f);
  style.WindowTitleAlign = ImVec2(0.f, 0.5f);
  ImVec4* c = style.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(1.00f, 1.00f, 1.00f, 0.96f);
  c[ImGuiCol_Border] = ImVec4(0.62f, 0.66f, 0.72f, 0.60f);
  c[ImGuiCol_Text] = ImVec4(0.11f, 0.13f, 0.16f, 1.00f);
  c[ImGuiCol_TextDisabled] = ImVec4(0.42f, 0.45f, 0.50f, 1.00f);
  // Same title colour whether focused or not: screenshots must not depend on focus.
  c[ImGuiCol_TitleBg] = ImVec4(0.86f, 0.89f, 0.93f, 1.00f);
  c[ImGuiCol_TitleBgActive] = c[ImGuiCol_TitleBg];
  c[ImGuiCol_TitleBgCollapsed] = c[ImGuiCol_TitleBg];
  c[ImGuiCol_Separator] = ImVec4(0.70f, 0.74f, 0.80f, 1.00f);
  c[ImGuiCol_TableRowBgAlt] = ImVec4(0.20f, 0.30f, 0.45f, 0.05f);
  c[ImGuiCol_TableBorderLight] = ImVec4(0.80f, 0.83f, 0.87f, 1.00f);
  style.ScaleAllSizes(o.scale);
  ImGui::GetStyle() = style;
  return fonts;
}

}  // namespace ssfsrvm::render
