#include "render/scene_renderer.hpp"

#include "render/detail/gl_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace ssfsrvm::render {

namespace {

using detail::bufferOffset;

// ---------------------------------------------------------------------------------------------
// Shaders. Lighting is Lambert from three directional lights fixed to the camera (a key light from
// the upper left, a headlight, a weak fill light from the right) plus ambient; it is two-sided, so the normal
// is turned toward the viewer.
constexpr const char* kMeshVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_colour;
layout(location = 3) in float a_lit;
uniform mat4 u_view;
uniform mat4 u_proj;
out vec3 v_pos;
out vec3 v_normal;
out vec4 v_colour;
out float v_lit;
void main() {
  vec4 p = u_view * vec4(a_pos, 1.0);
  v_pos = p.xyz;
  v_normal = mat3(u_view) * a_normal;
  v_colour = a_colour;
  v_lit = a_lit;
  gl_Position = u_proj * p;
}
)";

constexpr const char* kMeshFs = R"(#version 330 core
in vec3 v_pos;
in vec3 v_normal;
in vec4 v_colour;
in float v_lit;
layout(location = 0) out vec4 o_colour;
void main() {
  vec3 n = normalize(v_normal);
  if (dot(n, -v_pos) < 0.0) n = -n;
  const vec3 key = normalize(vec3(-0.35, 0.78, 0.52));
  const vec3 fill = normalize(vec3(0.70, -0.15, 0.70));
  // n.z is the headlight term: faces turned to the viewer never go dark.
  float light = 0.22 + 0.55 * max(dot(n, key), 0.0) + 0.30 * max(n.z, 0.0) + 0.12 * max(dot(n, fill), 0.0);
  vec3 shaded = min(v_colour.rgb * light, vec3(1.0));
  o_colour = vec4(mix(v_colour.rgb, shaded, v_lit), v_colour.a);
}
)";

// Polylines become ribbons: every segment is a quad whose corners are pushed sideways in screen
// space by half the width (plus one pixel of anti-aliasing fringe) and lengthened by half the
// width at both ends so that consecutive segments overlap at the joints.
constexpr const char* kLineVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_other;
layout(location = 2) in float a_side;
layout(location = 3) in float a_end;
layout(location = 4) in vec4 a_colour;
layout(location = 5) in float a_width;
uniform mat4 u_view_proj;
uniform vec2 u_viewport;
uniform float u_width_scale;
uniform float u_depth_bias;
out vec4 v_colour;
out float v_side;
out float v_half;
void main() {
  vec4 c_this = u_view_proj * vec4(a_pos, 1.0);
  vec4 c_other = u_view_proj * vec4(a_other, 1.0);
  vec2 half_vp = 0.5 * u_viewport;
  vec2 s_this = c_this.xy / c_this.w * half_vp;
  vec2 s_other = c_other.xy / c_other.w * half_vp;
  vec2 d = (a_end < 0.5) ? (s_other - s_this) : (s_this - s_other);
  float len = length(d);
  d = len > 1e-5 ? d / len : vec2(1.0, 0.0);
  vec2 n = vec2(-d.y, d.x);
  float half_w = 0.5 * a_width * u_width_scale;
  float reach = half_w + 1.0;
  vec2 offset = n * a_side * reach + d * ((a_end < 0.5) ? -half_w : half_w);
  gl_Position = c_this + vec4(offset / half_vp * c_this.w, 0.0, 0.0);
  gl_Position.z -= u_depth_bias * gl_Position.w;
  v_colour = a_colour;
  v_side = a_side * reach;
  v_half = half_w;
}
)";

constexpr const char* kLineFs = R"(#version 330 core
in vec4 v_colour;
in float v_side;
in float v_half;
layout(location = 0) out vec4 o_colour;
void main() {
  float coverage = clamp(v_half + 0.5 - abs(v_side), 0.0, 1.0);
  if (coverage <= 0.0) discard;
  o_colour = vec4(v_colour.rgb, v_colour.a * coverage);
}
)";

constexpr const char* kBackgroundVs = R"(#version 330 core
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

