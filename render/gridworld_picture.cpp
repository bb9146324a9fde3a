#include "render/gridworld_picture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace satsim::render {
namespace {

constexpr Rgba8 kBackground{255, 255, 255};
constexpr Rgba8 kGridLine{190, 190, 190};
constexpr Rgba8 kLabel{30, 30, 30};

// Light-to-dark yellow-orange-brown ramp: black arrows stay visible on every value.
constexpr std::array<Rgba8, 5> kRamp = {Rgba8{255, 255, 229}, Rgba8{254, 227, 145}, Rgba8{254, 153, 41},
                                       Rgba8{217, 95, 14}, Rgba8{140, 45, 4}};

Rgba8 ramp(double t) {
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(kRamp.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), kRamp.size() - 2);
  const double f = t - static_cast<double>(i);
  auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
  };
  return {mix(kRamp[i].r, kRamp[i + 1].r), mix(kRamp[i].g, kRamp[i + 1].g), mix(kRamp[i].b, kRamp[i + 1].b)};
}

// Diverging blue-white-red ramp for values of both signs: white at 0, so a sign is seen at
// a glance (Q of a world with penalties runs from about -1 to 1).
constexpr std::array<Rgba8, 5> kDiverging = {Rgba8{33, 102, 172}, Rgba8{146, 197, 222}, Rgba8{247, 247, 247},
                                            Rgba8{244, 165, 130}, Rgba8{178, 24, 43}};

template <std::size_t N>
Rgba8 interpolate(const std::array<Rgba8, N>& stops, double t) {
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(N - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), N - 2);
  const double f = t - static_cast<double>(i);
  auto mix = [f](std::uint8_t a, std::uint8_t b) { return static_cast<std::uint8_t>(std::lround(a + (b - a) * f)); };
  return {mix(stops[i].r, stops[i + 1].r), mix(stops[i].g, stops[i + 1].g), mix(stops[i].b, stops[i + 1].b)};
}

// The heat scale of a picture: lo..hi on the ramp, or -m..m on the diverging ramp when the
// values have both signs.
struct HeatScale {
  double lo = 0.0, hi = 1.0;
  bool diverging = false;
  Rgba8 color(double v) const {
    return diverging ? interpolate(kDiverging, (v - lo) / (hi - lo)) : ramp((v - lo) / (hi - lo));
  }
};

HeatScale heat_scale(const std::vector<double>& heat) {
  HeatScale h;
  if (heat.empty()) return h;
  const auto [mn, mx] = std::minmax_element(heat.begin(), heat.end());
  if (*mn < 0.0 && *mx > 0.0) {
    const double m = std::max(-*mn, *mx);
    return {-m, m, true};
  }
  h.lo = *mn;
  h.hi = *mx > *mn ? *mx : *mn + 1.0;
  return h;
}

Rgba8 kind_color(CellKind k) {
  switch (k) {
    case CellKind::obstacle:
      return kGridObstacle;
    case CellKind::start:
      return kGridStart;
    case CellKind::goal:
      return kGridGoal;
    case CellKind::hazard:
      return kGridHazard;
    case CellKind::open:
    default:
      return kGridOpen;
  }
}

const char* kind_letter(CellKind k) {
  switch (k) {
    case CellKind::start:
      return "S";
    case CellKind::goal:
      return "G";
    case CellKind::hazard:
      return "H";
    default:
      return "";
  }
}

// Unit direction in picture coordinates (y down) of action bit index 0..3 = N, S, E, W.
constexpr std::array<Vec2, 4> kDirection = {Vec2{0, -1}, Vec2{0, 1}, Vec2{1, 0}, Vec2{-1, 0}};

void draw_arrow(Renderer& r, Vec2 c, Vec2 d, float cell) {
  const float shaft = 0.26f * cell, head = 0.14f * cell, half_head = 0.11f * cell;
  const Vec2 tip{c.x + d.x * (shaft + head), c.y + d.y * (shaft + head)};
  const Vec2 base{c.x + d.x * shaft, c.y + d.y * shaft};
  r.line(c, base, std::max(2.0f, 0.07f * cell), kGridArrow);
  const Vec2 n{-d.y, d.x};
  r.triangle(tip, {base.x + n.x * half_head, base.y + n.y * half_head}, {base.x - n.x * half_head, base.y - n.y * half_head},
             kGridArrow);
}

}  // namespace

