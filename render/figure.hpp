#pragma once
// Plain-data description of what the hull view shows. No GL, no ImGui, no solver types:
// the application converts solver results into these structs, and the same drawing code
// renders them in a GLFW window or off screen.
//
// Axis conventions (used everywhere in render/):
//   * Hull frame: x forward (toward the bow), y to port, z up. Units: metres.
//   * A station plane (x = const) is drawn as seen from ahead, looking aft:
//     +y (port) points to the right and +z up. SectionPanel curves use (y, z) in that frame.
//   * Colours are straight (non-premultiplied) RGBA in 0..1.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ssfsrvm::render {

struct Rgba {
  float r = 0.f, g = 0.f, b = 0.f, a = 1.f;
};

using Vec3f = std::array<float, 3>;

/// Triangle soup: 3 floats per vertex, 3 vertices per triangle (xyz.size() % 9 == 0).
/// Lighting is two-sided, so the winding does not matter.
struct TriangleMesh {
  std::string name;
  std::vector<float> xyz;
  Rgba colour{0.72f, 0.74f, 0.77f, 1.f};
  /// Optional per-vertex normals, same layout and size as xyz. When empty, normals are
  /// computed: smooth across faces meeting at less than `crease_angle_deg`, flat otherwise.
  std::vector<float> normals;
  float crease_angle_deg = 35.f;
  /// false: draw with the flat colour (no shading), e.g. for a water plane.
  bool lit = true;
  // colour.a < 1 makes the mesh translucent: it is drawn after the opaque geometry,
  // without writing depth, sorted back to front by centroid.
};

/// A polyline in 3-D, drawn as a screen-space ribbon of `width` pixels, depth-tested.
struct Polyline3 {
  std::string name;
  std::vector<float> xyz;  // 3 floats per point
  Rgba colour{0.f, 0.f, 0.f, 1.f};
  float width = 1.5f;      // pixels (scaled with the framebuffer on HiDPI screens)
  bool closed = false;
};

/// A station plane x = const: a translucent rectangle (in y and z) with an outline and a
/// label drawn above its upper edge.
struct StationPlane {
  float x = 0.f;
  float y_min = -1.f, y_max = 1.f;
  float z_min = 0.f, z_max = 1.f;
  Rgba fill{0.15f, 0.55f, 0.60f, 0.16f};
  Rgba outline{0.10f, 0.40f, 0.45f, 0.85f};
  std::string label;  // e.g. "St 10"; empty: no label
};

/// A text label anchored at a point in 3-D (drawn in 2-D, never hidden by geometry).
struct Label3 {
  Vec3f position{0.f, 0.f, 0.f};
  std::string text;
  Rgba colour{0.15f, 0.15f, 0.18f, 1.f};
};

/// A curve in a station plane: (y, z) pairs in metres (see the axis conventions above).
struct Polyline2 {
  std::vector<float> xy;  // 2 floats per point: y, z
  Rgba colour{0.f, 0.f, 0.f, 1.f};
  bool closed = false;
  float width = 1.75f;    // pixels
  std::string label;      // shown in the panel legend when not empty
};

struct SectionPanel {
  std::string title;  // e.g. "St 10  x = 10.00 m"
  std::vector<Polyline2> curves;
  float waterline_z = 0.f;  // metres; drawn as a dashed blue line
  bool show_waterline = true;
};

struct HullFigure {
  std::string title;                    // e.g. file name and a particulars line
  std::vector<TriangleMesh> meshes;     // hull, bilge keels, optional water plane
  std::vector<Polyline3> lines;         // section outlines, waterline, keel line ...
  std::vector<StationPlane> stations;   // translucent station planes
  std::vector<Label3> labels;           // free 3-D labels
  std::vector<SectionPanel> sections;   // station contours for the 2-D "Sections" window
  /// Lines of the info window. A line "name\tvalue" is shown as a two-column table row,
  /// any other line as wrapped text; an empty line adds a separator.
  std::vector<std::string> info_lines;
  /// Bump when mutating the geometry of a figure in place between frames, so a
  /// FigureRenderer re-uploads it (a different HullFigure object is always re-uploaded).
  std::uint64_t revision = 0;
};

/// Orbit camera around `target`: the eye sits at
///   target + distance * (cos(el) cos(az), cos(el) sin(az), sin(el))
/// with z up; az = 0 looks from ahead (from +x), az = -90 from starboard (from -y).
struct OrbitCamera {
  float azimuth_deg = -50.f;
  float elevation_deg = 22.f;
  float distance = 30.f;  // metres
  Vec3f target{0.f, 0.f, 0.f};
  float fov_y_deg = 30.f;
};

struct ViewState {
  OrbitCamera camera;
  /// When true, target and distance are recomputed every frame so the figure's bounding box
  /// fills the 3-D area (azimuth, elevation and fov are kept).
  bool auto_fit = true;
  bool show_sections = true;  // "Sections" window (when the figure has sections)
  bool show_info = true;      // info window (when the figure has info lines or a title)
  bool show_axes = true;      // orientation triad in the corner of the 3-D view
  bool show_labels = true;    // station and free labels
  /// Same metres-per-pixel and axis ranges for every section panel.
  bool sections_common_scale = true;
  /// Shown at the bottom of the info window (e.g. mouse help in the workbench).
  std::string hint;
};

struct Bounds3 {
  Vec3f min{0.f, 0.f, 0.f};
  Vec3f max{0.f, 0.f, 0.f};
  bool valid = false;
  void expand(const Vec3f& p);
};

/// Bounding box of meshes, lines, station planes and labels.
Bounds3 figureBounds(const HullFigure& figure);

/// Sets target to the box centre and the smallest distance at which all eight corners lie
/// inside `margin` of the frustum for the camera's azimuth, elevation and fov_y at the
/// given viewport aspect (width / height).
OrbitCamera fitCamera(const OrbitCamera& camera, const Bounds3& bounds, float aspect,
                      float margin = 0.9f);

}  // namespace ssfsrvm::render