// The gradient is a function of the window position (u_origin shifts an off-screen target to
// it), so the multisampled 3-D view shows exactly the backdrop around it. A 4x4 ordered dither
// of +-0.5/255 keeps the soft gradient free of visible bands.
constexpr const char* kBackgroundFs = R"(#version 330 core
uniform vec4 u_top;
uniform vec4 u_bottom;
uniform vec2 u_origin;
uniform float u_height;
layout(location = 0) out vec4 o_colour;
void main() {
  vec2 frag = gl_FragCoord.xy + u_origin;
  ivec2 q = ivec2(frag) & 3;
  int bayer[16] = int[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);
  float dither = (float(bayer[q.y * 4 + q.x]) / 15.0 - 0.5) / 255.0;
  float t = clamp(frag.y / u_height, 0.0, 1.0);
  o_colour = vec4(mix(u_bottom.rgb, u_top.rgb, t) + vec3(dither), 1.0);
}
)";

constexpr int kMeshFloats = 11;  // pos 3, normal 3, colour 4, lit 1
constexpr int kLineFloats = 13;  // pos 3, other 3, side 1, end 1, colour 4, width 1

// ---------------------------------------------------------------------------------------------
// Normals: smooth across faces meeting at less than the crease angle, flat otherwise.

struct PositionKey {
  std::int64_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};
struct PositionKeyHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t v : {k.x, k.y, k.z}) {
      h ^= static_cast<std::uint64_t>(v);
      h *= 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

std::vector<float> computeNormals(const std::vector<float>& xyz, float creaseDeg) {
  const std::size_t corners = xyz.size() / 3;
  const std::size_t triangles = corners / 3;
  std::vector<Vec3f> face(triangles);      // area-weighted
  std::vector<Vec3f> faceUnit(triangles);
  Bounds3 b;
  for (std::size_t c = 0; c < corners; ++c) b.expand({xyz[3 * c], xyz[3 * c + 1], xyz[3 * c + 2]});
  for (std::size_t t = 0; t < triangles; ++t) {
    const float* p = xyz.data() + 9 * t;
    const Vec3f e1{p[3] - p[0], p[4] - p[1], p[5] - p[2]};
    const Vec3f e2{p[6] - p[0], p[7] - p[1], p[8] - p[2]};
    face[t] = detail::cross(e1, e2);
    faceUnit[t] = detail::normalize(face[t]);
  }
  const float extent = b.valid ? detail::length(detail::sub(b.max, b.min)) : 1.f;
  const double quantum = std::max(1e-9, static_cast<double>(extent) * 1e-6);
  auto key = [&](std::size_t c) {
    return PositionKey{std::llround(xyz[3 * c] / quantum), std::llround(xyz[3 * c + 1] / quantum),
                       std::llround(xyz[3 * c + 2] / quantum)};
  };
  std::unordered_map<PositionKey, std::vector<std::size_t>, PositionKeyHash> groups;
  groups.reserve(corners);
  for (std::size_t c = 0; c < corners; ++c) groups[key(c)].push_back(c);

  const float cosCrease = std::cos(detail::radians(creaseDeg));
  std::vector<float> normals(xyz.size(), 0.f);
  for (const auto& [k, members] : groups) {
    for (std::size_t c : members) {
      const Vec3f& own = faceUnit[c / 3];
      Vec3f sum{0.f, 0.f, 0.f};
      for (std::size_t o : members) {
        // Two-sided lighting: faces of inconsistent winding still smooth together.
        const float d = detail::dot(faceUnit[o / 3], own);
        if (std::abs(d) >= cosCrease) sum = detail::add(sum, detail::scale(face[o / 3], d < 0.f ? -1.f : 1.f));
      }
      Vec3f n = detail::normalize(sum);
      if (detail::length(n) == 0.f) n = own;
      normals[3 * c] = n[0];
      normals[3 * c + 1] = n[1];
      normals[3 * c + 2] = n[2];
    }
  }
  return normals;
}

void appendMesh(std::vector<float>& out, const TriangleMesh& m) {
  const std::size_t corners = (m.xyz.size() / 9) * 3;
  const std::vector<float> computed =
      m.normals.size() == m.xyz.size() ? std::vector<float>{} : computeNormals(m.xyz, m.crease_angle_deg);
  const std::vector<float>& n = computed.empty() ? m.normals : computed;
  out.reserve(out.size() + corners * kMeshFloats);
  for (std::size_t c = 0; c < corners; ++c) {
    out.insert(out.end(), {m.xyz[3 * c], m.xyz[3 * c + 1], m.xyz[3 * c + 2], n[3 * c], n[3 * c + 1],
                           n[3 * c + 2], m.colour.r, m.colour.g, m.colour.b, m.colour.a,
                           m.lit ? 1.f : 0.f});
  }
}

Vec3f centroidOf(const std::vector<float>& xyz) {
  Bounds3 b;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) b.expand({xyz[i], xyz[i + 1], xyz[i + 2]});
  return detail::scale(detail::add(b.min, b.max), 0.5f);
}

