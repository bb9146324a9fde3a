#include "render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace satsim::render {
namespace {

constexpr int kMaxSizePx = 8192;

const char* const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;  // rgb, a = 1 for emissive
uniform mat4 u_view_proj;
out vec3 v_normal;
out vec4 v_color;
void main() {
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
  v_normal = a_normal;
  v_color = a_color;
})";

const char* const kMeshFragment = R"(#version 330 core
in vec3 v_normal;
in vec4 v_color;
uniform vec3 u_toward_light;
uniform float u_ambient;
out vec4 frag;
void main() {
  float lambert = max(dot(normalize(v_normal), u_toward_light), 0.0);
  float shade = v_color.a > 0.5 ? 1.0 : u_ambient + (1.0 - u_ambient) * lambert;
  frag = vec4(v_color.rgb * shade, 1.0);
})";

const char* const kOverlayVertex = R"(#version 330 core
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
uniform vec2 u_viewport;
out vec2 v_uv;
out vec4 v_color;
void main() {
  gl_Position = vec4(a_pos.x / u_viewport.x * 2.0 - 1.0, 1.0 - a_pos.y / u_viewport.y * 2.0, 0.0, 1.0);
  v_uv = a_uv;
  v_color = a_color;
})";

const char* const kOverlayFragment = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_tex;
uniform int u_rgba;  // 0: coverage atlas (red channel is alpha), 1: a picture
out vec4 frag;
void main() {
  vec4 t = texture(u_tex, v_uv);
  frag = u_rgba == 1 ? t * v_color : vec4(v_color.rgb, v_color.a * t.r);
})";

struct MeshVertex {
  float pos[3];
  float normal[3];
  float color[4];
};

struct OverlayVertex {
  float pos[2];
  float uv[2];
  float color[4];
};

struct AtlasEntry {
  GlyphAtlas glyphs;
  GLuint texture = 0;  // uploaded on first use
};

// A run of overlay triangles sharing one texture: a glyph atlas or a picture.
struct OverlayRun {
  AtlasEntry* atlas = nullptr;  // set when drawing from an atlas
  int picture = -1;             // index into pictures when drawing a picture
  std::size_t first = 0;
  std::size_t count = 0;
};

float unorm(std::uint8_t v) { return static_cast<float>(v) / 255.0f; }

GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    char log[1024] = {};
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("shader compile failed: ") + log);
  }
  return shader;
}

GLuint link_program(const char* vertex, const char* fragment) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == 0) {
    char log[1024] = {};
    glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("shader link failed: ") + log);
  }
  return program;
}

void check_size(int w, int h) {
  if (w < 1 || h < 1 || w > kMaxSizePx || h > kMaxSizePx) {
    throw std::runtime_error("Renderer: framebuffer size " + std::to_string(w) + "x" + std::to_string(h) +
                             " outside 1..8192");
  }
}

}  // namespace

struct Renderer::Impl {
  OSMesaContext context = nullptr;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> framebuffer;  // OSMesa colour buffer, bottom row first
  GLuint mesh_program = 0, overlay_program = 0;
  GLuint mesh_vao = 0, mesh_vbo = 0, overlay_vao = 0, overlay_vbo = 0;
  GLint u_view_proj = -1, u_toward_light = -1, u_ambient = -1, u_viewport = -1, u_tex = -1, u_rgba = -1;
  std::map<std::pair<int, int>, AtlasEntry> atlases;

  Rgba8 clear;
  Mat4 view_proj = Mat4::Identity();
  Vec3 toward_light = Vec3::Zero();
  float ambient = 0.35f;
  std::vector<MeshVertex> mesh;
  std::vector<OverlayVertex> overlay;
  std::vector<OverlayRun> runs;
  std::vector<Image> pictures;
  std::vector<std::uint8_t> row_scratch;

  void make_current() {
    if (OSMesaMakeCurrent(context, framebuffer.data(), GL_UNSIGNED_BYTE, width, height) == 0) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }

  void reset_frame(Rgba8 c) {
    clear = c;
    view_proj = Mat4::Identity();
    toward_light = normalize(Vec3{-0.4f, -0.5f, 0.8f});
    ambient = 0.35f;
    mesh.clear();
    overlay.clear();
    runs.clear();
    pictures.clear();
  }

