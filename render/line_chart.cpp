#include "render/line_chart.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "render/axis_ticks.h"
#include "render/chart_ink.h"

namespace satsim::render {
namespace {

constexpr Rgba8 kBackground = ink::kPaper;
constexpr Rgba8 kPlotArea = ink::kPaper;
constexpr Rgba8 kAxis = ink::kAxis;
constexpr Rgba8 kGrid{228, 228, 228};
constexpr Rgba8 kLabel = ink::kLabel;
constexpr Rgba8 kNote = ink::kNote;
constexpr int kTitleFontPx = 15;  // sizes shared with the gridworld pictures: one glyph atlas each
constexpr int kFontPx = 13;
constexpr int kNoteFontPx = 11;
constexpr int kLeftPx = 62;     // room for y tick labels
constexpr int kRightPx = 26;    // room for the last x tick label
constexpr int kTopPx = 46;      // title and the y label / legend row
constexpr int kBottomPx = 50;   // x ticks, x label and the note
constexpr std::uint8_t kBandAlpha = 56;

// Okabe-Ito colours: told apart with every common colour-vision deficiency.
constexpr std::array<Rgba8, 7> kSeriesColors = {Rgba8{0, 114, 178},  Rgba8{213, 94, 0},   Rgba8{0, 158, 115},
                                                Rgba8{204, 121, 167}, Rgba8{230, 159, 0}, Rgba8{86, 180, 233},
                                                Rgba8{0, 0, 0}};

struct Scale {
  ChartArea plot;
  double x0, x1, y0, y1;
  float px(double x) const { return static_cast<float>(plot.x + (x - x0) / (x1 - x0) * plot.w); }
  float py(double y) const {
    const double c = std::isfinite(y) ? std::clamp(y, y0, y1) : y0;
    return static_cast<float>(plot.y + plot.h - (c - y0) / (y1 - y0) * plot.h);
  }
};

std::pair<double, double> x_range(const LineChart& c) {
  if (!c.categories.empty()) return {-0.5, static_cast<double>(c.categories.size()) - 0.5};
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : c.series)
    for (double x : s.x) lo = std::min(lo, x), hi = std::max(hi, x);
  for (const auto& m : c.marks) lo = std::min(lo, m.x), hi = std::max(hi, m.x);
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (!(hi > lo)) return {lo - 0.5, hi + 0.5};
  return {lo, hi};
}

void dashed_vertical(Renderer& r, float x, float y0, float y1, Rgba8 c) {
  for (float y = y0; y < y1; y += 7) r.rect(x, y, 2, std::min(4.0f, y1 - y), c);
}

// Pixel offset of series k of n among the points of one category.
float category_offset(std::size_t k, std::size_t n, float category_w) {
  const float step = std::min(16.0f, 0.7f * category_w / static_cast<float>(n));
  return (static_cast<float>(k) - static_cast<float>(n - 1) / 2.0f) * step;
}

void check(const LineChart& c) {
  for (const auto& s : c.series) {
    if (s.x.size() != s.y.size()) throw std::invalid_argument("LineChart series '" + s.label + "': x and y differ in length");
    if (!s.lo.empty() && (s.lo.size() != s.y.size() || s.hi.size() != s.y.size()))
      throw std::invalid_argument("LineChart series '" + s.label + "': lo and hi must be empty or one per point");
  }
}

}  // namespace

Rgba8 series_color(std::size_t index) { return kSeriesColors[index % kSeriesColors.size()]; }

ChartArea plot_area(const LineChart&, const ChartArea& a) {
  return {a.x + kLeftPx, a.y + kTopPx, std::max(10, a.w - kLeftPx - kRightPx), std::max(10, a.h - kTopPx - kBottomPx)};
}

