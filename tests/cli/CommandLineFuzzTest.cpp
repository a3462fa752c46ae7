// Random command lines, from a fixed seed (so a failure repeats): commands, scenes good
// and bad, every option with values good and bad, output paths writable and not. Whatever
// comes in, the program must end with a known status (0, 1 bad input, 2 usage, 3
// diverged), say what was wrong in one line, leave no output behind when it failed, and
// never leave a temporary file.

#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "tests/cli/CliFixture.h"

namespace {

using namespace tether::testing;
namespace fs = std::filesystem;

class CommandLineFuzz : public Cli {};

TEST_F(CommandLineFuzz, AnyCommandLineEndsCleanly) {
  std::mt19937 random(20261215);
  auto pick = [&](const std::vector<std::string>& from) { return from[random() % from.size()]; };
  const fs::path out = dir_ / "out";
  const std::vector<std::string> scenes = {"pendulum", "hanging_chain", "newtons_cradle", "ninja_rope_terrain",
                                           std::string(BAD_SCENE_DIR) + "/negative_mass.json",
                                           std::string(BAD_SCENE_DIR) + "/nested_too_deep.json", "no_such_scene",
                                           dir_.string(), "/dev/null", "''"};
  const std::vector<std::string> numbers = {"0", "1", "2", "-1", "0.5", "1e308", "-1e308", "nan", "inf", "x", "''",
                                            "3", "10", "1000000000", "0.016666666666666666"};
  const std::vector<std::string> words = {"on", "off", "maybe", "forward", "shuffled", "type", "error", "all", "none",
                                          "text", "solver", "gauss-seidel", "direct", "xpbd", "soft-step", "magic",
                                          "1280x720", "64x64", "12x12", "rod1", "1:2", "5:3"};
  auto path = [&]() {
    const std::string name = pick({"s.json", "m.csv", "t.csv", "v.mp4", "v.gif", "v.avi", "f.png", "x.jpg", "frames"});
    return pick({(out / name).string(), (out / name).string(), "/no/such/dir/" + name, "''", dir_.string()});
  };
  // option -> the kind of value it takes ("" a flag)
  const std::vector<std::pair<std::string, std::string>> options = {
      {"--steps", "number"},      {"--time", "number"},       {"--dt", "number"},
      {"--solver", "word"},       {"--iterations", "number"}, {"--substeps", "number"},
      {"--beta", "number"},       {"--warm-start", "word"},   {"--stabilisation", "word"},
      {"--order", "word"},        {"--seed", "number"},       {"--relaxation", "number"},
      {"--compliance", "number"}, {"--state-out", "path"},    {"--metrics", "path"},
      {"--trace", "path"},        {"--trace-steps", "word"},  {"--frames", "path"},
      {"--every", "number"},      {"--video", "path"},        {"--size", "word"},
      {"--overlay", ""},          {"--colour-by", "word"},    {"--labels", "word"},
      {"--compare", "word"},      {"--resume", "path"},       {"--out", "path"},
      {"--step", "number"},       {"--iteration", "number"},  {"--stpes", "number"},
      {"--", "word"}};
  int failures = 0, successes = 0;
  for (int n = 0; n < 120; ++n) {
    fs::remove_all(out);
    fs::create_directories(out);
    const std::string command = pick({"run", "run", "run", "snapshot", "view", "list", "bench --list", "fly"});
    std::string line = command + " " + pick(scenes);
    const int count = int(random() % 5);
    bool duration = false;
    for (int k = 0; k < count; ++k) {
      const auto& [option, kind] = options[random() % options.size()];
      duration = duration || option == "--steps" || option == "--time" || option == "--step";
      line += " " + option;
      if (kind == "number") line += " " + pick(numbers);
      if (kind == "word") line += " " + pick(words);
      if (kind == "path") line += " " + path();
    }
    // Keep every run short: a few steps (a duration given above may still be long, so the
    // work limit and a timeout stand behind it).
    if (command == "run" && !duration) line += " --steps 3";
    if (command == "snapshot") line += " --size 64x64 --out " + (out / "f.png").string();
    const Result r = run(line, command == "view" ? "timeout 60 env -u DISPLAY" : "timeout 60");
    SCOPED_TRACE(line);
    ASSERT_TRUE(r.status >= 0 && r.status <= 3) << "status " << r.status << ": " << r.err;
    if (r.status == 0) {
      ++successes;
    } else {
      ++failures;
      EXPECT_EQ(lineCount(r.err), 1) << r.err;
      EXPECT_EQ(r.err.rfind("sandbox: ", 0), 0u) << r.err;
      std::vector<std::string> left;
      for (const auto& entry : fs::recursive_directory_iterator(out)) {
        if (!fs::is_directory(entry.path())) left.push_back(entry.path().string());
      }
      EXPECT_TRUE(left.empty()) << "a failed command left " << left.size() << " files, the first " << left[0];
    }
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
      EXPECT_NE(entry.path().filename().string().rfind('.', 0), 0u) << "a temporary file was left: " << entry.path();
    }
  }
  std::cout << "command lines: " << successes << " succeeded, " << failures << " were refused\n";
  // The mix reaches both ends.
  EXPECT_GT(successes, 5);
  EXPECT_GT(failures, 30);
}

}  // namespace
