// Benchmarks of a 1280x720 frame (Google Benchmark; not part of the test suite):
// drawing the scene off-screen (OSMesa, llvmpipe), encoding the PNG, both one after the
// other, and what `run --frames` pays per frame (FrameRecorder: the PNG of one frame is
// encoded and written while the next is drawn). Target: under 40 ms median per frame on
// the 2-core development machine. Run: build/tests/render_bench
//
// Scene: the tutorial's rope bridge after 5 s, with the overlay and legend.

#include <benchmark/benchmark.h>

#include "physics/scene/SceneLoader.h"
#include <filesystem>

#include "sandbox/output/FrameRecorder.h"
#include "sandbox/drawing/FrameView.h"
#include "sandbox/commands/SceneCatalog.h"
#include "sandbox/drawing/SceneDrawing.h"
#include "sandbox/render/OffscreenRenderer.h"

namespace {

using namespace tether;
using namespace tether::sandbox;

struct BridgeFrame {
  render::DrawList list;
  FrameView view;
};

BridgeFrame bridgeFrame(int width, int height) {
  const std::string path = resolveScenePath("seed_rope_bridge");
  Scene scene = loadScene(readTextFile(path), path);
  World<3>& world = std::get<World<3>>(scene.world);
  for (int i = 0; i < 600; ++i) world.step();
  DrawOptions options;
  options.overlay = true;
  options.sceneName = scene.info.name;
  BridgeFrame frame;
  frame.list = buildDrawList(world, options);
  frame.view = frameView(scene.info.camera, frame.list.bounds, frame.list, width, height);
  return frame;
}

render::OffscreenRenderer& renderer() {
  static render::OffscreenRenderer instance(1280, 720);
  return instance;
}

void renderFrame(benchmark::State& state) {
  const BridgeFrame frame = bridgeFrame(1280, 720);
  for (auto _ : state) {
    render::Image image = renderer().render(frame.list, frame.view.grid, frame.view.camera);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(renderFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void encodeFrame(benchmark::State& state) {
  const BridgeFrame frame = bridgeFrame(1280, 720);
  const render::Image image = renderer().render(frame.list, frame.view.grid, frame.view.camera);
  for (auto _ : state) {
    std::string png = render::encodePng(image);
    benchmark::DoNotOptimize(png.data());
  }
}
BENCHMARK(encodeFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void renderAndEncodeFrame(benchmark::State& state) {
  const BridgeFrame frame = bridgeFrame(1280, 720);
  for (auto _ : state) {
    std::string png = render::encodePng(renderer().render(frame.list, frame.view.grid, frame.view.camera));
    benchmark::DoNotOptimize(png.data());
  }
}
BENCHMARK(renderAndEncodeFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly();

void recordFrame(benchmark::State& state) {
  const BridgeFrame frame = bridgeFrame(1280, 720);
  const std::string folder = (std::filesystem::temp_directory_path() / "tether_render_bench").string();
  {
    FrameRecorder recorder(FrameOutputs{folder, "", 1}, FrameSettings{}, 1'000'000, 1.0 / 60.0);
    for (auto _ : state) recorder.record(renderer().render(frame.list, frame.view.grid, frame.view.camera));
    recorder.finish();
  }
  std::filesystem::remove_all(folder);
}
BENCHMARK(recordFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly();

}  // namespace

BENCHMARK_MAIN();
