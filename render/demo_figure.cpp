#include "render/demo_figure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace ssfsrvm::render {

namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kLength = 20.f;
constexpr float kBreadth = 6.f;
constexpr float kDepth = 3.f;
constexpr float kDraught = 1.8f;
constexpr float kBilgeRadius = 0.9f;
constexpr int kArcSegments = 8;
constexpr int kStations = 41;

const Rgba kHullGrey{0.70f, 0.72f, 0.75f, 1.f};
const Rgba kBilgeKeel{0.93f, 0.50f, 0.12f, 1.f};
const Rgba kSectionRed{0.78f, 0.16f, 0.22f, 1.f};
const Rgba kWaterBlue{0.10f, 0.36f, 0.85f, 1.f};
const Rgba kCurveDark{0.14f, 0.17f, 0.22f, 1.f};

float smoothstep(float t) {
  t = std::clamp(t, 0.f, 1.f);
  return t * t * (3.f - 2.f * t);
}

/// Half-breadth factor along the length: full amidships, narrower at the transom and the bow.
float taper(float x) {
  if (x < 3.f) return 0.80f + 0.20f * smoothstep(x / 3.f);
  if (x > 13.f) {
    const float u = (x - 13.f) / (kLength - 13.f);
    return 1.f - 0.50f * u * u;
  }
  return 1.f;
}

float halfBreadth(float x) { return 0.5f * kBreadth * taper(x); }
float bilgeRadius(float x) { return kBilgeRadius * taper(x); }

/// Section contour (y, z) from the starboard deck edge round the bilges to the port deck edge.
std::vector<std::array<float, 2>> contour(float x) {
  const float b = halfBreadth(x);
  const float r = bilgeRadius(x);
  std::vector<std::array<float, 2>> p;
  p.push_back({-b, kDepth});
  for (int k = 0; k <= kArcSegments; ++k) {  // starboard bilge, centre (-b + r, r)
    const float t = kPi + 0.5f * kPi * static_cast<float>(k) / kArcSegments;
    p.push_back({-b + r + r * std::cos(t), r + r * std::sin(t)});
  }
  for (int k = 0; k <= kArcSegments; ++k) {  // port bilge, centre (b - r, r)
    const float t = 1.5f * kPi + 0.5f * kPi * static_cast<float>(k) / kArcSegments;
    p.push_back({b - r + r * std::cos(t), r + r * std::sin(t)});
  }
  p.push_back({b, kDepth});
  return p;
}

void addTriangle(std::vector<float>& xyz, const std::array<float, 3>& a, const std::array<float, 3>& b,
                 const std::array<float, 3>& c) {
  xyz.insert(xyz.end(), {a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]});
}

void addQuad(std::vector<float>& xyz, const std::array<float, 3>& a, const std::array<float, 3>& b,
             const std::array<float, 3>& c, const std::array<float, 3>& d) {
  addTriangle(xyz, a, b, c);
  addTriangle(xyz, a, c, d);
}

TriangleMesh hullMesh() {
  TriangleMesh m;
  m.name = "hull";
  m.colour = kHullGrey;
  std::vector<std::vector<std::array<float, 2>>> sections;
  std::vector<float> xs;
  for (int i = 0; i < kStations; ++i) {
    const float x = kLength * static_cast<float>(i) / static_cast<float>(kStations - 1);
    xs.push_back(x);
    sections.push_back(contour(x));
  }
  const std::size_t n = sections.front().size();
  for (std::size_t i = 0; i + 1 < sections.size(); ++i) {
    const auto& s0 = sections[i];
    const auto& s1 = sections[i + 1];
    const float x0 = xs[i];
    const float x1 = xs[i + 1];
    for (std::size_t j = 0; j + 1 < n; ++j) {
      addQuad(m.xyz, {x0, s0[j][0], s0[j][1]}, {x1, s1[j][0], s1[j][1]}, {x1, s1[j + 1][0], s1[j + 1][1]},
              {x0, s0[j + 1][0], s0[j + 1][1]});
    }
    addQuad(m.xyz, {x0, s0[n - 1][0], kDepth}, {x1, s1[n - 1][0], kDepth}, {x1, s1[0][0], kDepth},
            {x0, s0[0][0], kDepth});  // deck
  }
  for (std::size_t e : {std::size_t{0}, sections.size() - 1}) {  // transom and flat bow, as fans
    const auto& s = sections[e];
    const std::array<float, 3> centre{xs[e], 0.f, 0.5f * kDepth};
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t k = (j + 1) % n;
      addTriangle(m.xyz, centre, {xs[e], s[j][0], s[j][1]}, {xs[e], s[k][0], s[k][1]});
    }
  }
  return m;
}