void appendPolyline(std::vector<float>& verts, std::vector<std::uint32_t>& indices,
                    const std::vector<float>& xyz, bool closed, Rgba colour, float width) {
  const std::size_t n = xyz.size() / 3;
  if (n < 2) return;
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const float* a = xyz.data() + 3 * s;
    const float* b = xyz.data() + 3 * ((s + 1) % n);
    const auto base = static_cast<std::uint32_t>(verts.size() / kLineFloats);
    // Corners: start/left, start/right, end/right, end/left.
    const float sides[4] = {1.f, -1.f, -1.f, 1.f};
    for (int k = 0; k < 4; ++k) {
      const bool atEnd = k >= 2;
      const float* p = atEnd ? b : a;
      const float* q = atEnd ? a : b;
      verts.insert(verts.end(), {p[0], p[1], p[2], q[0], q[1], q[2], sides[k], atEnd ? 1.f : 0.f,
                                 colour.r, colour.g, colour.b, colour.a, width});
    }
    indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
}

void setFloatAttrib(const GlApi& gl, GLuint index, GLint size, int stride, int offsetFloats) {
  gl.EnableVertexAttribArray(index);
  gl.VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(stride * sizeof(float)),
                         bufferOffset(static_cast<std::size_t>(offsetFloats) * sizeof(float)));
}

void configureMeshVao(const GlApi& gl, GLuint vao, GLuint vbo) {
  gl.BindVertexArray(vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  setFloatAttrib(gl, 0, 3, kMeshFloats, 0);
  setFloatAttrib(gl, 1, 3, kMeshFloats, 3);
  setFloatAttrib(gl, 2, 4, kMeshFloats, 6);
  setFloatAttrib(gl, 3, 1, kMeshFloats, 10);
  gl.BindVertexArray(0);
}

template <class T>
void uploadBuffer(const GlApi& gl, GLenum target, GLuint buffer, const std::vector<T>& data) {
  gl.BindBuffer(target, buffer);
  gl.BufferData(target, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.empty() ? nullptr : data.data(),
                GL_STATIC_DRAW);
}

}  // namespace

CameraMatrices cameraMatrices(const OrbitCamera& camera, float aspect, const Bounds3& bounds) {
  const detail::CameraFrame f = detail::cameraFrame(camera);
  float zNear = 0.01f;
  float zFar = 1000.f;
  if (bounds.valid) {
    const Vec3f centre = detail::scale(detail::add(bounds.min, bounds.max), 0.5f);
    const float radius = std::max(0.5f * detail::length(detail::sub(bounds.max, bounds.min)), 1e-3f);
    const float ahead = detail::dot(detail::sub(centre, f.eye), f.forward);
    zFar = std::max(ahead + 1.1f * radius, 1e-2f);
    zNear = std::max(ahead - 1.1f * radius, zFar * 1e-3f);
  }
  CameraMatrices m;
  m.view = detail::viewMatrix(f);
  m.proj = detail::perspective(camera.fov_y_deg, std::max(aspect, 1e-3f), zNear, zFar);
  m.viewProj = m.proj * m.view;
  return m;
}

