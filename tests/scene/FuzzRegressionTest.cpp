// What the fuzzer found (tests/fuzz/SceneLoaderFuzz.cpp), kept: every input in
// tests/data/fuzz_regressions/ loads, or is refused with a SceneError, and a loaded one
// steps. Under the sanitizer suite this also checks them for memory errors.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "physics/scene/SceneLoader.h"

namespace tether {
namespace {

namespace fs = std::filesystem;

TEST(FuzzRegression, EveryKeptInputLoadsOrIsRefused) {
  int inputs = 0;
  for (const auto& entry : fs::directory_iterator(TETHER_FUZZ_REGRESSION_DIR)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    try {
      Scene scene = loadScene(text.str(), entry.path().filename().string());
      std::visit([](auto& world) { for (int i = 0; i < 3 && world.isFinite(); ++i) world.step(); }, scene.world);
    } catch (const SceneError& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
    }
    ++inputs;
  }
  EXPECT_GE(inputs, 1);
}

}  // namespace
}  // namespace tether
