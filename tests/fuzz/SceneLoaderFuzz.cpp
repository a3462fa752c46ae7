// A libFuzzer target (clang -fsanitize=fuzzer, with ASan and UBSan) for the scene loader:
// any text at all goes in; what may come out is a world or a SceneError. A crash, a
// sanitizer report, a hang, or any other exception is a finding: the input that caused
// it goes to tests/data/fuzz_regressions/ once fixed, where FuzzRegressionTest keeps it.
// A loaded world is stepped a little too (contacts, controllers, every solver it names).
//
// Run by the test suite for a bounded time (tests/RunFuzzer.cmake); by hand:
//   build/fuzz/tests/fuzz/fuzz_scene_loader -max_total_time=600 CORPUS_DIR

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "physics/scene/SceneLoader.h"

// A terrain image for any name, made from the name (so the fuzzer reaches the terrain's
// code too): ground below a line whose height the name's letters set.
tether::TerrainBitmap imageNamed(const std::string& name) {
  tether::TerrainBitmap bitmap;
  bitmap.width = 24;
  bitmap.height = 16;
  bitmap.cellSize = 0.25;
  bitmap.solid.assign(size_t(bitmap.width * bitmap.height), 0);
  for (int i = 0; i < bitmap.width; ++i) {
    const int ground = name.empty() ? 4 : 1 + int(static_cast<unsigned char>(name[size_t(i) % name.size()]) % 12);
    for (int j = 0; j < ground; ++j) bitmap.setSolid(i, j, true);
  }
  return bitmap;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    tether::Scene scene = tether::loadScene(text, "fuzz.json", imageNamed);
    std::visit(
        [](auto& world) {
          // A few steps of a small world: what loads must also run (or diverge) safely.
          if (world.bodies().size() > 64 || world.constraints().size() > 64) return;
          const auto& s = world.settings().solver;
          if (double(s.iterations) * s.substeps > 2000) return;
          for (int i = 0; i < 3 && world.isFinite(); ++i) world.step();
        },
        scene.world);
  } catch (const tether::SceneError&) {
  }
  return 0;
}