/// Cross-section of a bilge keel (y, z) on the port side: a plate normal to the bilge at 45°.
std::array<std::array<float, 2>, 4> bilgeKeelSection(float x) {
  const float b = halfBreadth(x);
  const float r = bilgeRadius(x);
  const float c = std::sqrt(0.5f);
  const std::array<float, 2> root{b - r + c * (r - 0.03f), r - c * (r - 0.03f)};
  const std::array<float, 2> n{c, -c};
  const std::array<float, 2> t{c, c};
  const float depth = 0.38f;
  const float half = 0.03f;
  return {{{root[0] - half * t[0], root[1] - half * t[1]},
           {root[0] + depth * n[0] - half * t[0], root[1] + depth * n[1] - half * t[1]},
           {root[0] + depth * n[0] + half * t[0], root[1] + depth * n[1] + half * t[1]},
           {root[0] + half * t[0], root[1] + half * t[1]}}};
}

constexpr float kKeelStart = 6.f;
constexpr float kKeelEnd = 13.f;

TriangleMesh bilgeKeels() {
  TriangleMesh m;
  m.name = "bilge keels";
  m.colour = kBilgeKeel;
  m.crease_angle_deg = 20.f;
  for (float side : {1.f, -1.f}) {
    const auto q = bilgeKeelSection(0.5f * (kKeelStart + kKeelEnd));
    auto at = [&](float x, int k) { return std::array<float, 3>{x, side * q[static_cast<std::size_t>(k)][0], q[static_cast<std::size_t>(k)][1]}; };
    for (int k = 0; k < 4; ++k) {
      const int k1 = (k + 1) % 4;
      addQuad(m.xyz, at(kKeelStart, k), at(kKeelEnd, k), at(kKeelEnd, k1), at(kKeelStart, k1));
    }
    addQuad(m.xyz, at(kKeelStart, 0), at(kKeelStart, 1), at(kKeelStart, 2), at(kKeelStart, 3));
    addQuad(m.xyz, at(kKeelEnd, 0), at(kKeelEnd, 1), at(kKeelEnd, 2), at(kKeelEnd, 3));
  }
  return m;
}

