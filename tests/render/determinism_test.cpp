// Same input, same PNG bytes, whatever LP_NUM_THREADS says. llvmpipe reads the variable
// when a context is created, so each thread count runs in a fresh child process: this
// test binary re-runs itself selecting RenderChild.DISABLED_WritePictures: the child's entry
// point, not a test of its own (disabled, so the suite never runs it alone).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/atomic_file.h"
#include "render/car_scene.h"
#include "render/gridworld_picture.h"
#include "render/line_chart.h"
#include "render/policy_map.h"
#include "render/png_io.h"
#include "render/time_series.h"
#include "tests/render/test_scenes.h"

namespace satsim::render {
namespace {

constexpr const char* kChildOutEnv = "SATSIM_RENDER_CHILD_OUT";
const char* const kPictures[] = {"chase.png", "side_720p.png", "grid.png", "strip.png", "chart.png", "policy.png"};

void write_pictures(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  Renderer r(640, 360);
  SceneOptions chase;
  write_png(dir / kPictures[0], render_snapshot(r, test::sample_record(), chase));
  SceneOptions side;
  side.camera = CameraKind::side;
  side.width_px = 1280;
  side.height_px = 720;
  write_png(dir / kPictures[1], render_snapshot(r, test::sample_record(), side));
  write_png(dir / kPictures[2], render_gridworld(r, test::sample_grid(true, true), GridPictureOptions{}));
  TimeSeriesOptions ts;
  ts.width_px = 800;
  write_png(dir / kPictures[3], render_time_series(r, test::synthetic_episode(), ts));
  write_png(dir / kPictures[4], render_chart_grid(r, {test::sample_line_chart(), test::sample_category_chart()}, 2, 640, 360));
  write_png(dir / kPictures[5], render_policy_map(r, test::sample_policy_map()));
}

// Runs only as the child of Determinism.SameBytesWithOneAndFourRasterThreads.
TEST(RenderChild, DISABLED_WritePictures) {
  const char* out = std::getenv(kChildOutEnv);
  ASSERT_NE(out, nullptr) << kChildOutEnv << " names the folder to write";
  write_pictures(out);
}

void run_child(const std::filesystem::path& dir, int threads) {
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
  const std::string cmd = "LP_NUM_THREADS=" + std::to_string(threads) + " " + kChildOutEnv + "='" + dir.string() +
                          "' '" + self.string() + "' --gtest_also_run_disabled_tests --gtest_filter=RenderChild.DISABLED_WritePictures > '" + dir.string() +
                          ".log' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\nsee " << dir.string() << ".log";
}

TEST(Determinism, SameBytesWithOneAndFourRasterThreads) {
  const auto base = std::filesystem::path(::testing::TempDir()) / "satsim_render_determinism";
  std::filesystem::remove_all(base);
  std::filesystem::create_directories(base);
  run_child(base / "threads1", 1);
  run_child(base / "threads4", 4);
  for (const char* name : kPictures) {
    const std::string one = satsim::read_file(base / "threads1" / name);
    const std::string four = satsim::read_file(base / "threads4" / name);
    EXPECT_GT(one.size(), 1000u) << name;
    EXPECT_TRUE(one == four) << name << " differs between LP_NUM_THREADS=1 and 4 (" << fnv1a64(one) << " vs "
                             << fnv1a64(four) << ")";
  }
}

TEST(Determinism, SameFrameTwiceInOneProcessGivesSameBytes) {
  Renderer r(640, 360);
  const std::string a = encode_png(render_snapshot(r, test::sample_record(), SceneOptions{}));
  const std::string b = encode_png(render_snapshot(r, test::sample_record(), SceneOptions{}));
  EXPECT_EQ(fnv1a64(a), fnv1a64(b));
  Renderer other(320, 200);
  const std::string c = encode_png(render_snapshot(other, test::sample_record(), SceneOptions{}));
  EXPECT_EQ(fnv1a64(a), fnv1a64(c));
}

}  // namespace
}  // namespace satsim::render
