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
    part.width = int(rect.width());
    part.height = int(rect.height());
    for (int y = 0; y < part.height; ++y) {
      const auto row = image.rgba.begin() + std::ptrdiff_t((size_t(int(rect.top) + y) * size_t(image.width) + size_t(rect.left)) * 4);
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
                                          std::to_string(int(layout.scene.width())) + "x" + std::to_string(int(layout.scene.height()))};
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());
  const Snapshot snapshot = takeSnapshot(std::get<SnapshotPlan>(parseCommandLine(int(argv.size()), argv.data())));
  const render::ImageDifference d = render::compareImages(scenePart, snapshot.image);
  EXPECT_TRUE(d.identical()) << "max " << d.maxChannelDifference << ", " << 100 * d.fractionOfPixelsOff << " % of pixels";
  // The panels are there, in their places.
  const render::Image side = crop(window, layout.sideBar);
  EXPECT_FALSE(render::describeContent(side).looksEmpty()) << "no side bar drawn";
}

// The scene's part of a window screenshot, against the snapshot of the scene at that size
// at a step: identical, pixel for pixel.
void expectSceneIsSnapshotAt(const render::Image& window, const std::string& scene, long step) {
  const ViewLayout layout = layoutView(1280, 720, render::ImGuiLayer::fontPixelsFor(720), true, false);
  const std::vector<std::string> words = {"sandbox", "snapshot", scene, "--out", "unused.png", "--step", std::to_string(step),
                                          "--size",
                                          std::to_string(int(layout.scene.width())) + "x" + std::to_string(int(layout.scene.height()))};
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());
  const Snapshot snapshot = takeSnapshot(std::get<SnapshotPlan>(parseCommandLine(int(argv.size()), argv.data())));
  render::Image part;
  part.width = int(layout.scene.width());
  part.height = int(layout.scene.height());
  for (int y = 0; y < part.height; ++y) {
    const auto row = window.rgba.begin() + std::ptrdiff_t(size_t(y) * size_t(window.width) * 4);
    part.rgba.insert(part.rgba.end(), row, row + std::ptrdiff_t(part.width * 4));
  }
  const render::ImageDifference d = render::compareImages(part, snapshot.image);
  EXPECT_TRUE(d.identical()) << "not the snapshot at step " << step << ": max " << d.maxChannelDifference << ", "
                             << 100 * d.fractionOfPixelsOff << " % of pixels";
}

// The history: 40 steps played, paused, ten steps back (B) shows step 30 exactly as the
// snapshot at step 30; playing on from there for ten steps shows step 40 exactly as the
// snapshot at step 40 (the replay from a kept step is the run itself).
TEST_F(WindowTest, StepsBackAndReplaysTheRun) {
  const std::string scene = std::string(TEST_DATA_DIR) + "/falling_shapes.json";
  const fs::path script = dir_ / "input.json", back = dir_ / "back.png", replayed = dir_ / "replayed.png";
  std::string events = R"({ "frame": 41, "key": "space" })";
  for (int frame = 42; frame <= 51; ++frame) events += R"(, { "frame": )" + std::to_string(frame) + R"(, "key": "b" })";
  events += R"(, { "frame": 52, "key": "space" }, { "frame": 62, "key": "space" })";
  std::ofstream(script) << R"({ "events": [ )" << events << " ] }";
  ASSERT_EQ(view(scene + " --exit-after 51 --input " + script.string() + " --screenshot " + back.string()), 0)
      << readFile(dir_ / "err.txt");
  expectSceneIsSnapshotAt(render::decodePng(readFile(back), back.string()), scene, 30);
  ASSERT_EQ(view(scene + " --exit-after 64 --input " + script.string() + " --screenshot " + replayed.string()), 0)
      << readFile(dir_ / "err.txt");
  expectSceneIsSnapshotAt(render::decodePng(readFile(replayed), replayed.string()), scene, 40);
}

// The centre of the orange pixels (dynamic bodies, lit) in the rectangle: red well above
// blue, green between them (-1, -1 if none).
std::pair<float, float> centreOfOrange(const render::Image& image, const PixelRect& rect) {
  double sx = 0, sy = 0;
  long n = 0;
  for (int y = int(rect.top); y < int(rect.bottom); ++y) {
    for (int x = int(rect.left); x < int(rect.right); ++x) {
      const std::uint8_t* p = image.rgba.data() + (size_t(y) * size_t(image.width) + size_t(x)) * 4;
      if (p[0] > p[1] && p[1] > p[2] && p[0] - p[2] > 80) {
        sx += x;
        sy += y;
        ++n;
      }
    }
  }
  return n == 0 ? std::pair{-1.0f, -1.0f} : std::pair{float(sx / double(n)), float(sy / double(n))};
}

