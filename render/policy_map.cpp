#include "render/policy_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/chart_ink.h"

namespace satsim::render {
namespace {

constexpr Rgba8 kBackground = ink::kPaper;
constexpr Rgba8 kLabel = ink::kLabel;
constexpr Rgba8 kNote = ink::kNote;
constexpr Rgba8 kCellLine = ink::kPaper;  // cells parted by the page showing through
constexpr Rgba8 kCross{120, 120, 120};
constexpr int kCellPx = 46;
constexpr int kSmallCellPx = 17;
constexpr int kLeftPx = 96;     // row axis title and edge labels
constexpr int kTopPx = 70;      // title and legend
constexpr int kGapPx = 64;      // between the large map and the small ones
constexpr int kSmallGapPx = 22;
constexpr int kFontPx = 12;

constexpr std::array<Rgba8, 4> kActionColors = {Rgba8{236, 236, 236}, Rgba8{253, 174, 97}, Rgba8{215, 48, 39},
                                                Rgba8{120, 0, 60}};
constexpr std::array<const char*, 4> kActionLetters = {"", "S", "L", "X"};

// Sequential light-to-dark blue ramp for μ in 0..1.
constexpr std::array<Rgba8, 5> kMuRamp = {Rgba8{247, 251, 255}, Rgba8{198, 219, 239}, Rgba8{107, 174, 214},
                                         Rgba8{33, 113, 181}, Rgba8{8, 48, 107}};

// Colour of v on the ramp spanning lo..hi.
Rgba8 mu_color(double v, double lo, double hi) {
  const double u = hi > lo && std::isfinite(v) ? (v - lo) / (hi - lo) : 0.0;
  const double t = std::clamp(u, 0.0, 1.0) * static_cast<double>(kMuRamp.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), kMuRamp.size() - 2);
  const double f = t - static_cast<double>(i);
  auto mix = [f](std::uint8_t a, std::uint8_t b) { return static_cast<std::uint8_t>(std::lround(a + (b - a) * f)); };
  return {mix(kMuRamp[i].r, kMuRamp[i + 1].r), mix(kMuRamp[i].g, kMuRamp[i + 1].g), mix(kMuRamp[i].b, kMuRamp[i + 1].b)};
}

std::string edge_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", std::abs(v) < 5e-3 ? 0.0 : v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {  // 0.50 -> 0.5, 2.00 -> 2
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  if (s[0] == '-') s = "−" + s.substr(1);  // a true minus sign
  return s;
}

int rows_of(const PolicyMap& m) { return static_cast<int>(m.row_edges.size()) + 1; }
int cols_of(const PolicyMap& m) { return static_cast<int>(m.col_edges.size()) + 1; }

}  // namespace

Rgba8 policy_action_color(int action) {
  return kActionColors[static_cast<std::size_t>(std::clamp(action, 0, static_cast<int>(kActionColors.size()) - 1))];
}

PolicyCell policy_cell(const PolicyMap& m, int row, int col) {
  const int rows = rows_of(m);
  return {kLeftPx + col * kCellPx, kTopPx + (rows - 1 - row) * kCellPx, kCellPx};
}

void check_policy_map(const PolicyMap& m) {
  const std::size_t n = static_cast<std::size_t>(rows_of(m) * cols_of(m));
  if (m.action.size() != n) throw std::invalid_argument("PolicyMap.action: expected rows * cols entries");
  if (!m.visited.empty() && m.visited.size() != n) throw std::invalid_argument("PolicyMap.visited: expected empty or rows * cols");
  if (m.action_names.empty() || m.action_names.size() > kActionColors.size())
    throw std::invalid_argument("PolicyMap.action_names: 1 to 4 actions");
  for (int a : m.action)
    if (a < 0 || a >= static_cast<int>(m.action_names.size())) throw std::invalid_argument("PolicyMap.action: unknown action");
  for (const auto* mu : {&m.mu_a, &m.mu_r}) {
    if (!mu->empty() && mu->size() != m.action_names.size())
      throw std::invalid_argument("PolicyMap.mu_a / mu_r: expected empty or one map per action");
    for (const auto& v : *mu)
      if (v.size() != n) throw std::invalid_argument("PolicyMap.mu_a / mu_r: expected rows * cols values");
  }
}