void check_grid_picture(const GridPicture& pic) {
  if (pic.width < 1 || pic.height < 1) throw std::invalid_argument("GridPicture: width and height must be >= 1");
  const std::size_t n = static_cast<std::size_t>(pic.width) * static_cast<std::size_t>(pic.height);
  if (pic.cells.size() != n) throw std::invalid_argument("GridPicture.cells: expected width * height entries");
  if (!pic.action_mask.empty() && pic.action_mask.size() != n) {
    throw std::invalid_argument("GridPicture.action_mask: expected empty or width * height entries");
  }
  if (!pic.heat.empty() && pic.heat.size() != 4 * n) {
    throw std::invalid_argument("GridPicture.heat: expected empty or 4 * width * height entries");
  }
  for (const GridBump& b : pic.collisions) {
    if (b.x < 0 || b.y < 0 || b.x >= pic.width || b.y >= pic.height || b.action < 0 || b.action > 3)
      throw std::invalid_argument("GridPicture.collisions: outside the grid or not an action 0..3");
  }
  for (const GridCell& c : pic.trajectory) {
    if (c.x < 0 || c.y < 0 || c.x >= pic.width || c.y >= pic.height) {
      throw std::invalid_argument("GridPicture.trajectory: cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
                                  ") outside the grid");
    }
  }
}

GridLayout grid_layout(const GridPicture& pic, const GridPictureOptions& opt) {
  GridLayout l;
  l.cell_px = opt.cell_px;
  l.grid_x_px = opt.margin_px;
  l.grid_y_px = opt.margin_px + opt.title_px;
  l.width_px = 2 * opt.margin_px + pic.width * opt.cell_px + (pic.heat.empty() ? 0 : opt.colorbar_px);
  l.height_px = l.grid_y_px + pic.height * opt.cell_px + opt.margin_px;
  // A short grid still has room for the colour bar (60 px at least) and the wedge key under it.
  if (!pic.heat.empty()) l.height_px = std::max(l.height_px, l.grid_y_px + 22 + 60 + 26 + 44 + 4 + opt.margin_px);
  return l;
}

