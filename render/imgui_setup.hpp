#pragma once
// Fonts and style shared by the windowed and the off-screen hull view, so both look the same.

#include <string>

struct ImFont;

namespace ssfsrvm::render {

/// Default UI font; when the file is missing ImGui's built-in font is used.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr const char* kDefaultBoldFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

struct UiFonts {
  ImFont* regular = nullptr;  // null: ImGui's current font
  ImFont* bold = nullptr;     // null: same as regular
  float scale = 1.f;          // UI scale the fonts and style sizes were built for
};

struct UiSetupOptions {
  float scale = 1.f;           // multiplies the font size and all style sizes
  float font_px = 15.f;        // font size at scale 1
  std::string font_path = kDefaultFontPath;
  std::string bold_font_path = kDefaultBoldFontPath;
};

/// A UI scale suited to a display of this size: 1 at 1280x800, smaller for small images
/// (never below 0.8), larger for big ones (at most 3).
float uiScaleForDisplay(float displayWidth, float displayHeight);

/// For the current ImGui context: disables the .ini file, loads the fonts (before the first
/// NewFrame) and applies the light style scaled by `options.scale`.
UiFonts setupImGuiFontsAndStyle(const UiSetupOptions& options = {});

}  // namespace ssfsrvm::render