Image render_policy_map(Renderer& r, const PolicyMap& m) {
  check_policy_map(m);
  const int rows = rows_of(m), cols = cols_of(m);
  const int actions = static_cast<int>(m.action_names.size());
  const bool small = !m.mu_a.empty() && !m.mu_r.empty();
  const int map_w = cols * kCellPx, map_h = rows * kCellPx;
  // Small maps at least 150 px wide, so their titles fit over them whatever the bin count.
  const int small_cell = std::max(kSmallCellPx, 150 / cols);
  const int small_w = cols * small_cell, small_h = rows * small_cell;
  const int small_x = kLeftPx + map_w + kGapPx;
  const int width = small ? small_x + actions * (small_w + kSmallGapPx) + 70 : kLeftPx + map_w + 30;
  const int block_h = std::max(map_h + 40, small ? 2 * (small_h + 40) + 30 : 0);
  const int height = kTopPx + block_h + 24;
  r.resize(width, height);
  r.begin_frame(kBackground);
  r.text(10, 20, m.title, 15, kLabel);

  // Legend: a swatch and name per action, the crossed-out mark.
  float lx = static_cast<float>(kLeftPx);
  for (int a = 0; a < actions; ++a) {
    r.rect(lx, 34, 14, 14, policy_action_color(a));
    r.rect_outline(lx, 34, 14, 14, 1, kNote);
    r.text(lx + 20, 46, m.action_names[static_cast<std::size_t>(a)], kFontPx, kLabel);
    lx += 20 + static_cast<float>(r.text_width(m.action_names[static_cast<std::size_t>(a)], kFontPx)) + 18;
  }
  if (!m.visited.empty()) {
    r.line({lx + 2, 36}, {lx + 12, 46}, 1.5f, kCross);
    r.line({lx + 12, 36}, {lx + 2, 46}, 1.5f, kCross);
    r.text(lx + 20, 46, "never visited in training", kFontPx, kLabel);
  }

  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      const std::size_t i = static_cast<std::size_t>(row * cols + col);
      const PolicyCell c = policy_cell(m, row, col);
      const float x = static_cast<float>(c.x), y = static_cast<float>(c.y), s = static_cast<float>(c.size);
      const int a = m.action[i];
      r.rect(x, y, s, s, policy_action_color(a));
      const char* letter = kActionLetters[static_cast<std::size_t>(a)];
      const Rgba8 ink = a >= 2 ? Rgba8{255, 255, 255} : kLabel;
      r.text(x + (s - static_cast<float>(r.text_width(letter, 16))) / 2, y + s / 2 + 6, letter, 16, ink);
      if (!m.visited.empty() && !m.visited[i]) {
        r.line({x + 8, y + 8}, {x + s - 8, y + s - 8}, 1.5f, kCross);
        r.line({x + s - 8, y + 8}, {x + 8, y + s - 8}, 1.5f, kCross);
      }
    }
  }
  for (int k = 0; k <= cols; ++k) r.rect(static_cast<float>(kLeftPx + k * kCellPx), kTopPx, 1, static_cast<float>(map_h), kCellLine);
  for (int k = 0; k <= rows; ++k) r.rect(kLeftPx, static_cast<float>(kTopPx + k * kCellPx), static_cast<float>(map_w), 1, kCellLine);
  r.rect_outline(kLeftPx - 1, kTopPx - 1, static_cast<float>(map_w + 2), static_cast<float>(map_h + 2), 1, kLabel);

  // Bin edges on the boundaries between bins; the axes' titles.
  for (std::size_t k = 0; k < m.row_edges.size(); ++k) {
    const float y = static_cast<float>(kTopPx + (rows - 1 - static_cast<int>(k)) * kCellPx);
    const std::string t = edge_text(m.row_edges[k]);
    r.rect(kLeftPx - 5, y, 5, 1, kLabel);
    r.text(static_cast<float>(kLeftPx - 8 - r.text_width(t, kFontPx)), y + 4, t, kFontPx, kLabel);
  }
  for (std::size_t k = 0; k < m.col_edges.size(); ++k) {
    const float x = static_cast<float>(kLeftPx + (static_cast<int>(k) + 1) * kCellPx);
    const std::string t = edge_text(m.col_edges[k]);
    r.rect(x, static_cast<float>(kTopPx + map_h), 1, 5, kLabel);
    r.text(x - static_cast<float>(r.text_width(t, kFontPx)) / 2, static_cast<float>(kTopPx + map_h + 18), t, kFontPx, kLabel);
  }
  r.text(static_cast<float>(kLeftPx + (map_w - r.text_width(m.col_axis, kFontPx)) / 2),
         static_cast<float>(kTopPx + map_h + 36), m.col_axis, kFontPx, kLabel);
  r.text(10, static_cast<float>(kTopPx - 6), m.row_axis, kFontPx, kLabel);
  r.text(10, static_cast<float>(kTopPx + block_h + 12),
         "Each cell is one state bin; tick labels are the bin edges (a bin holds lower edge ≤ x < upper edge).",
         11, kNote);

  if (small) {
    // One scale for all small maps, spanning their values: μ of three actions sit near 1/3,
    // and a fixed 0..1 scale would paint them all one colour.
    double lo = 1.0, hi = 0.0;
    for (const auto* mu : {&m.mu_a, &m.mu_r})
      for (const auto& v : *mu)
        for (double x : v)
          if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
    if (!(hi > lo)) lo = 0.0, hi = 1.0;
    for (int which = 0; which < 2; ++which) {
      const auto& mu = which == 0 ? m.mu_a : m.mu_r;
      const int y0 = kTopPx + which * (small_h + 40);
      for (int a = 0; a < actions; ++a) {
        const int x0 = small_x + a * (small_w + kSmallGapPx);
        const std::string t = std::string(which == 0 ? "μA" : "μR") + ", " + m.action_names[static_cast<std::size_t>(a)];
        r.text(static_cast<float>(x0), static_cast<float>(y0 - 6), t, 11, kLabel);
        for (int row = 0; row < rows; ++row)
          for (int col = 0; col < cols; ++col)
            r.rect(static_cast<float>(x0 + col * small_cell), static_cast<float>(y0 + (rows - 1 - row) * small_cell),
                   static_cast<float>(small_cell), static_cast<float>(small_cell),
                   mu_color(mu[static_cast<std::size_t>(a)][static_cast<std::size_t>(row * cols + col)], lo, hi));
        r.rect_outline(static_cast<float>(x0 - 1), static_cast<float>(y0 - 1), static_cast<float>(small_w + 2),
                       static_cast<float>(small_h + 2), 1, kNote);
      }
    }
    // One colour bar for every small map.
    const float bx = static_cast<float>(small_x + actions * (small_w + kSmallGapPx)), by = kTopPx;
    const float bh = static_cast<float>(2 * small_h + 40);
    for (int k = 0; k < static_cast<int>(bh); ++k)
      r.rect(bx, by + static_cast<float>(k), 12, 1, mu_color(hi - (hi - lo) * k / (bh - 1), lo, hi));
    r.rect_outline(bx - 1, by - 1, 14, bh + 2, 1, kNote);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", hi);
    r.text(bx + 16, by + 9, buf, 11, kLabel);
    std::snprintf(buf, sizeof buf, "%.2f", lo);
    r.text(bx + 16, by + bh, buf, 11, kLabel);
    const float note_y = static_cast<float>(kTopPx + 2 * (small_h + 40) + 4);
    r.text(static_cast<float>(small_x), note_y, "Small maps: the left map's axes. μA acceptability, μR rejectability", 11, kNote);
    r.text(static_cast<float>(small_x), note_y + 15, "(G and L normalised per state: each sums to 1 over the actions).", 11, kNote);
  }
  return r.finish();
}

}  // namespace satsim::render
