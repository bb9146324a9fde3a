// Frame rate of the full car-following scene (road, posts, both cars, HUD) on OSMesa.
// "frames_per_s" counts render + read-back; the _Png variants add encoding and an
// atomic file write. Run with a fixed LP_NUM_THREADS for comparable numbers.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "render/car_scene.h"
#include "render/png_io.h"

namespace {

using satsim::render::CameraKind;
using satsim::render::Renderer;
using satsim::render::SceneOptions;

satsim::car::StepRecord frame_record(long frame) {
  satsim::car::StepRecord rec;
  rec.time_s = static_cast<double>(frame) / 60.0;
  rec.ego_speed_mps = 25.0;
  rec.lead_speed_mps = 23.0;
  rec.ego_position_m = 1000.0 + 25.0 * rec.time_s;  // posts and dashes scroll every frame
  rec.gap_m = 22.0;
  rec.lead_position_m = rec.ego_position_m + rec.gap_m + 4.5;
  rec.headway_s = rec.gap_m / rec.ego_speed_mps;
  rec.inverse_ttc_per_s = 2.0 / rec.gap_m;
  rec.pedal_position = 0.4;
  rec.haptic_force_N = 10.0;
  rec.action = 1;
  rec.eyes_on_road = (frame / 30) % 2 == 0 ? 1 : 0;
  return rec;
}

SceneOptions options(benchmark::State& state) {
  SceneOptions opt;
  opt.width_px = static_cast<int>(state.range(0));
  opt.height_px = static_cast<int>(state.range(1));
  opt.camera = static_cast<CameraKind>(state.range(2));
  return opt;
}

void BM_Frame(benchmark::State& state) {
  const SceneOptions opt = options(state);
  Renderer r(opt.width_px, opt.height_px);
  satsim::render::Image image;
  long frame = 0;
  for (auto _ : state) {
    render_snapshot(r, frame_record(frame++), opt, image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frame), benchmark::Counter::kIsRate);
}

void BM_FramePng(benchmark::State& state) {
  const SceneOptions opt = options(state);
  Renderer r(opt.width_px, opt.height_px);
  const auto path = std::filesystem::temp_directory_path() / "satsim_render_bench.png";
  satsim::render::Image image;
  long frame = 0;
  for (auto _ : state) {
    render_snapshot(r, frame_record(frame++), opt, image);
    satsim::render::write_png(path, image);
  }
  std::filesystem::remove(path);
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frame), benchmark::Counter::kIsRate);
}

void sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"w", "h", "camera"});
  for (long camera : {0L, 1L}) {
    b->Args({640, 360, camera});
    b->Args({1280, 720, camera});
  }
  b->Unit(benchmark::kMillisecond);
  b->UseRealTime();  // llvmpipe rasterises on its own threads
}

BENCHMARK(BM_Frame)->Apply(sizes);
BENCHMARK(BM_FramePng)->Apply(sizes);

}  // namespace

BENCHMARK_MAIN();
