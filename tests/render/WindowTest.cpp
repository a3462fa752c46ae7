// The window as a user meets it, under Xvfb: the scene drawn beside the panels is exactly
// the snapshot of the scene at that size (the panels take their own places and never
// cover it); scripted keys play, pause and record; the real-time clock and the scripted
// input's checks, without a window.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/CommandLine.h"
#include "sandbox/commands/RealTimeClock.h"
#include "sandbox/panels/ViewLayout.h"
#include "sandbox/render/Image.h"
#include "sandbox/render/ImGuiLayer.h"
#include "sandbox/window/ScriptedInput.h"

namespace tether::sandbox {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

class WindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
    dir_ = fs::temp_directory_path() / ("tether_window_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `sandbox view ARGUMENTS` in a 1280x720 window under Xvfb; the exit status.
  int view(const std::string& arguments) {
    // The window's X11/GLX libraries leave allocations LeakSanitizer cannot attribute.
    const std::string command = "ASAN_OPTIONS=\"${ASAN_OPTIONS}:detect_leaks=0\" xvfb-run -a -s '-screen 0 1280x720x24' " +
                                std::string(SANDBOX_EXECUTABLE) + " view " + arguments + " >" +
                                (dir_ / "out.txt").string() + " 2>" + (dir_ / "err.txt").string();
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  render::Image crop(const render::Image& image, const PixelRect& rect) {
    render::Image part;
    part.width = int(rect.width);
    part.height = int(rect.height);
    for (int y = 0; y < part.height; ++y) {
      const auto row = image.rgba.begin() + std::ptrdiff_t((size_t(int(rect.y) + y) * size_t(image.width) + size_t(rect.x)) * 4);
      part.rgba.insert(part.rgba.end(), row, row + std::ptrdiff_t(part.width * 4));
    }
    return part;
  }

  fs::path dir_;
};

// The scene's part of the window is the snapshot of the scene at that size, step for step
// (a scene with no constraints: no legend, no labels; the text is the panels' font).
TEST_F(WindowTest, TheSceneBesideThePanelsIsItsSnapshot) {
  const fs::path shot = dir_ / "window.png";
  const std::string scene = std::string(TEST_DATA_DIR) + "/falling_shapes.json";
  ASSERT_EQ(view(scene + " --size 1280x720 --exit-after 40 --screenshot " + shot.string()), 0) << readFile(dir_ / "err.txt");
  const render::Image window = render::decodePng(readFile(shot), shot.string());
  ASSERT_EQ(window.width, 1280);
  const ViewLayout layout = layoutView(1280, 720, render::ImGuiLayer::fontPixelsFor(720), true, false);
  const render::Image scenePart = crop(window, layout.scene);
  // 40 frames of 1/60 s at real time: 40 steps of the scene's 1/60 s.
  const std::vector<std::string> words = {"sandbox", "snapshot", scene, "--out", "unused.png", "--step", "40", "--size",
                                          std::to_string(int(layout.scene.width)) + "x" + std::to_string(int(layout.scene.height))};
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());
  const Snapshot snapshot = takeSnapshot(std::get<SnapshotPlan>(parseCommandLine(int(argv.size()), argv.data())));
  const render::ImageDifference d = render::compareImages(scenePart, snapshot.image);
  EXPECT_TRUE(d.identical()) << "max " << d.maxChannelDifference << ", " << 100 * d.fractionOfPixelsOff << " % of pixels";
  // The panels are there, in their places.
  const render::Image side = crop(window, layout.sideBar);
  EXPECT_FALSE(render::describeContent(side).looksEmpty()) << "no side bar drawn";
}

// Scripted keys: space pauses at the first frame, V records frames 3 to 12 and stops;
// paused, every recorded frame is the same picture.
TEST_F(WindowTest, ScriptedKeysPauseAndRecord) {
  const fs::path script = dir_ / "input.json", recording = dir_ / "recording";
  std::ofstream(script) << R"({ "events": [ { "frame": 1, "key": "space" }, { "frame": 3, "key": "v" },
                                            { "frame": 13, "key": "v" } ] })";
  ASSERT_EQ(view("pendulum --exit-after 20 --input " + script.string() + " --record-to " + recording.string()), 0)
      << readFile(dir_ / "err.txt");
  int frames = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(recording)) ++frames;
  EXPECT_EQ(frames, 10);
  EXPECT_EQ(readFile(recording / "frame_000000.png"), readFile(recording / "frame_000009.png")) << "paused: one picture";
  EXPECT_NE(readFile(dir_ / "out.txt").find("recorded 10 frames"), std::string::npos) << readFile(dir_ / "out.txt");
}

TEST(ScriptedInput, EveryMistakeIsNamed) {
  const fs::path path = fs::temp_directory_path() / ("tether_script_" + std::to_string(::getpid()) + ".json");
  auto message = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      window::ScriptedInput::fromFile(path.string());
    } catch (const CommandError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"({ "events": [ { "frame": 0, "key": "space" } ] })").find("events[0].frame"), std::string::npos);
  EXPECT_NE(message(R"({ "events": [ { "frame": 2, "key": "x" } ] })").find("events[0].key"), std::string::npos);
  EXPECT_NE(message(R"({ "events": [ { "frame": 2, "mouse": "press" } ] })").find("events[0].at"), std::string::npos);
  EXPECT_NE(message(R"({ "events": [ { "frame": 2 } ] })").find("one of key, hold, mouse or scroll"), std::string::npos);
  EXPECT_NE(message(R"({ "event": [] })").find("events"), std::string::npos);
  EXPECT_NE(message("{").find("invalid JSON"), std::string::npos);
  fs::remove(path);
}

// Real time: simulated time advances at the set multiple of wall time, in whole steps,
// whatever the frames last; a scene too slow for it falls behind rather than piling up.
TEST(RealTimeClock, AdvancesAtTheMultipleOfWallTime) {
  for (double multiple : {0.25, 1.0, 3.0}) {
    RealTimeClock clock(multiple);
    const double dt = 1.0 / 240.0;
    long steps = 0;
    double wall = 0.0;
    // Uneven frames, as a real window's are.
    for (int frame = 0; frame < 600; ++frame) {
      const double seconds = (frame % 3 == 0 ? 0.011 : frame % 3 == 1 ? 0.019 : 0.0205);
      wall += seconds;
      steps += clock.stepsFor(seconds, dt);
    }
    EXPECT_NEAR(double(steps) * dt, multiple * wall, dt) << multiple;
    EXPECT_FALSE(clock.fellBehind());
  }
  RealTimeClock slow(100.0, 50);  // 100 x real time is 400 steps in a 1/60 s frame: more than 50
  EXPECT_EQ(slow.stepsFor(1.0 / 60.0, 1.0 / 240.0), 50);
  EXPECT_TRUE(slow.fellBehind());
}

}  // namespace
}  // namespace tether::sandbox
