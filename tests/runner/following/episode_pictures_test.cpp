#include "runner/following/episode_pictures.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include "render/png_io.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

// 8 s at 10 Hz: headway falls below 0.7 s at 4.0 s, the action switches on at 2.0 s.
std::vector<car::StepRecord> synthetic_records() {
  std::vector<car::StepRecord> recs;
  for (int step = 0; step <= 80; ++step) {
    car::StepRecord r;
    r.time_s = step * 0.1;
    r.ego_speed_mps = 20.0;
    r.lead_speed_mps = 19.0;
    r.ego_position_m = 20.0 * r.time_s;
    r.headway_s = step < 40 ? 1.5 : 0.6;
    r.gap_m = r.headway_s * r.ego_speed_mps;
    r.lead_position_m = r.ego_position_m + r.gap_m + 4.5;
    r.inverse_ttc_per_s = 1.0 / r.gap_m;
    r.action = step >= 20 ? 1 : 0;
    r.haptic_force_N = 10.0 * r.action;
    recs.push_back(r);
  }
  return recs;
}

render::EpisodeRenderOptions small_options() {
  render::EpisodeRenderOptions o;
  o.scene.width_px = 160;
  o.scene.height_px = 90;
  o.snapshot_every_s = 5.0;
  o.thumbnail_width_px = 80;
  return o;
}

// Entries this process left in the temporary directory.
int temp_folders_left() {
  const std::string mine = "satsim-episode-" + std::to_string(::getpid()) + "-";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
    n += e.path().filename().string().rfind(mine, 0) == 0 ? 1 : 0;
  return n;
}

std::filesystem::path fresh_dir(const std::string& name) { return test::fresh_dir("satsim_episode_test", name); }

TEST(EpisodePictures, AddsSnapshotsThenFilmstripUnderThePrefix) {
  OutputSet out;
  const auto names = add_episode_pictures(out, "episodes/subject03", synthetic_records(), small_options());
  // Periodic at 0 and 5 s, the action change at 2.0 s, danger at 4.0 s; one 60 s segment.
  const std::vector<std::string> expected = {
      "episodes/subject03/snap_t0000.000s.png", "episodes/subject03/snap_t0002.000s_action.png",
      "episodes/subject03/snap_t0004.000s_danger.png", "episodes/subject03/snap_t0005.000s.png",
      "episodes/subject03/filmstrip_seg000.png"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(out.files().size(), expected.size());
  EXPECT_EQ(temp_folders_left(), 0);

  const auto dir = fresh_dir("-a");
  out.write_to(dir);
  const render::PngFile snap = render::read_png(dir / "episodes/subject03/snap_t0002.000s_action.png");
  EXPECT_EQ(snap.width_px, 160);
  EXPECT_EQ(snap.height_px, 90);
  const render::PngFile strip = render::read_png(dir / "episodes/subject03/filmstrip_seg000.png");
  EXPECT_EQ(strip.width_px, 3 * 80 + 4 * 8);  // three thumbnail columns with 8 px padding
  std::filesystem::remove_all(dir);
}

TEST(EpisodePictures, PrefixWithSlashOrNoneAndSceneOverride) {
  OutputSet a, b;
  const auto with_slash = add_episode_pictures(a, "ep/", synthetic_records(), small_options());
  EXPECT_EQ(with_slash.front(), "ep/snap_t0000.000s.png");
  render::SceneOptions wide;
  wide.width_px = 200;
  wide.height_px = 100;
  const auto bare = add_episode_pictures(b, "", synthetic_records(), small_options(), wide);
  EXPECT_EQ(bare.front(), "snap_t0000.000s.png");
  const auto dir = fresh_dir("-b");
  b.write_to(dir);
  EXPECT_EQ(render::read_png(dir / "snap_t0000.000s.png").width_px, 200);
  std::filesystem::remove_all(dir);
}

TEST(EpisodePictures, SameBytesTwice) {
  OutputSet a, b;
  add_episode_pictures(a, "x", synthetic_records(), small_options());
  add_episode_pictures(b, "x", synthetic_records(), small_options());
  EXPECT_TRUE(a.files() == b.files());
}

TEST(EpisodePictures, BadOptionsAddNothingAndLeaveNoTemporaryFolder) {
  OutputSet out;
  render::EpisodeRenderOptions bad = small_options();
  bad.thumbnail_width_px = 4;
  EXPECT_THROW(add_episode_pictures(out, "x", synthetic_records(), bad), std::invalid_argument);
  EXPECT_TRUE(out.files().empty());
  EXPECT_EQ(temp_folders_left(), 0);
}

TEST(EpisodePictures, EmptyEpisodeAddsNothing) {
  OutputSet out;
  EXPECT_TRUE(add_episode_pictures(out, "x", {}, small_options()).empty());
  EXPECT_TRUE(out.files().empty());
}

}  // namespace
}  // namespace satsim::runner
