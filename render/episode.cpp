#include "render/episode.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <span>
#include <stdexcept>

#include "render/png_io.h"
#include "render/renderer.h"

namespace satsim::render {
namespace {

constexpr Rgba8 kSheetBackground{250, 250, 250};
constexpr Rgba8 kSheetText{30, 30, 30};
constexpr int kSheetPadPx = 8;
constexpr int kCaptionPx = 18;
constexpr int kHeaderPx = 26;

void check_options(const EpisodeRenderOptions& opt) {
  if (!(opt.segment_s > 0.0)) throw std::invalid_argument("EpisodeRenderOptions.segment_s must be > 0");
  if (opt.min_event_gap_s < 0.0) throw std::invalid_argument("EpisodeRenderOptions.min_event_gap_s must be >= 0");
  if (opt.filmstrip_columns < 1) throw std::invalid_argument("EpisodeRenderOptions.filmstrip_columns must be >= 1");
  if (opt.thumbnail_width_px < 16) throw std::invalid_argument("EpisodeRenderOptions.thumbnail_width_px must be >= 16");
  if (opt.max_thumbnails < 1) throw std::invalid_argument("EpisodeRenderOptions.max_thumbnails must be >= 1");
  if (opt.scene.width_px < 16 || opt.scene.height_px < 16) {
    throw std::invalid_argument("EpisodeRenderOptions.scene size must be at least 16x16");
  }
}

std::string reasons_text(unsigned reasons) {
  std::string s;
  if (reasons & kSnapCollision) s += " collision";
  if (reasons & kSnapDanger) s += " danger";
  if (reasons & kSnapAction) s += " action";
  return s;
}

// Picks at most `n` of `items` spread evenly, first and last included.
std::vector<const SnapshotPlan*> sample_evenly(const std::vector<const SnapshotPlan*>& items, int n) {
  if (static_cast<int>(items.size()) <= n) return items;
  std::vector<const SnapshotPlan*> out;
  for (int k = 0; k < n; ++k) {
    const std::size_t i = n == 1 ? 0 : static_cast<std::size_t>(k) * (items.size() - 1) / static_cast<std::size_t>(n - 1);
    out.push_back(items[i]);
  }
  return out;
}

Image render_filmstrip(Renderer& r, int segment, double t0, double t1, const std::vector<const SnapshotPlan*>& snaps,
                       const std::vector<Image>& thumbs, std::span<const car::StepRecord> seg_records,
                       const EpisodeRenderOptions& opt) {
  const int cols = opt.filmstrip_columns;
  const int tw = opt.thumbnail_width_px;
  const int th = tw * opt.scene.height_px / opt.scene.width_px;
  const int rows = snaps.empty() ? 0 : (static_cast<int>(snaps.size()) + cols - 1) / cols;
  const int width = cols * tw + (cols + 1) * kSheetPadPx;
  TimeSeriesOptions ts;
  ts.width_px = width;
  ts.panel_height_px = opt.strip_panel_height_px;
  ts.danger_headway_s = opt.scene.danger_headway_s;
  ts.danger_inverse_ttc_per_s = opt.scene.danger_inverse_ttc_per_s;
  ts.max_haptic_force_N = opt.scene.max_haptic_force_N;
  const int grid_h = rows * (th + kCaptionPx + kSheetPadPx);
  const int height = kHeaderPx + grid_h + time_series_height_px(ts);
  r.resize(width, height);
  r.begin_frame(kSheetBackground);
  char header[128];
  std::snprintf(header, sizeof(header), "segment %d: %.1f - %.1f s   (%zu snapshots)", segment, t0, t1, snaps.size());
  r.text(kSheetPadPx, 18, header, 13, kSheetText);
  for (std::size_t i = 0; i < snaps.size(); ++i) {
    const int col = static_cast<int>(i) % cols, row = static_cast<int>(i) / cols;
    const int x = kSheetPadPx + col * (tw + kSheetPadPx);
    const int y = kHeaderPx + row * (th + kCaptionPx + kSheetPadPx);
    r.image(x, y, thumbs[i]);
    char caption[96];
    std::snprintf(caption, sizeof(caption), "%.3f s%s", snaps[i]->time_s, reasons_text(snaps[i]->reasons).c_str());
    r.text(static_cast<float>(x), static_cast<float>(y + th + 13), caption, 11, kSheetText);
  }
  draw_time_series(r, seg_records, t0, t1, 0, kHeaderPx + grid_h, ts);
  return r.finish();
}

}  // namespace

std::string snapshot_file_name(double time_s, unsigned reasons) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "snap_t%08.3fs", time_s);
  std::string name = buf;
  if (reasons & kSnapCollision) name += "_collision";
  if (reasons & kSnapDanger) name += "_danger";
  if (reasons & kSnapAction) name += "_action";
  return name + ".png";
}

std::string filmstrip_file_name(int segment) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "filmstrip_seg%03d.png", segment);
  return buf;
}