// A grab with the mouse: a box floating without gravity, pressed at its centre and dragged
// 150 pixels right and 80 down, follows the cursor there (the grab's spring settles in
// about a second) and stays when let go; pressed on empty space the drag pans the camera
// instead (the box moves on the screen but not in the world).
TEST_F(WindowTest, TheMouseGrabsABodyAndDragsIt) {
  const fs::path scene = dir_ / "float.json", script = dir_ / "input.json", shot = dir_ / "grab.png";
  std::ofstream(scene) << R"({ "name": "floating box", "dimension": 2, "gravity": [0, 0], "dt": 0.016666666666666666,
    "duration": 2, "bodies": [
      { "name": "box", "shape": { "type": "box", "half_extents": [0.5, 0.5] }, "position": [0, 0], "mass": 2 },
      { "name": "corner", "shape": { "type": "box", "half_extents": [0.1, 0.1] }, "position": [-3, -2], "static": true },
      { "name": "other corner", "shape": { "type": "box", "half_extents": [0.1, 0.1] }, "position": [3, 2], "static": true } ] })";
  const ViewLayout layout = layoutView(1280, 720, render::ImGuiLayer::fontPixelsFor(720), true, false);
  // The box is at the middle of the scene's part (framed on the three bodies' bounds).
  const float cx = layout.scene.left + 0.5f * layout.scene.width(), cy = layout.scene.top + 0.5f * layout.scene.height();
  auto at = [](float x, float y) { return "[" + std::to_string(x) + ", " + std::to_string(y) + "]"; };
  std::ofstream(script) << R"({ "events": [ { "frame": 2, "mouse": "press", "at": )" << at(cx, cy)
                        << R"( }, { "frame": 3, "mouse": "move", "at": )" << at(cx + 75, cy + 40)
                        << R"( }, { "frame": 4, "mouse": "move", "at": )" << at(cx + 150, cy + 80)
                        << R"( }, { "frame": 150, "mouse": "release" } ] })";
  ASSERT_EQ(view(scene.string() + " --exit-after 180 --input " + script.string() + " --screenshot " + shot.string()), 0)
      << readFile(dir_ / "err.txt");
  const render::Image image = render::decodePng(readFile(shot), shot.string());
  // The box's lit face (dynamic bodies are orange).
  const auto [x, y] = centreOfOrange(image, layout.scene);
  EXPECT_NEAR(x, cx + 150, 6.0f) << "the box is not where it was dragged";
  EXPECT_NEAR(y, cy + 80, 6.0f);

  // Pressed off the box: the drag pans, the world stays.
  std::ofstream(script) << R"({ "events": [ { "frame": 2, "mouse": "press", "at": )" << at(cx + 200, cy - 150)
                        << R"( }, { "frame": 3, "mouse": "move", "at": )" << at(cx + 350, cy - 70)
                        << R"( }, { "frame": 10, "mouse": "release" } ] })";
  ASSERT_EQ(view(scene.string() + " --exit-after 60 --input " + script.string() + " --screenshot " + shot.string()), 0)
      << readFile(dir_ / "err.txt");
  const render::Image panned = render::decodePng(readFile(shot), shot.string());
  const auto [px, py] = centreOfOrange(panned, layout.scene);
  EXPECT_NEAR(px, cx + 150, 6.0f) << "a pan moves the picture by the drag";
  EXPECT_NEAR(py, cy + 80, 6.0f);
}

// Side by side in the window: four solvers in two rows of two, each tile with its own
// overlay (its solver, its error) in its top strip: dark text in the top band of every
// quarter of the scene's part.
TEST_F(WindowTest, EveryTileCarriesItsOverlay) {
  const fs::path shot = dir_ / "tiles.png";
  ASSERT_EQ(view("crate_bridge --compare gauss-seidel,xpbd,direct,soft-step --exit-after 5 --screenshot " + shot.string()), 0)
      << readFile(dir_ / "err.txt");
  const render::Image image = render::decodePng(readFile(shot), shot.string());
  const ViewLayout layout = layoutView(1280, 720, render::ImGuiLayer::fontPixelsFor(720), true, false);
  const float halfWidth = 0.5f * layout.scene.width(), halfHeight = 0.5f * layout.scene.height();
  for (int tile = 0; tile < 4; ++tile) {
    const float left = layout.scene.left + float(tile % 2) * halfWidth, top = layout.scene.top + float(tile / 2) * halfHeight;
    long dark = 0;
    for (int y = int(top); y < int(top + 0.25f * halfHeight); ++y) {
      for (int x = int(left); x < int(left + 0.8f * halfWidth); ++x) {
        const std::uint8_t* p = image.rgba.data() + (size_t(y) * size_t(image.width) + size_t(x)) * 4;
        if (p[0] < 80 && p[1] < 80 && p[2] < 80) ++dark;
      }
    }
    EXPECT_GT(dark, 60) << "tile " << tile + 1 << " shows no overlay text (its strip is blank: 0 dark pixels)";
  }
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
  // (From the second frame: the panel's scroll bar takes a frame to fit the recording's line.)
  EXPECT_TRUE(readFile(recording / "frame_000001.png") == readFile(recording / "frame_000009.png")) << "paused: one picture";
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