std::pair<double, double> chart_y_range(const LineChart& c) {
  double lo = 0.0, hi = 0.0;  // the axis starts at 0 unless the data go below it
  for (const auto& s : c.series) {
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      for (double v : {s.y[i], s.lo.empty() ? s.y[i] : s.lo[i], s.hi.empty() ? s.y[i] : s.hi[i]}) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (!(hi > lo)) hi = lo + 1.0;
  const double pad = 0.05 * (hi - lo);
  if (lo < 0.0) lo -= pad;
  hi += pad;
  return {c.y_min.value_or(lo), c.y_max.value_or(hi)};
}

void draw_line_chart(Renderer& r, const LineChart& c, const ChartArea& area) {
  check(c);
  const ChartArea plot = plot_area(c, area);
  const auto [x0, x1] = x_range(c);
  const auto [y0, y1] = chart_y_range(c);
  const Scale sc{plot, x0, x1, y0, y1};
  const float fx = static_cast<float>(plot.x), fy = static_cast<float>(plot.y);
  const float fw = static_cast<float>(plot.w), fh = static_cast<float>(plot.h);

  r.rect(static_cast<float>(area.x), static_cast<float>(area.y), static_cast<float>(area.w),
         static_cast<float>(area.h), kBackground);
  r.text(static_cast<float>(area.x + 8), static_cast<float>(area.y + 18), c.title, kTitleFontPx, kLabel);
  r.rect(fx, fy, fw, fh, kPlotArea);

  const double ystep = nice_step(y1 - y0, std::max(2, plot.h / 45));
  for (double t : tick_values(y0, y1, ystep)) {
    const float yy = std::round(sc.py(t));
    r.rect(fx, yy, fw, 1, kGrid);
    const std::string label = tick_label(t, ystep);
    r.text(fx - 5 - static_cast<float>(r.text_width(label, kFontPx)), yy + 4, label, kFontPx, kLabel);
  }
  const float axis_y = fy + fh;
  if (c.categories.empty()) {
    const double xstep = nice_step(x1 - x0, std::max(2, plot.w / 90));
    for (double t : tick_values(x0, x1, xstep)) {
      const float xx = std::round(sc.px(t));
      r.rect(xx, fy, 1, fh, kGrid);
      r.rect(xx, axis_y + 1, 1, 4, kAxis);
      const std::string label = tick_label(t, xstep);
      r.text(xx - static_cast<float>(r.text_width(label, kFontPx)) / 2, axis_y + 17, label, kFontPx, kLabel);
    }
  } else {
    for (std::size_t k = 0; k < c.categories.size(); ++k) {
      const float xx = std::round(sc.px(static_cast<double>(k)));
      r.rect(xx, axis_y + 1, 1, 4, kAxis);
      const std::string& label = c.categories[k];
      r.text(xx - static_cast<float>(r.text_width(label, kFontPx)) / 2, axis_y + 17, label, kFontPx, kLabel);
    }
  }

  for (const auto& m : c.marks) dashed_vertical(r, std::round(sc.px(m.x)) - 1, fy, fy + fh, m.color);

  const float category_w = c.categories.empty() ? 0.0f : fw / static_cast<float>(c.categories.size());
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const ChartSeries& s = c.series[k];
    const float dx = c.categories.empty() ? 0.0f : category_offset(k, c.series.size(), category_w);
    auto px = [&](std::size_t i) { return sc.px(s.x[i]) + dx; };
    const Rgba8 band{s.color.r, s.color.g, s.color.b, kBandAlpha};
    if (s.line && !s.lo.empty()) {
      for (std::size_t i = 1; i < s.x.size(); ++i) {
        const Vec2 a{px(i - 1), sc.py(s.lo[i - 1])}, b{px(i), sc.py(s.lo[i])};
        const Vec2 d{px(i), sc.py(s.hi[i])}, e{px(i - 1), sc.py(s.hi[i - 1])};
        r.triangle(a, b, d, band);
        r.triangle(a, d, e, band);
      }
    }
    if (s.line) {
      for (std::size_t i = 1; i < s.x.size(); ++i)
        r.line({px(i - 1), sc.py(s.y[i - 1])}, {px(i), sc.py(s.y[i])}, 2.0f, s.color);
    }
    if (!s.line) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        const float xx = std::round(px(i));
        if (!s.lo.empty() && s.hi[i] > s.lo[i]) {  // a zero-width interval is no interval: no bar
          const float top = sc.py(s.hi[i]), bottom = sc.py(s.lo[i]);
          r.rect(xx - 1, top, 2, std::max(1.0f, bottom - top), s.color);
          r.rect(xx - 4, std::round(top), 8, 2, s.color);
          r.rect(xx - 4, std::round(bottom) - 1, 8, 2, s.color);
        }
        const float yy = std::round(sc.py(s.y[i]));
        r.rect(xx - 3.5f, yy - 3.5f, 7, 7, s.color);
      }
    }
  }
  r.rect_outline(fx - 1, fy - 1, fw + 2, fh + 2, 1, kAxis);
  float label_y = fy + 3;  // mark labels stack downwards, so close marks do not overwrite each other
  for (const auto& m : c.marks) {
    if (m.label.empty()) continue;
    const float xx = std::round(sc.px(m.x));
    const float w = static_cast<float>(r.text_width(m.label, kNoteFontPx));
    // Right of the line, or left of it when it is near the right edge.
    const float tx = xx + 5 + w < fx + fw ? xx + 5 : xx - 5 - w;
    r.rect(tx - 2, label_y, w + 4, 14, {255, 255, 255, 220});
    r.text(tx, label_y + 11, m.label, kNoteFontPx, m.color);
    label_y += 15;
  }

  // The y label above the axis (text is not rotated), the legend right of it.
  const float row_y = static_cast<float>(area.y + kTopPx - 8);
  r.text(static_cast<float>(area.x + 8), row_y, c.y_label, kFontPx, kLabel);
  float lx = static_cast<float>(area.x + 8 + r.text_width(c.y_label, kFontPx) + 24);
  for (const auto& s : c.series) {
    if (s.label.empty()) continue;
    if (s.line) r.rect(lx, row_y - 5, 18, 3, s.color);
    else r.rect(lx + 6, row_y - 7, 7, 7, s.color);
    r.text(lx + 22, row_y, s.label, kFontPx, kLabel);
    lx += 22 + static_cast<float>(r.text_width(s.label, kFontPx)) + 16;
  }
  const float xl_w = static_cast<float>(r.text_width(c.x_label, kFontPx));
  r.text(fx + (fw - xl_w) / 2, axis_y + 32, c.x_label, kFontPx, kLabel);
  r.text(static_cast<float>(area.x + 8), axis_y + 46, c.note, kNoteFontPx, kNote);
}

Image render_chart_grid(Renderer& r, const std::vector<LineChart>& charts, int columns, int panel_w, int panel_h,
                        const std::string& header) {
  if (columns < 1 || panel_w < 120 || panel_h < 120) throw std::invalid_argument("render_chart_grid: panels too small");
  const int rows = (static_cast<int>(charts.size()) + columns - 1) / columns;
  const int header_h = header.empty() ? 0 : 28;
  const int width = columns * panel_w, height = header_h + std::max(1, rows) * panel_h;
  r.resize(width, height);
  r.begin_frame(kBackground);
  if (!header.empty()) r.text(8, 20, header, 15, kLabel);
  for (std::size_t i = 0; i < charts.size(); ++i) {
    const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    draw_line_chart(r, charts[i], {col * panel_w, header_h + row * panel_h, panel_w, panel_h});
  }
  return r.finish();
}

}  // namespace satsim::render