SceneRenderer::SceneRenderer(const GlApi& gl) : gl_(gl) {
  meshProgram_ = detail::buildProgram(gl_, kMeshVs, kMeshFs, "mesh shader");
  lineProgram_ = detail::buildProgram(gl_, kLineVs, kLineFs, "line shader");
  backgroundProgram_ = detail::buildProgram(gl_, kBackgroundVs, kBackgroundFs, "background shader");
  meshViewLoc_ = gl_.GetUniformLocation(meshProgram_, "u_view");
  meshProjLoc_ = gl_.GetUniformLocation(meshProgram_, "u_proj");
  lineViewProjLoc_ = gl_.GetUniformLocation(lineProgram_, "u_view_proj");
  lineViewportLoc_ = gl_.GetUniformLocation(lineProgram_, "u_viewport");
  lineScaleLoc_ = gl_.GetUniformLocation(lineProgram_, "u_width_scale");
  lineBiasLoc_ = gl_.GetUniformLocation(lineProgram_, "u_depth_bias");
  bgTopLoc_ = gl_.GetUniformLocation(backgroundProgram_, "u_top");
  bgBottomLoc_ = gl_.GetUniformLocation(backgroundProgram_, "u_bottom");
  bgOriginLoc_ = gl_.GetUniformLocation(backgroundProgram_, "u_origin");
  bgHeightLoc_ = gl_.GetUniformLocation(backgroundProgram_, "u_height");

  GLuint vaos[4] = {};
  gl_.GenVertexArrays(4, vaos);
  opaqueVao_ = vaos[0];
  translucentVao_ = vaos[1];
  lineVao_ = vaos[2];
  emptyVao_ = vaos[3];
  GLuint buffers[4] = {};
  gl_.GenBuffers(4, buffers);
  opaqueVbo_ = buffers[0];
  translucentVbo_ = buffers[1];
  lineVbo_ = buffers[2];
  lineIbo_ = buffers[3];

  configureMeshVao(gl_, opaqueVao_, opaqueVbo_);
  configureMeshVao(gl_, translucentVao_, translucentVbo_);
  gl_.BindVertexArray(lineVao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, lineVbo_);
  setFloatAttrib(gl_, 0, 3, kLineFloats, 0);
  setFloatAttrib(gl_, 1, 3, kLineFloats, 3);
  setFloatAttrib(gl_, 2, 1, kLineFloats, 6);
  setFloatAttrib(gl_, 3, 1, kLineFloats, 7);
  setFloatAttrib(gl_, 4, 4, kLineFloats, 8);
  setFloatAttrib(gl_, 5, 1, kLineFloats, 12);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, lineIbo_);  // recorded in the VAO
  gl_.BindVertexArray(0);
}

SceneRenderer::~SceneRenderer() {
  releaseMsaaTarget();
  const GLuint vaos[4] = {opaqueVao_, translucentVao_, lineVao_, emptyVao_};
  gl_.DeleteVertexArrays(4, vaos);
  const GLuint buffers[4] = {opaqueVbo_, translucentVbo_, lineVbo_, lineIbo_};
  gl_.DeleteBuffers(4, buffers);
  gl_.DeleteProgram(meshProgram_);
  gl_.DeleteProgram(lineProgram_);
  gl_.DeleteProgram(backgroundProgram_);
}

void SceneRenderer::upload(const HullFigure& figure) {
  bounds_ = figureBounds(figure);

  std::vector<float> opaque;
  std::vector<float> translucent;
  translucent_.clear();
  for (const TriangleMesh& m : figure.meshes) {
    if (m.xyz.size() < 9) continue;
    if (m.colour.a >= 0.999f) {
      appendMesh(opaque, m);
    } else {
      Range r;
      r.first = static_cast<GLint>(translucent.size() / kMeshFloats);
      appendMesh(translucent, m);
      r.count = static_cast<GLsizei>(translucent.size() / kMeshFloats) - r.first;
      r.centroid = centroidOf(m.xyz);
      translucent_.push_back(r);
    }
  }
  std::vector<float> lineVerts;
  std::vector<std::uint32_t> lineIdx;
  for (const StationPlane& s : figure.stations) {
    TriangleMesh quad;
    quad.xyz = {s.x, s.y_min, s.z_min, s.x, s.y_max, s.z_min, s.x, s.y_max, s.z_max,
                s.x, s.y_min, s.z_min, s.x, s.y_max, s.z_max, s.x, s.y_min, s.z_max};
    quad.normals = {1.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 0.f, 0.f};
    quad.colour = s.fill;
    quad.lit = false;
    if (s.fill.a > 0.f) {
      Range r;
      r.first = static_cast<GLint>(translucent.size() / kMeshFloats);
      appendMesh(translucent, quad);
      r.count = 6;
      r.centroid = {s.x, 0.5f * (s.y_min + s.y_max), 0.5f * (s.z_min + s.z_max)};
      translucent_.push_back(r);
    }
    if (s.outline.a > 0.f) {
      const std::vector<float> outline = {s.x, s.y_min, s.z_min, s.x, s.y_max, s.z_min,
                                          s.x, s.y_max, s.z_max, s.x, s.y_min, s.z_max};
      appendPolyline(lineVerts, lineIdx, outline, true, s.outline, 1.25f);
    }
  }
  for (const Polyline3& l : figure.lines) appendPolyline(lineVerts, lineIdx, l.xyz, l.closed, l.colour, l.width);

  opaqueCount_ = static_cast<GLsizei>(opaque.size() / kMeshFloats);
  lineIndexCount_ = static_cast<GLsizei>(lineIdx.size());
  uploadBuffer(gl_, GL_ARRAY_BUFFER, opaqueVbo_, opaque);
  uploadBuffer(gl_, GL_ARRAY_BUFFER, translucentVbo_, translucent);
  uploadBuffer(gl_, GL_ARRAY_BUFFER, lineVbo_, lineVerts);
  gl_.BindVertexArray(lineVao_);
  uploadBuffer(gl_, GL_ELEMENT_ARRAY_BUFFER, lineIbo_, lineIdx);
  gl_.BindVertexArray(0);
  gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
}

