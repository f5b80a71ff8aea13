# The render library: drawing code shared by the GLFW workbench and the off-screen renderer.
# It links no GL library: every GL entry point goes through GlApi, loaded at run time
# (see gl_api.hpp). Dear ImGui comes from the system's static libimgui.a (which needs libstb
# for its font rasteriser); only ImGui's core and, in the workbench, its GLFW platform backend
# are used, never its OpenGL renderer backend.

# Headers are included as "render/...": expose the directory above this one.
set(SSFSRVM_RENDER_INCLUDE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/..")

add_library(ssfsrvm_render STATIC
  gl_api.cpp
  image.cpp
  readback.cpp
  figure.cpp
  scene_renderer.cpp
  imgui_renderer.cpp
  imgui_setup.cpp
  figure_renderer.cpp
  demo_figure.cpp
  plot.cpp
  contour.cpp
  detail/gl_util.cpp
  detail/section_plot.cpp
)
target_include_directories(ssfsrvm_render PUBLIC "${SSFSRVM_RENDER_INCLUDE_ROOT}")
target_compile_features(ssfsrvm_render PUBLIC cxx_std_20)
target_link_libraries(ssfsrvm_render
  PUBLIC PkgConfig::IMGUI PkgConfig::STB
  PRIVATE ssfsrvm_warnings)

# Off-screen context (OSMesa today) and renderHullFigureOffscreen. Needs no display.
add_library(ssfsrvm_render_offscreen STATIC
  offscreen_context_osmesa.cpp
  offscreen_render.cpp
  section_flow_picture.cpp
)
target_link_libraries(ssfsrvm_render_offscreen
  PUBLIC ssfsrvm_render
  PRIVATE PkgConfig::OSMESA ssfsrvm_warnings)
