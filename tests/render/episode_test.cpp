#include "render/episode.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "render/png_io.h"
#include "tests/render/test_scenes.h"

namespace satsim::render {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  return dir;
}

EpisodeRenderOptions small_options() {
  EpisodeRenderOptions opt;
  opt.scene.width_px = 320;
  opt.scene.height_px = 180;
  opt.thumbnail_width_px = 160;
  return opt;
}

TEST(Episode, SnapshotNamesCarryTimeAndReasons) {
  EXPECT_EQ(snapshot_file_name(12.5, kSnapDanger), "snap_t0012.500s_danger.png");
  EXPECT_EQ(snapshot_file_name(5.0, kSnapPeriodic), "snap_t0005.000s.png");
  EXPECT_EQ(snapshot_file_name(30.0, kSnapAction | kSnapCollision | kSnapPeriodic),
            "snap_t0030.000s_collision_action.png");
  EXPECT_EQ(filmstrip_file_name(3), "filmstrip_seg003.png");
}

TEST(Episode, PlanFindsPeriodicAndEventSnapshots) {
  const auto plans = plan_snapshots(test::synthetic_episode(), small_options());
  std::vector<std::string> names;
  for (const auto& p : plans) names.push_back(p.file_name);
  const std::vector<std::string> expected = {
      "snap_t0000.000s.png",           "snap_t0003.000s_action.png", "snap_t0005.000s.png",
      "snap_t0008.000s_danger.png",    "snap_t0010.000s.png",        "snap_t0012.500s_collision.png",
      "snap_t0015.000s_action.png",    "snap_t0020.000s.png"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(plans[6].reasons, kSnapPeriodic | kSnapAction);
  EXPECT_EQ(plans[5].record_index, 125u);
}

TEST(Episode, EventsCloserThanTheMinimumGapAreNotSnappedTwice) {
  auto recs = test::synthetic_episode();
  for (std::size_t i = 31; i < 36; ++i) recs[i].action = static_cast<int>(i % 2) + 1;  // flicker 3.1..3.5 s
  EpisodeRenderOptions opt = small_options();
  opt.snapshot_every_s = 0.0;
  std::vector<double> action_times;
  for (const auto& p : plan_snapshots(recs, opt)) {
    if (p.reasons & kSnapAction) action_times.push_back(p.time_s);
  }
  ASSERT_EQ(action_times.size(), 2u);
  EXPECT_DOUBLE_EQ(action_times[0], 3.0);
  EXPECT_DOUBLE_EQ(action_times[1], 15.0);
}

TEST(Episode, WritesTheExpectedFilesAsReadablePngs) {
  const auto dir = fresh_dir("episode_files");
  EpisodeRenderOptions opt = small_options();
  opt.segment_s = 10.0;
  const auto files = render_episode(test::synthetic_episode(), opt, dir);
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.filename().string());
  const std::vector<std::string> expected = {
      "snap_t0000.000s.png",        "snap_t0003.000s_action.png",    "snap_t0005.000s.png",
      "snap_t0008.000s_danger.png", "snap_t0010.000s.png",           "snap_t0012.500s_collision.png",
      "snap_t0015.000s_action.png", "snap_t0020.000s.png",           "filmstrip_seg000.png",
      "filmstrip_seg001.png",       "filmstrip_seg002.png"};
  EXPECT_EQ(names, expected);
  std::size_t on_disk = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++on_disk;
    EXPECT_EQ(entry.path().extension(), ".png") << entry.path();  // no temporary files left behind
  }
  EXPECT_EQ(on_disk, expected.size());
  for (const auto& f : files) {
    const PngFile png = read_png(f);
    EXPECT_EQ(png.color_type, 2) << f;
    EXPECT_EQ(png.bit_depth, 8) << f;
    if (f.filename().string().rfind("snap_", 0) == 0) {
      EXPECT_EQ(png.width_px, 320) << f;
      EXPECT_EQ(png.height_px, 180) << f;
    } else {
      EXPECT_EQ(png.width_px, 3 * 160 + 4 * 8) << f;  // three thumbnail columns with 8 px padding
      EXPECT_GT(png.height_px, 300) << f;
    }
  }
}

TEST(Episode, SnapshotFileIsTheSnapshotOfItsStep) {
  const auto dir = fresh_dir("episode_same");
  EpisodeRenderOptions opt = small_options();
  const auto recs = test::synthetic_episode();
  const auto files = render_episode(recs, opt, dir);
  Renderer r(opt.scene.width_px, opt.scene.height_px);
  const Image direct = render_snapshot(r, recs[125], opt.scene);
  EXPECT_EQ(read_png(dir / "snap_t0012.500s_collision.png").image.rgba, direct.rgba);
}

TEST(Episode, RejectsBadOptions) {
  EpisodeRenderOptions opt = small_options();
  opt.segment_s = 0.0;
  EXPECT_THROW(plan_snapshots(test::synthetic_episode(), opt), std::invalid_argument);
}

}  // namespace
}  // namespace satsim::render