  AtlasEntry& atlas(FontFace face, int size_px) {
    const auto key = std::make_pair(static_cast<int>(face), size_px);
    auto it = atlases.find(key);
    if (it == atlases.end()) {
      it = atlases.emplace(key, AtlasEntry{build_glyph_atlas(font_file(face), size_px), 0}).first;
    }
    return it->second;
  }

  // Overlay triangles go to the current run when it samples the same texture.
  void push_overlay(AtlasEntry* entry, int picture, const OverlayVertex* v, std::size_t n) {
    if (runs.empty() || runs.back().atlas != entry || runs.back().picture != picture) {
      runs.push_back({entry, picture, overlay.size(), 0});
    }
    overlay.insert(overlay.end(), v, v + n);
    runs.back().count += n;
  }

  // Untextured shapes sample the solid block of whichever atlas the last run used.
  void push_solid(const Vec2* corners, std::size_t n, Rgba8 c) {
    AtlasEntry* entry = nullptr;
    if (!runs.empty() && runs.back().atlas != nullptr) {
      entry = runs.back().atlas;
    } else {
      entry = &atlas(FontFace::sans, 14);
    }
    const float u = (static_cast<float>(entry->glyphs.white_x_px) + 0.5f) / static_cast<float>(entry->glyphs.width_px);
    const float v = (static_cast<float>(entry->glyphs.white_y_px) + 0.5f) / static_cast<float>(entry->glyphs.height_px);
    std::vector<OverlayVertex> verts(n);
    for (std::size_t i = 0; i < n; ++i) {
      verts[i] = {{corners[i].x, corners[i].y}, {u, v}, {unorm(c.r), unorm(c.g), unorm(c.b), unorm(c.a)}};
    }
    push_overlay(entry, -1, verts.data(), n);
  }

  void upload_atlas(AtlasEntry& entry) {
    if (entry.texture != 0) return;
    glGenTextures(1, &entry.texture);
    glBindTexture(GL_TEXTURE_2D, entry.texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, entry.glyphs.width_px, entry.glyphs.height_px, 0, GL_RED, GL_UNSIGNED_BYTE,
                 entry.glyphs.coverage.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }

  void draw_mesh() {
    if (mesh.empty()) return;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glUseProgram(mesh_program);
    glUniformMatrix4fv(u_view_proj, 1, GL_FALSE, view_proj.data());
    glUniform3f(u_toward_light, toward_light.x(), toward_light.y(), toward_light.z());
    glUniform1f(u_ambient, ambient);
    glBindVertexArray(mesh_vao);
    glBindBuffer(GL_ARRAY_BUFFER, mesh_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.size() * sizeof(MeshVertex)), mesh.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.size()));
  }

  void draw_overlay() {
    if (overlay.empty()) return;
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    // Colour blends over what is there; destination alpha stays opaque.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glUseProgram(overlay_program);
    glUniform2f(u_viewport, static_cast<float>(width), static_cast<float>(height));
    glUniform1i(u_tex, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(overlay_vao);
    glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(overlay.size() * sizeof(OverlayVertex)), overlay.data(),
                 GL_STREAM_DRAW);
    std::vector<GLuint> picture_textures(pictures.size(), 0);
    for (const OverlayRun& run : runs) {
      if (run.picture >= 0) {
        GLuint& tex = picture_textures[static_cast<std::size_t>(run.picture)];
        const Image& pic = pictures[static_cast<std::size_t>(run.picture)];
        if (tex == 0) {
          glGenTextures(1, &tex);
          glBindTexture(GL_TEXTURE_2D, tex);
          glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
          glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, pic.width_px, pic.height_px, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                       pic.rgba.data());
          glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
          glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
          glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
          glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        glBindTexture(GL_TEXTURE_2D, tex);
        glUniform1i(u_rgba, 1);
      } else {
        upload_atlas(*run.atlas);
        glBindTexture(GL_TEXTURE_2D, run.atlas->texture);
        glUniform1i(u_rgba, 0);
      }
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(run.first), static_cast<GLsizei>(run.count));
    }
    if (!picture_textures.empty()) {
      glDeleteTextures(static_cast<GLsizei>(picture_textures.size()), picture_textures.data());
    }
  }
};