void SceneRenderer::setMultisample(int samples) {
  samples_ = std::max(0, samples);
  msaaFailed_ = false;
}

void SceneRenderer::releaseMsaaTarget() {
  if (msaaFbo_ != 0) gl_.DeleteFramebuffers(1, &msaaFbo_);
  const GLuint rbs[2] = {msaaColour_, msaaDepth_};
  if (msaaColour_ != 0 || msaaDepth_ != 0) gl_.DeleteRenderbuffers(2, rbs);
  msaaFbo_ = msaaColour_ = msaaDepth_ = 0;
  msaaWidth_ = msaaHeight_ = msaaSamples_ = 0;
}

bool SceneRenderer::ensureMsaaTarget(int width, int height) {
  if (msaaFailed_) return false;
  GLint maxSamples = 0;
  gl_.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  const int samples = std::min(samples_, static_cast<int>(maxSamples));
  if (samples <= 1) return false;
  if (msaaFbo_ != 0 && msaaWidth_ == width && msaaHeight_ == height && msaaSamples_ == samples) return true;
  releaseMsaaTarget();
  GLint previousDraw = 0;
  GLint previousRead = 0;
  gl_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousDraw);
  gl_.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
  gl_.GenFramebuffers(1, &msaaFbo_);
  GLuint rbs[2] = {};
  gl_.GenRenderbuffers(2, rbs);
  msaaColour_ = rbs[0];
  msaaDepth_ = rbs[1];
  gl_.BindRenderbuffer(GL_RENDERBUFFER, msaaColour_);
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, msaaDepth_);
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, 0);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaaFbo_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaaColour_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaaDepth_);
  const bool complete = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previousDraw));
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead));
  if (!complete) {
    releaseMsaaTarget();
    msaaFailed_ = true;  // draw directly from now on
    return false;
  }
  msaaWidth_ = width;
  msaaHeight_ = height;
  msaaSamples_ = samples;
  return true;
}

void SceneRenderer::fillBackground(int originX, int originY) {
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_BLEND);
  gl_.UseProgram(backgroundProgram_);
  gl_.Uniform4f(bgTopLoc_, bgTop_.r, bgTop_.g, bgTop_.b, bgTop_.a);
  gl_.Uniform4f(bgBottomLoc_, bgBottom_.r, bgBottom_.g, bgBottom_.b, bgBottom_.a);
  gl_.Uniform2f(bgOriginLoc_, static_cast<float>(originX), static_cast<float>(originY));
  gl_.Uniform1f(bgHeightLoc_, static_cast<float>(std::max(1, fbHeight_)));
  gl_.BindVertexArray(emptyVao_);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  gl_.BindVertexArray(0);
}

void SceneRenderer::drawBackground(int fbWidth, int fbHeight, Rgba top, Rgba bottom, bool fill) {
  bgTop_ = top;
  bgBottom_ = bottom;
  fbHeight_ = fbHeight;
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Disable(GL_CULL_FACE);
  gl_.Viewport(0, 0, fbWidth, fbHeight);
  gl_.DepthMask(GL_TRUE);
  gl_.ClearDepth(1.0);
  gl_.ClearColor(bottom.r, bottom.g, bottom.b, 1.f);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (fill) fillBackground(0, 0);
}

