#pragma once
// An off-screen OpenGL 3.3 core renderer on OSMesa (llvmpipe: no display, no GPU).
//
// A frame is described, then drawn by finish(): lit 3D geometry (boxes and quads)
// first, then a 2D overlay (rectangles, lines, triangles, text, pictures) drawn in
// call order on top. GL stays inside renderer.cpp; this header is plain C++.
//
// Output does not depend on LP_NUM_THREADS (llvmpipe bins by tile, each tile is
// rasterised the same way by whichever thread takes it); the tests check that.

#include <memory>
#include <string>
#include <string_view>

#include "render/camera.h"
#include "render/font_atlas.h"
#include "render/image.h"

namespace satsim::render {

struct Box {
  Vec3 center_m = Vec3::Zero();
  Vec3 half_extent_m = Vec3::Zero();
  Rgba8 color;
  bool emissive = false;  // lights do not shade: drawn at full colour
};

class Renderer {
 public:
  // Creates the OSMesa context and a width_px x height_px RGBA framebuffer with depth.
  // Throws std::runtime_error if OSMesa cannot give a 3.3 core context, sizes are out of range,
  // or GALLIUM_DRIVER names a driver other than llvmpipe or softpipe (Mesa would crash on it).
  Renderer(int width_px, int height_px);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Changes the framebuffer size (1..8192 each way); the context and font textures are kept.
  void resize(int width_px, int height_px);
  int width_px() const;
  int height_px() const;
  std::string gl_version() const;   // e.g. "4.5 (Core Profile) Mesa 22.3.6"
  std::string gl_renderer() const;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

  // Starts a frame cleared to `clear`; drops anything queued and resets camera and light.
  void begin_frame(Rgba8 clear);

  // --- 3D, in world metres ---
  void set_camera(const Mat4& view_proj);
  // Directional light: `toward_light` points from the scene to the light; ambient in 0..1.
  void set_light(Vec3 toward_light, float ambient);
  void box(const Box& b);
  // Planar quad a-b-c-d; its normal is (b-a) x (c-a), which should face the camera's side lit.
  void quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Rgba8 color, bool emissive = false);

  // --- 2D overlay, in pixels from the top-left corner (x right, y down) ---
  void rect(float x, float y, float w, float h, Rgba8 color);
  void rect_outline(float x, float y, float w, float h, float line_px, Rgba8 color);
  void triangle(Vec2 a, Vec2 b, Vec2 c, Rgba8 color);
  void line(Vec2 a, Vec2 b, float width_px, Rgba8 color);
  // One line of text with its baseline at y; x and y are rounded to whole pixels.
  void text(float x, float baseline_y, std::string_view utf8, int size_px, Rgba8 color,
            FontFace face = FontFace::sans);
  int text_width(std::string_view utf8, int size_px, FontFace face = FontFace::sans);
  const GlyphAtlas& atlas(FontFace face, int size_px);
  // Draws `picture` 1:1 with its top-left corner at (x, y).
  void image(int x, int y, const Image& picture);

  // Draws the queued frame and reads it back (rows top-down, alpha 255).
  Image finish();
  // The same into `out`, reusing its storage when the size matches (no allocation per frame).
  void finish_into(Image& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace satsim::render