namespace {

void set_mesh_attributes() {
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(offsetof(MeshVertex, pos)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<void*>(offsetof(MeshVertex, color)));
}

void set_overlay_attributes() {
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                        reinterpret_cast<void*>(offsetof(OverlayVertex, pos)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                        reinterpret_cast<void*>(offsetof(OverlayVertex, uv)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                        reinterpret_cast<void*>(offsetof(OverlayVertex, color)));
}

// Mesa's OSMesa picks its gallium driver from GALLIUM_DRIVER and crashes inside
// OSMesaCreateContextAttribs on one it cannot load (an unknown name, or zink without a
// Vulkan device), so the name is checked first. These two are the software rasterisers
// libOSMesa is built with; both give OpenGL 3.3 core.
void check_gallium_driver() {
  const char* driver = std::getenv("GALLIUM_DRIVER");
  if (driver == nullptr || *driver == '\0') return;
  const std::string name = driver;
  if (name != "llvmpipe" && name != "softpipe")
    throw std::runtime_error("GALLIUM_DRIVER=" + name +
                             " is not a driver OSMesa can render with here (llvmpipe or softpipe); unset it or set one "
                             "of those");
}

}  // namespace

Renderer::Renderer(int width_px, int height_px) : impl_(std::make_unique<Impl>()) {
  check_size(width_px, height_px);
  check_gallium_driver();
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (impl_->context == nullptr) throw std::runtime_error("OSMesaCreateContextAttribs: no OpenGL 3.3 core context");
  impl_->width = width_px;
  impl_->height = height_px;
  impl_->framebuffer.assign(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 4, 0);
  try {
    impl_->make_current();
    impl_->mesh_program = link_program(kMeshVertex, kMeshFragment);
    impl_->overlay_program = link_program(kOverlayVertex, kOverlayFragment);
  } catch (...) {
    OSMesaDestroyContext(impl_->context);
    throw;
  }
  Impl& m = *impl_;
  m.u_view_proj = glGetUniformLocation(m.mesh_program, "u_view_proj");
  m.u_toward_light = glGetUniformLocation(m.mesh_program, "u_toward_light");
  m.u_ambient = glGetUniformLocation(m.mesh_program, "u_ambient");
  m.u_viewport = glGetUniformLocation(m.overlay_program, "u_viewport");
  m.u_tex = glGetUniformLocation(m.overlay_program, "u_tex");
  m.u_rgba = glGetUniformLocation(m.overlay_program, "u_rgba");
  glGenVertexArrays(1, &m.mesh_vao);
  glGenBuffers(1, &m.mesh_vbo);
  glBindVertexArray(m.mesh_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.mesh_vbo);
  set_mesh_attributes();
  glGenVertexArrays(1, &m.overlay_vao);
  glGenBuffers(1, &m.overlay_vbo);
  glBindVertexArray(m.overlay_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.overlay_vbo);
  set_overlay_attributes();
  m.reset_frame({});
}

Renderer::~Renderer() {
  if (impl_ && impl_->context != nullptr) {
    impl_->make_current();
    for (auto& [key, entry] : impl_->atlases) {
      if (entry.texture != 0) glDeleteTextures(1, &entry.texture);
    }
    glDeleteBuffers(1, &impl_->mesh_vbo);
    glDeleteBuffers(1, &impl_->overlay_vbo);
    glDeleteVertexArrays(1, &impl_->mesh_vao);
    glDeleteVertexArrays(1, &impl_->overlay_vao);
    glDeleteProgram(impl_->mesh_program);
    glDeleteProgram(impl_->overlay_program);
    OSMesaDestroyContext(impl_->context);
  }
}

void Renderer::resize(int width_px, int height_px) {
  check_size(width_px, height_px);
  impl_->width = width_px;
  impl_->height = height_px;
  impl_->framebuffer.assign(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 4, 0);
  impl_->make_current();
}

int Renderer::width_px() const { return impl_->width; }
int Renderer::height_px() const { return impl_->height; }

std::string Renderer::gl_version() const {
  impl_->make_current();
  const auto* s = glGetString(GL_VERSION);
  return s != nullptr ? reinterpret_cast<const char*>(s) : "";
}

std::string Renderer::gl_renderer() const {
  impl_->make_current();
  const auto* s = glGetString(GL_RENDERER);
  return s != nullptr ? reinterpret_cast<const char*>(s) : "";
}

void Renderer::begin_frame(Rgba8 clear) { impl_->reset_frame(clear); }

void Renderer::set_camera(const Mat4& view_proj) { impl_->view_proj = view_proj; }

void Renderer::set_light(Vec3 toward_light, float ambient) {
  impl_->toward_light = normalize(toward_light);
  impl_->ambient = ambient;
}

void Renderer::quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Rgba8 color, bool emissive) {
  const Vec3 n = normalize((b - a).cross(c - a));
  const float rgba[4] = {unorm(color.r), unorm(color.g), unorm(color.b), emissive ? 1.0f : 0.0f};
  for (const Vec3& p : {a, b, c, a, c, d}) {
    impl_->mesh.push_back({{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}, {rgba[0], rgba[1], rgba[2], rgba[3]}});
  }
}