void SceneRenderer::draw(const CameraMatrices& camera, PixelViewport vp, float pixelScale) {
  if (vp.w <= 0 || vp.h <= 0) return;
  GLint targetFbo = 0;
  gl_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &targetFbo);
  const bool msaa = ensureMsaaTarget(vp.w, vp.h);
  gl_.DepthMask(GL_TRUE);
  gl_.Disable(GL_CULL_FACE);
  if (msaa) {
    // Render at the viewport size into the multisampled target, on the same backdrop.
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, msaaFbo_);
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.Viewport(0, 0, vp.w, vp.h);
    gl_.Clear(GL_DEPTH_BUFFER_BIT);
    fillBackground(vp.x, vp.y);
  } else {
    gl_.Viewport(vp.x, vp.y, vp.w, vp.h);
    gl_.Enable(GL_SCISSOR_TEST);
    gl_.Scissor(vp.x, vp.y, vp.w, vp.h);
    gl_.Clear(GL_DEPTH_BUFFER_BIT);
  }
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LEQUAL);
  gl_.BlendEquation(GL_FUNC_ADD);
  // Keep destination alpha at 1 so read-back images are opaque.
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);

  // 1. Opaque meshes, pushed slightly back so lines lying on the surface win the depth test.
  gl_.UseProgram(meshProgram_);
  gl_.UniformMatrix4fv(meshViewLoc_, 1, GL_FALSE, camera.view.m.data());
  gl_.UniformMatrix4fv(meshProjLoc_, 1, GL_FALSE, camera.proj.m.data());
  gl_.Disable(GL_BLEND);
  gl_.DepthMask(GL_TRUE);
  gl_.Enable(GL_POLYGON_OFFSET_FILL);
  gl_.PolygonOffset(1.f, 2.f);
  if (opaqueCount_ > 0) {
    gl_.BindVertexArray(opaqueVao_);
    gl_.DrawArrays(GL_TRIANGLES, 0, opaqueCount_);
  }
  gl_.Disable(GL_POLYGON_OFFSET_FILL);

  // 2. Translucent meshes and station planes, back to front, not writing depth.
  gl_.Enable(GL_BLEND);
  gl_.DepthMask(GL_FALSE);
  if (!translucent_.empty()) {
    std::vector<std::pair<float, std::size_t>> order;
    order.reserve(translucent_.size());
    for (std::size_t i = 0; i < translucent_.size(); ++i) {
      const auto c = detail::transform(camera.view, translucent_[i].centroid);
      order.emplace_back(c[2], i);  // more negative z is farther away
    }
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    gl_.UseProgram(meshProgram_);
    gl_.BindVertexArray(translucentVao_);
    for (const auto& [depth, i] : order) gl_.DrawArrays(GL_TRIANGLES, translucent_[i].first, translucent_[i].count);
  }

  // 3. Lines last, so they stay crisp in front of the translucent planes (blended
  //    anti-aliased edges, depth-tested against the opaque meshes, not writing depth).
  if (lineIndexCount_ > 0) {
    gl_.UseProgram(lineProgram_);
    gl_.UniformMatrix4fv(lineViewProjLoc_, 1, GL_FALSE, camera.viewProj.m.data());
    gl_.Uniform2f(lineViewportLoc_, static_cast<float>(vp.w), static_cast<float>(vp.h));
    gl_.Uniform1f(lineScaleLoc_, pixelScale);
    gl_.Uniform1f(lineBiasLoc_, 2e-4f);
    gl_.BindVertexArray(lineVao_);
    gl_.DrawElements(GL_TRIANGLES, lineIndexCount_, GL_UNSIGNED_INT, nullptr);
  }

  gl_.BindVertexArray(0);
  gl_.DepthMask(GL_TRUE);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Disable(GL_BLEND);

  if (msaa) {  // resolve into the viewport of the original target
    GLint previousRead = 0;
    gl_.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, msaaFbo_);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(targetFbo));
    gl_.BlitFramebuffer(0, 0, vp.w, vp.h, vp.x, vp.y, vp.x + vp.w, vp.y + vp.h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead));
  }
}

}  // namespace ssfsrvm::render