Image render_gridworld(Renderer& r, const GridPicture& pic, const GridPictureOptions& opt) {
  check_grid_picture(pic);
  if (opt.cell_px < 8) throw std::invalid_argument("GridPictureOptions.cell_px must be >= 8");
  const GridLayout l = grid_layout(pic, opt);
  if (r.width_px() != l.width_px || r.height_px() != l.height_px) r.resize(l.width_px, l.height_px);
  r.begin_frame(kBackground);
  const float cell = static_cast<float>(l.cell_px);
  auto cell_x = [&](int x) { return static_cast<float>(l.grid_x_px + x * l.cell_px); };
  auto cell_y = [&](int y) { return static_cast<float>(l.grid_y_px + y * l.cell_px); };
  const int font = std::max(9, l.cell_px / 3);

  const HeatScale scale = heat_scale(pic.heat);
  for (int y = 0; y < pic.height; ++y) {
    for (int x = 0; x < pic.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * pic.width + x);
      const CellKind kind = pic.cells[i];
      const float x0 = cell_x(x), y0 = cell_y(y);
      r.rect(x0, y0, cell, cell, kind_color(kind));
      if (!pic.heat.empty() && kind != CellKind::obstacle) {
        // Four wedges meeting at the centre, each coloured by its action's value.
        const Vec2 c{x0 + cell / 2, y0 + cell / 2};
        const Vec2 tl{x0, y0}, tr{x0 + cell, y0}, br{x0 + cell, y0 + cell}, bl{x0, y0 + cell};
        const std::array<std::array<Vec2, 2>, 4> edges = {{{tl, tr}, {br, bl}, {tr, br}, {bl, tl}}};
        const float inset = kind == CellKind::open ? 0.0f : 3.0f;
        for (int a = 0; a < 4; ++a) {
          auto pull = [&](Vec2 p) {
            return Vec2{p.x + (c.x > p.x ? inset : -inset), p.y + (c.y > p.y ? inset : -inset)};
          };
          const double v = pic.heat[4 * i + static_cast<std::size_t>(a)];
          r.triangle(c, pull(edges[static_cast<std::size_t>(a)][0]), pull(edges[static_cast<std::size_t>(a)][1]),
                     scale.color(v));
        }
      }
      const char* letter = kind_letter(kind);
      if (letter[0] != '\0') r.text(x0 + 3, y0 + static_cast<float>(font) + 1, letter, font, kLabel);
    }
  }
  for (int x = 0; x <= pic.width; ++x) r.rect(cell_x(x), cell_y(0), 1, cell * static_cast<float>(pic.height), kGridLine);
  for (int y = 0; y <= pic.height; ++y) r.rect(cell_x(0), cell_y(y), cell * static_cast<float>(pic.width), 1, kGridLine);

  if (!pic.action_mask.empty()) {
    for (int y = 0; y < pic.height; ++y) {
      for (int x = 0; x < pic.width; ++x) {
        const std::uint8_t mask = pic.action_mask[static_cast<std::size_t>(y * pic.width + x)];
        const Vec2 c{cell_x(x) + cell / 2, cell_y(y) + cell / 2};
        for (int a = 0; a < 4; ++a) {
          if (mask & (1u << a)) draw_arrow(r, c, kDirection[static_cast<std::size_t>(a)], cell);
        }
      }
    }
  }

  if (!pic.trajectory.empty()) {
    auto centre = [&](const GridCell& g) { return Vec2{cell_x(g.x) + cell / 2, cell_y(g.y) + cell / 2}; };
    const float w = std::max(2.0f, 0.09f * cell);
    for (std::size_t k = 1; k < pic.trajectory.size(); ++k) {
      r.line(centre(pic.trajectory[k - 1]), centre(pic.trajectory[k]), w, kGridTrajectory);
    }
    const Vec2 s = centre(pic.trajectory.front()), e = centre(pic.trajectory.back());
    r.rect(s.x - 1.5f * w, s.y - 1.5f * w, 3 * w, 3 * w, kGridTrajectory);
    r.rect_outline(e.x - 2 * w, e.y - 2 * w, 4 * w, 4 * w, std::max(1.0f, w / 2), kGridTrajectory);
  }

  // Collisions: a red bar along the edge the agent hit (drawn over the trajectory).
  const float bump_w = std::max(3.0f, 0.12f * cell);
  for (const GridBump& b : pic.collisions) {
    const float x0 = cell_x(b.x), y0 = cell_y(b.y);
    switch (b.action) {
      case 0: r.rect(x0, y0, cell, bump_w, kGridCollision); break;
      case 1: r.rect(x0, y0 + cell - bump_w, cell, bump_w, kGridCollision); break;
      case 2: r.rect(x0 + cell - bump_w, y0, bump_w, cell, kGridCollision); break;
      default: r.rect(x0, y0, bump_w, cell, kGridCollision); break;
    }
  }

  if (opt.title_px > 0 && !pic.title.empty()) {
    r.text(static_cast<float>(opt.margin_px), static_cast<float>(opt.margin_px + opt.title_px - 10), pic.title, 15,
           kLabel);
  }
  if (!pic.heat.empty()) {
    const float bx = cell_x(pic.width) + 18, by = cell_y(0) + 22;
    constexpr float kKeyPx = 44;  // the wedge key under the bar
    const float bh = std::max(60.0f, cell * static_cast<float>(pic.height) - 44 - kKeyPx - 30), bw = 16;
    r.text(bx, by - 8, pic.heat_title, 13, kLabel);
    const int steps = static_cast<int>(bh);
    for (int k = 0; k < steps; ++k) {
      const double t = 1.0 - static_cast<double>(k) / (steps - 1);
      r.rect(bx, by + static_cast<float>(k), bw, 1, scale.color(scale.lo + t * (scale.hi - scale.lo)));
    }
    r.rect_outline(bx - 1, by - 1, bw + 2, bh + 2, 1, kLabel);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", scale.hi);
    r.text(bx + bw + 4, by + 9, buf, 11, kLabel);
    std::snprintf(buf, sizeof buf, "%.3g", scale.lo);
    r.text(bx + bw + 4, by + bh, buf, 11, kLabel);
    if (scale.diverging) r.text(bx + bw + 4, std::round(by + bh / 2) + 4, "0", 11, kLabel);
    // Key: which wedge of a cell is which action.
    const float kx = bx, ky = by + bh + 26;
    r.text(kx, ky - 6, "wedge = action", 10, kLabel);
    const Vec2 c{kx + kKeyPx / 2, ky + kKeyPx / 2};
    const Vec2 tl{kx, ky}, tr{kx + kKeyPx, ky}, br{kx + kKeyPx, ky + kKeyPx}, bl{kx, ky + kKeyPx};
    const Rgba8 light{225, 225, 225}, dark{190, 190, 190};
    r.triangle(c, tl, tr, light);
    r.triangle(c, br, bl, light);
    r.triangle(c, tr, br, dark);
    r.triangle(c, bl, tl, dark);
    r.text(c.x - 4, ky + 13, "N", 10, kLabel);
    r.text(c.x - 3, ky + kKeyPx - 4, "S", 10, kLabel);
    r.text(kx + kKeyPx - 10, c.y + 4, "E", 10, kLabel);
    r.text(kx + 2, c.y + 4, "W", 10, kLabel);
  }
  return r.finish();
}

}  // namespace satsim::render