std::vector<SnapshotPlan> plan_snapshots(const std::vector<car::StepRecord>& recs, const EpisodeRenderOptions& opt) {
  check_options(opt);
  std::vector<SnapshotPlan> plans;
  double next_periodic = 0.0;
  // Last time an event of each kind was snapped; far in the past at the start.
  std::map<unsigned, double> last_event = {{kSnapCollision, -1e300}, {kSnapDanger, -1e300}, {kSnapAction, -1e300}};
  for (std::size_t i = 0; i < recs.size(); ++i) {
    const car::StepRecord& rec = recs[i];
    const car::StepRecord* prev = i > 0 ? &recs[i - 1] : nullptr;
    unsigned reasons = 0;
    if (opt.snapshot_every_s > 0.0 && rec.time_s >= next_periodic - 1e-9) {
      reasons |= kSnapPeriodic;
      while (next_periodic <= rec.time_s + 1e-9) next_periodic += opt.snapshot_every_s;
    }
    const bool in_danger = rec.headway_s < opt.scene.danger_headway_s;
    const bool was_in_danger = prev != nullptr && prev->headway_s < opt.scene.danger_headway_s;
    unsigned events = 0;
    if (rec.collision != 0 && (prev == nullptr || prev->collision == 0)) events |= kSnapCollision;
    if (in_danger && !was_in_danger) events |= kSnapDanger;
    if (prev != nullptr && rec.action != prev->action) events |= kSnapAction;
    for (auto& [kind, last_t] : last_event) {
      if ((events & kind) && rec.time_s - last_t >= opt.min_event_gap_s) {
        reasons |= kind;
        last_t = rec.time_s;
      }
    }
    if (reasons != 0) plans.push_back({i, rec.time_s, reasons, snapshot_file_name(rec.time_s, reasons)});
  }
  return plans;
}

std::vector<std::filesystem::path> render_episode(const std::vector<car::StepRecord>& recs,
                                                  const EpisodeRenderOptions& opt,
                                                  const std::filesystem::path& out_dir) {
  const std::vector<SnapshotPlan> plans = plan_snapshots(recs, opt);
  std::filesystem::create_directories(out_dir);
  std::vector<std::filesystem::path> written;
  if (recs.empty()) return written;
  Renderer r(opt.scene.width_px, opt.scene.height_px);
  const int tw = opt.thumbnail_width_px;
  const int th = tw * opt.scene.height_px / opt.scene.width_px;

  const double t_first = recs.front().time_s, t_last = recs.back().time_s;
  const int first_seg = static_cast<int>(std::floor(t_first / opt.segment_s));
  const int last_seg = static_cast<int>(std::floor(t_last / opt.segment_s));
  std::vector<std::vector<const SnapshotPlan*>> by_segment(static_cast<std::size_t>(last_seg - first_seg + 1));
  for (const SnapshotPlan& p : plans) {
    const int seg = std::clamp(static_cast<int>(std::floor(p.time_s / opt.segment_s)), first_seg, last_seg);
    by_segment[static_cast<std::size_t>(seg - first_seg)].push_back(&p);
  }

  std::map<std::size_t, Image> thumbs;  // by record index, only for snapshots shown on a filmstrip
  std::vector<std::vector<const SnapshotPlan*>> shown(by_segment.size());
  for (std::size_t s = 0; s < by_segment.size(); ++s) shown[s] = sample_evenly(by_segment[s], opt.max_thumbnails);
  std::map<std::size_t, bool> wanted_thumb;
  for (const auto& seg : shown) {
    for (const SnapshotPlan* p : seg) wanted_thumb[p->record_index] = true;
  }
  if (opt.write_snapshots) {
    for (const SnapshotPlan& p : plans) {
      const std::filesystem::path path = out_dir / p.file_name;
      write_png(path, render_snapshot(r, recs[p.record_index], opt.scene));
      written.push_back(path);
    }
  }
  // Thumbnails are drawn at their own size rather than shrunk from the snapshot: the HUD
  // then lays out for the small picture (hud_layout keeps its text readable).
  SceneOptions thumb_scene = opt.scene;
  thumb_scene.width_px = tw;
  thumb_scene.height_px = th;
  for (const auto& [index, wanted] : wanted_thumb) thumbs[index] = render_snapshot(r, recs[index], thumb_scene);

  for (std::size_t s = 0; s < shown.size(); ++s) {
    const int seg = first_seg + static_cast<int>(s);
    const double t0 = std::max(t_first, seg * opt.segment_s);
    const double t1 = std::min(t_last, (seg + 1) * opt.segment_s);
    const auto lo = std::lower_bound(recs.begin(), recs.end(), seg * opt.segment_s,
                                     [](const car::StepRecord& a, double t) { return a.time_s < t; });
    const auto hi = std::lower_bound(lo, recs.end(), (seg + 1) * opt.segment_s,
                                     [](const car::StepRecord& a, double t) { return a.time_s < t; });
    std::vector<Image> seg_thumbs;
    for (const SnapshotPlan* p : shown[s]) seg_thumbs.push_back(thumbs.at(p->record_index));
    const Image sheet = render_filmstrip(r, seg, t0, t1, shown[s], seg_thumbs,
                                         std::span<const car::StepRecord>(recs.data() + (lo - recs.begin()), static_cast<std::size_t>(hi - lo)), opt);
    const std::filesystem::path path = out_dir / filmstrip_file_name(seg);
    write_png(path, sheet);
    written.push_back(path);
  }
  return written;
}

}  // namespace satsim::render