void Renderer::box(const Box& bx) {
  const Vec3 c = bx.center_m;
  const Vec3 h = bx.half_extent_m;
  auto p = [&](float sx, float sy, float sz) { return Vec3{c.x() + sx * h.x(), c.y() + sy * h.y(), c.z() + sz * h.z()}; };
  quad(p(1, -1, -1), p(1, 1, -1), p(1, 1, 1), p(1, -1, 1), bx.color, bx.emissive);      // +X
  quad(p(-1, 1, -1), p(-1, -1, -1), p(-1, -1, 1), p(-1, 1, 1), bx.color, bx.emissive);  // -X
  quad(p(1, 1, -1), p(-1, 1, -1), p(-1, 1, 1), p(1, 1, 1), bx.color, bx.emissive);      // +Y
  quad(p(-1, -1, -1), p(1, -1, -1), p(1, -1, 1), p(-1, -1, 1), bx.color, bx.emissive);  // -Y
  quad(p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1), bx.color, bx.emissive);      // +Z
  quad(p(-1, 1, -1), p(1, 1, -1), p(1, -1, -1), p(-1, -1, -1), bx.color, bx.emissive);  // -Z
}

void Renderer::rect(float x, float y, float w, float h, Rgba8 color) {
  const Vec2 v[6] = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y}, {x + w, y + h}, {x, y + h}};
  impl_->push_solid(v, 6, color);
}

void Renderer::rect_outline(float x, float y, float w, float h, float line_px, Rgba8 color) {
  rect(x, y, w, line_px, color);
  rect(x, y + h - line_px, w, line_px, color);
  rect(x, y + line_px, line_px, h - 2 * line_px, color);
  rect(x + w - line_px, y + line_px, line_px, h - 2 * line_px, color);
}

void Renderer::triangle(Vec2 a, Vec2 b, Vec2 c, Rgba8 color) {
  const Vec2 v[3] = {a, b, c};
  impl_->push_solid(v, 3, color);
}

void Renderer::line(Vec2 a, Vec2 b, float width, Rgba8 color) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len <= 0.0f) return;
  const float nx = -dy / len * width * 0.5f, ny = dx / len * width * 0.5f;
  const Vec2 v[6] = {{a.x + nx, a.y + ny}, {b.x + nx, b.y + ny}, {b.x - nx, b.y - ny},
                     {a.x + nx, a.y + ny}, {b.x - nx, b.y - ny}, {a.x - nx, a.y - ny}};
  impl_->push_solid(v, 6, color);
}

