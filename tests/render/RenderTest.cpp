// Rendering: golden images of a 2D and a 3D scene (every primitive, text, legend),
// frames that are never blank, and the window path equal to the off-screen path.
//
// Golden images (assets/golden/*.png) were made by this renderer and looked at; the
// renderer that made them is recorded in assets/golden/renderer.txt. On that renderer
// a frame must match its golden image exactly; on another (a different Mesa) it must
// match within a tolerance, so that a new llvmpipe does not fail the suite for a
// different rounding of edges. To remake them after a deliberate change in the
// pictures: TETHER_UPDATE_GOLDEN=1 build/tests/render_tests, then look at every file.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandbox/commands/CommandLine.h"
#include "sandbox/commands/SnapshotCommand.h"
#include "sandbox/render/Image.h"

namespace {

namespace fs = std::filesystem;
using namespace tether;
using namespace tether::sandbox;

const fs::path goldenDir = fs::path(TETHER_ASSET_DIR) / "golden";
const fs::path sceneDir = fs::path(TEST_DATA_DIR) / "render";

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void writeFile(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

// A snapshot as `sandbox snapshot SCENE ARGUMENTS...` asks for it (the PNG is not written:
// the frame is what is compared).
Snapshot snapshotOf(const std::string& scene, const std::vector<std::string>& arguments) {
  std::vector<std::string> words = {"sandbox", "snapshot", scene, "--out", "unused.png"};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<const char*> argv;
  for (const std::string& word : words) argv.push_back(word.c_str());
  return takeSnapshot(std::get<SnapshotPlan>(parseCommandLine(int(argv.size()), argv.data())));
}

Snapshot renderScene(const std::string& file, long step) {
  return snapshotOf((sceneDir / file).string(),
                    {"--step", std::to_string(step), "--size", "640x360", "--overlay", "--labels", "all"});
}

// The frame against its golden image: exact on the renderer that made the golden
// images, within a tolerance on any other.
void expectMatchesGolden(const Snapshot& frame, const std::string& name) {
  ASSERT_FALSE(render::describeContent(frame.image).looksEmpty()) << name << ": the frame is blank";
  const fs::path goldenPath = goldenDir / (name + ".png");
  if (std::getenv("TETHER_UPDATE_GOLDEN")) {
    fs::create_directories(goldenDir);
    writeFile(goldenPath, render::encodePng(frame.image));
    writeFile(goldenDir / "renderer.txt", frame.renderer + "\n");
    GTEST_SKIP() << "golden image written: " << goldenPath << " (look at it)";
  }
  ASSERT_TRUE(fs::exists(goldenPath)) << goldenPath << " is missing (TETHER_UPDATE_GOLDEN=1 makes it)";
  const render::Image golden = render::decodePng(readFile(goldenPath), goldenPath.string());
  const render::ImageDifference d = render::compareImages(frame.image, golden);
  std::string goldenRenderer = readFile(goldenDir / "renderer.txt");
  while (!goldenRenderer.empty() && goldenRenderer.back() == '\n') goldenRenderer.pop_back();
  const fs::path actualPath = fs::temp_directory_path() / ("tether_" + name + "_actual.png");
  ASSERT_TRUE(d.sameSize);
  if (frame.renderer == goldenRenderer) {
    if (!d.identical()) writeFile(actualPath, render::encodePng(frame.image));
    EXPECT_TRUE(d.identical()) << name << ": differs from its golden image on the renderer that made it (max "
                               << d.maxChannelDifference << ", " << 100 * d.fractionOfPixelsOff
                               << " % of pixels off); this frame: " << actualPath;
  } else {
    if (d.fractionOfPixelsOff > 0.01) writeFile(actualPath, render::encodePng(frame.image));
    EXPECT_LT(d.fractionOfPixelsOff, 0.01) << name << " on " << frame.renderer << ": see " << actualPath;
    EXPECT_LT(d.meanChannelDifference, 2.0) << name;
  }
}

TEST(GoldenImage, Scene2D) { expectMatchesGolden(renderScene("primitives_2d.json", 20), "primitives_2d"); }

TEST(GoldenImage, Scene3D) { expectMatchesGolden(renderScene("primitives_3d.json", 20), "primitives_3d"); }

// The solver panel off-screen, stopped inside the tutorial's rope bridge: step 1 after
// its third iteration, rod5 selected (its row highlighted, its force drawn).
TEST(GoldenImage, SolverPanel) {
  const Snapshot frame = snapshotOf("seed_rope_bridge", {"--step", "1", "--iteration", "3", "--size", "960x600",
                                                        "--overlay", "solver", "--highlight", "rod5"});
  EXPECT_EQ(frame.step, 0);
  EXPECT_EQ(frame.iteration, 3);
  expectMatchesGolden(frame, "solver_panel");
}

// The demos as the README shows them: the ninja rope mid-swing, wrapped round the
// girder's corner (step 147, t = 2.45 s, replayed from its timeline; the worm drawn as a
// worm, the rope braided), and the crate bridge with its crate resting in the planks' V
// (step 180, t = 3 s).
Snapshot demoFrame(const std::string& scene, long step) {
  return snapshotOf(scene, {"--step", std::to_string(step), "--size", "960x540", "--overlay"});
}

TEST(GoldenImage, NinjaRopeMidSwing) { expectMatchesGolden(demoFrame("ninja_rope", 147), "ninja_rope_mid_swing"); }

TEST(GoldenImage, CrateBridge) { expectMatchesGolden(demoFrame("crate_bridge", 180), "crate_bridge"); }

// The ninja rope on terrain mid-swing: the level traced from its PNG, the rope wrapped
// round the floating rock's corner (step 165, t = 2.75 s, replayed from its timeline).
TEST(GoldenImage, TerrainNinjaRopeMidSwing) {
  expectMatchesGolden(demoFrame("ninja_rope_terrain", 165), "ninja_rope_terrain_mid_swing");
}

// The golden comparison is not blind: a changed scene fails it.
TEST(GoldenImage, ADifferentMomentDoesNotMatch) {
  const Snapshot later = renderScene("primitives_2d.json", 45);
  const render::Image golden = render::decodePng(readFile(goldenDir / "primitives_2d.png"), "golden");
  const render::ImageDifference d = render::compareImages(later.image, golden);
  EXPECT_GT(d.fractionOfPixelsOff, 0.001);
  EXPECT_FALSE(d.identical());
}

// The blank-frame check catches what a broken renderer produces.
TEST(BlankFrame, OneColourAndNearlyOneColourFramesAreEmpty) {
  render::Image frame;
  frame.width = 64;
  frame.height = 36;
  frame.rgba.assign(size_t(64 * 36 * 4), 255);
  EXPECT_TRUE(render::describeContent(frame).looksEmpty()) << "all white";
  std::fill(frame.rgba.begin(), frame.rgba.end(), 0);
  EXPECT_TRUE(render::describeContent(frame).looksEmpty()) << "all black";
  frame.rgba[0] = frame.rgba[1] = 200;  // one stray pixel
  EXPECT_TRUE(render::describeContent(frame).looksEmpty()) << "one stray pixel";
  EXPECT_TRUE(render::describeContent(render::Image{}).looksEmpty()) << "no pixels";
}

TEST(BlankFrame, EveryBuiltInSceneDrawsSomething) {
  for (const char* scene :
       {"seed_rope_bridge", "pendulum", "ninja_rope_swing", "hanging_chain", "ball_and_chain", "ninja_rope_terrain"}) {
    const Snapshot frame = snapshotOf(scene, {"--size", "160x90"});
    const render::ImageContent content = render::describeContent(frame.image);
    EXPECT_FALSE(content.looksEmpty()) << scene << ": " << content.distinctColours << " colours";
  }
}

// The same frame through a GLFW window under Xvfb and through OSMesa: one code path.
TEST(WindowPath, RendersTheSameFrameAsOffscreen) {
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = fs::temp_directory_path() / ("tether_window_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* scene : {"primitives_2d.json", "primitives_3d.json"}) {
    const fs::path shot = dir / "window.png";
    // Under the sanitizer suite the window's X11/GLX libraries leave allocations that
    // LeakSanitizer cannot attribute (no frame pointers in them), so the window process
    // runs without leak checking; the off-screen path in this process keeps it.
    const std::string command = "ASAN_OPTIONS=\"${ASAN_OPTIONS}:detect_leaks=0\" xvfb-run -a -s '-screen 0 1024x768x24' " +
                                std::string(SANDBOX_EXECUTABLE) +
                                " view " + (sceneDir / scene).string() +
                                " --hide-ui --overlay --labels all --size 640x360 --exit-after 20 --screenshot " +
                                shot.string() + " >/dev/null 2>" + (dir / "err.txt").string();
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(dir / "err.txt");
    const render::Image window = render::decodePng(readFile(shot), shot.string());
    const Snapshot offscreen = renderScene(scene, 20);
    const render::ImageDifference d = render::compareImages(window, offscreen.image);
    EXPECT_TRUE(d.identical()) << scene << ": window and off-screen differ (max " << d.maxChannelDifference << ", "
                               << 100 * d.fractionOfPixelsOff << " % of pixels)";
    EXPECT_FALSE(render::describeContent(window).looksEmpty());
  }
  fs::remove_all(dir);
}

}  // namespace