SectionPanel panelAt(float x, const std::string& name) {
  SectionPanel p;
  char title[96];
  std::snprintf(title, sizeof title, "%s   x = %.2f m", name.c_str(), static_cast<double>(x));
  p.title = title;
  p.waterline_z = kDraught;
  Polyline2 hull;
  hull.colour = kCurveDark;
  hull.width = 2.f;
  hull.label = "hull";
  for (const auto& q : contour(x)) {
    hull.xy.push_back(q[0]);
    hull.xy.push_back(q[1]);
  }
  p.curves.push_back(std::move(hull));
  if (x >= kKeelStart && x <= kKeelEnd) {
    for (float side : {-1.f, 1.f}) {
      Polyline2 keel;
      keel.colour = kBilgeKeel;
      keel.width = 2.f;
      keel.closed = true;
      keel.label = "bilge keel";
      for (const auto& q : bilgeKeelSection(x)) {
        keel.xy.push_back(side * q[0]);  // push_back: GCC 12 -O3 misreports insert({..})
        keel.xy.push_back(q[1]);
      }
      p.curves.push_back(std::move(keel));
    }
  }
  return p;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

HullFigure makeDemoHullFigure(int panels) {
  HullFigure f;
  f.meshes.push_back(hullMesh());
  f.meshes.push_back(bilgeKeels());

  TriangleMesh water;
  water.name = "water plane";
  water.colour = {0.36f, 0.62f, 0.92f, 0.20f};
  water.lit = false;
  addQuad(water.xyz, {-2.5f, -5.5f, kDraught}, {kLength + 2.5f, -5.5f, kDraught},
          {kLength + 2.5f, 5.5f, kDraught}, {-2.5f, 5.5f, kDraught});
  f.meshes.push_back(std::move(water));

  const std::array<std::pair<float, const char*>, 3> stations{{{2.f, "St 2"}, {10.f, "St 10"}, {17.f, "St 17"}}};
  for (const auto& [x, name] : stations) {
    StationPlane s;
    s.x = x;
    s.y_min = -0.5f * kBreadth - 0.6f;
    s.y_max = 0.5f * kBreadth + 0.6f;
    s.z_min = -0.4f;
    s.z_max = kDepth + 0.6f;
    s.label = name;
    f.stations.push_back(s);

    Polyline3 outline;
    outline.name = std::string("section ") + name;
    outline.colour = kSectionRed;
    outline.width = 2.f;
    for (const auto& q : contour(x)) outline.xyz.insert(outline.xyz.end(), {x, q[0], q[1]});
    f.lines.push_back(std::move(outline));
  }

  Polyline3 waterline;
  waterline.name = "waterline";
  waterline.colour = kWaterBlue;
  waterline.width = 2.5f;
  waterline.closed = true;
  Polyline3 sheerPort;
  Polyline3 sheerStarboard;
  for (Polyline3* l : {&sheerPort, &sheerStarboard}) {
    l->colour = {0.30f, 0.32f, 0.36f, 1.f};
    l->width = 1.25f;
  }
  for (int i = 0; i < kStations; ++i) {
    const float x = kLength * static_cast<float>(i) / static_cast<float>(kStations - 1);
    waterline.xyz.insert(waterline.xyz.end(), {x, halfBreadth(x), kDraught});
    sheerPort.xyz.insert(sheerPort.xyz.end(), {x, halfBreadth(x), kDepth});
    sheerStarboard.xyz.insert(sheerStarboard.xyz.end(), {x, -halfBreadth(x), kDepth});
  }
  for (int i = kStations - 1; i >= 0; --i) {
    const float x = kLength * static_cast<float>(i) / static_cast<float>(kStations - 1);
    waterline.xyz.insert(waterline.xyz.end(), {x, -halfBreadth(x), kDraught});
  }
  f.lines.push_back(std::move(waterline));
  f.lines.push_back(std::move(sheerPort));
  f.lines.push_back(std::move(sheerStarboard));

  f.labels.push_back({{-1.2f, 0.f, kDepth}, "AP", {0.25f, 0.28f, 0.33f, 1.f}});
  f.labels.push_back({{kLength + 1.2f, 0.f, kDepth}, "FP", {0.25f, 0.28f, 0.33f, 1.f}});

  panels = std::clamp(panels, 1, 3);
  if (panels == 3) f.sections.push_back(panelAt(2.f, "St 2"));
  f.sections.push_back(panelAt(10.f, "St 10"));
  if (panels >= 2) f.sections.push_back(panelAt(17.f, "St 17"));

  // Hydrostatics of the analytic shape (the draught is above the bilge radius everywhere).
  const int n = 2000;
  double volume = 0.0, moment = 0.0, waterplane = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double x = kLength * static_cast<double>(i) / n;
    const double w = (i == 0 || i == n) ? 0.5 : 1.0;
    const double b = halfBreadth(static_cast<float>(x));
    const double r = bilgeRadius(static_cast<float>(x));
    const double area = 2.0 * (b * kDraught - (1.0 - 0.25 * static_cast<double>(kPi)) * r * r);
    volume += w * area;
    moment += w * area * x;
    waterplane += w * 2.0 * b;
  }
  const double dx = kLength / static_cast<double>(n);
  volume *= dx;
  moment *= dx;
  waterplane *= dx;

  const std::size_t triangles = (f.meshes[0].xyz.size() + f.meshes[1].xyz.size()) / 9;
  f.title = "Demo barge (built-in)\nL 20.00 m  \xC2\xB7  B 6.00 m  \xC2\xB7  T 1.80 m  \xC2\xB7  " +
            std::to_string(triangles) + " triangles";
  f.info_lines = {
      "# Main dimensions",
      "Length L\t" + format("%.2f m", kLength),
      "Breadth B\t" + format("%.2f m", kBreadth),
      "Depth D\t" + format("%.2f m", kDepth),
      "Draught T\t" + format("%.2f m", kDraught),
      "",
      "# Hydrostatics",
      "Volume\t" + format("%.1f m\xC2\xB3", volume),
      "Displacement\t" + format("%.1f t", volume * 1.025),
      "Waterplane area\t" + format("%.1f m\xC2\xB2", waterplane),
      "Block coefficient\t" + format("%.3f", volume / (kLength * kBreadth * kDraught)),
      "LCB from AP\t" + format("%.2f m", moment / volume),
      "",
      "# Appendages",
      "Bilge keels\t2 \xC3\x97 7.0 m \xC3\x97 0.38 m",
  };
  return f;
}

}  // namespace ssfsrvm::render