void Renderer::text(float x, float baseline_y, std::string_view utf8, int size_px, Rgba8 color, FontFace face) {
  AtlasEntry& entry = impl_->atlas(face, size_px);
  const GlyphAtlas& g = entry.glyphs;
  const float x0 = std::round(x), y0 = std::round(baseline_y);
  const float aw = static_cast<float>(g.width_px), ah = static_cast<float>(g.height_px);
  const float col[4] = {unorm(color.r), unorm(color.g), unorm(color.b), unorm(color.a)};
  std::vector<OverlayVertex> verts;
  int pen_26_6 = 0;
  for (char32_t c : decode_utf8(utf8)) {
    const Glyph& gl = g.glyph(c);
    if (gl.width_px > 0 && gl.height_px > 0) {
      const float left = x0 + static_cast<float>(((pen_26_6 + 32) >> 6) + gl.bearing_x_px);
      const float top = y0 - static_cast<float>(gl.bearing_y_px);
      const float right = left + static_cast<float>(gl.width_px), bottom = top + static_cast<float>(gl.height_px);
      const float u0 = static_cast<float>(gl.x_px) / aw, v0 = static_cast<float>(gl.y_px) / ah;
      const float u1 = static_cast<float>(gl.x_px + gl.width_px) / aw;
      const float v1 = static_cast<float>(gl.y_px + gl.height_px) / ah;
      const OverlayVertex q[6] = {{{left, top}, {u0, v0}, {col[0], col[1], col[2], col[3]}},
                                  {{right, top}, {u1, v0}, {col[0], col[1], col[2], col[3]}},
                                  {{right, bottom}, {u1, v1}, {col[0], col[1], col[2], col[3]}},
                                  {{left, top}, {u0, v0}, {col[0], col[1], col[2], col[3]}},
                                  {{right, bottom}, {u1, v1}, {col[0], col[1], col[2], col[3]}},
                                  {{left, bottom}, {u0, v1}, {col[0], col[1], col[2], col[3]}}};
      verts.insert(verts.end(), q, q + 6);
    }
    pen_26_6 += gl.advance_26_6;
  }
  if (!verts.empty()) impl_->push_overlay(&entry, -1, verts.data(), verts.size());
}

int Renderer::text_width(std::string_view utf8, int size_px, FontFace face) {
  return text_width_px(impl_->atlas(face, size_px).glyphs, utf8);
}

const GlyphAtlas& Renderer::atlas(FontFace face, int size_px) { return impl_->atlas(face, size_px).glyphs; }

void Renderer::image(int x, int y, const Image& picture) {
  if (picture.width_px == 0 || picture.height_px == 0) return;
  const int index = static_cast<int>(impl_->pictures.size());
  impl_->pictures.push_back(picture);
  const float l = static_cast<float>(x), t = static_cast<float>(y);
  const float r = l + static_cast<float>(picture.width_px), b = t + static_cast<float>(picture.height_px);
  const OverlayVertex q[6] = {{{l, t}, {0, 0}, {1, 1, 1, 1}}, {{r, t}, {1, 0}, {1, 1, 1, 1}},
                              {{r, b}, {1, 1}, {1, 1, 1, 1}}, {{l, t}, {0, 0}, {1, 1, 1, 1}},
                              {{r, b}, {1, 1}, {1, 1, 1, 1}}, {{l, b}, {0, 1}, {1, 1, 1, 1}}};
  impl_->push_overlay(nullptr, index, q, 6);
}

Image Renderer::finish() {
  Image out;
  finish_into(out);
  return out;
}

void Renderer::finish_into(Image& out) {
  Impl& m = *impl_;
  m.make_current();
  glViewport(0, 0, m.width, m.height);
  glClearColor(unorm(m.clear.r), unorm(m.clear.g), unorm(m.clear.b), 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  m.draw_mesh();
  m.draw_overlay();
  out.width_px = m.width;
  out.height_px = m.height;
  const std::size_t row_bytes = static_cast<std::size_t>(m.width) * 4;
  out.rgba.resize(row_bytes * static_cast<std::size_t>(m.height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, m.width, m.height, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  // GL rows run bottom-up; pictures run top-down.
  m.row_scratch.resize(row_bytes);
  for (int top = 0, bottom = m.height - 1; top < bottom; ++top, --bottom) {
    std::uint8_t* a = out.rgba.data() + static_cast<std::size_t>(top) * row_bytes;
    std::uint8_t* b = out.rgba.data() + static_cast<std::size_t>(bottom) * row_bytes;
    std::memcpy(m.row_scratch.data(), a, row_bytes);
    std::memcpy(a, b, row_bytes);
    std::memcpy(b, m.row_scratch.data(), row_bytes);
  }
  for (std::size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 255;
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) throw std::runtime_error("OpenGL error " + std::to_string(err) + " while drawing a frame");
}

}  // namespace satsim::render
