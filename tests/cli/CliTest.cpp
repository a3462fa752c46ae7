// The sandbox program as a user runs it: exit status, one clear line on stderr naming
// the file and the field, and no output file (not even a half-written one) on failure.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/CliFixture.h"

namespace {

using namespace tether::testing;
namespace fs = std::filesystem;

struct BadScene {
  const char* file;
  const char* field;  // what the message must name
};

const BadScene badScenes[] = {
    {"bad_json.json", "line 5"},
    {"empty_file.json", "invalid JSON"},
    {"not_an_object.json", "(top level)"},
    {"missing_dimension.json", "dimension"},
    {"bad_dimension.json", "dimension"},
    {"wrong_vector_length.json", "bodies[1].position"},
    {"nan_in_vector.json", "bodies[0].position"},
    {"overflow_in_vector.json", "1e999"},
    {"negative_mass.json", "bodies[1].mass"},
    {"negative_inverse_mass.json", "bodies[0].inverse_mass"},
    {"no_mass.json", "bodies[0]"},
    {"two_masses.json", "bodies[0]"},
    {"density_of_point.json", "bodies[0].density"},
    {"duplicate_body_name.json", "bodies[2].name"},
    {"duplicate_constraint_name.json", "constraints[1].name"},
    {"duplicate_key.json", "bodies[1].mass"},
    {"zero_dt.json", "dt"},
    {"negative_duration.json", "duration"},
    {"unknown_shape_type.json", "bodies[0].shape.type"},
    {"box_without_half_extents.json", "bodies[0].shape.half_extents"},
    {"zero_radius.json", "bodies[0].shape.radius"},
    {"unknown_constraint_type.json", "constraints[0].type"},
    {"hinge_limits_reversed.json", "constraints[0].upper_angle"},
    {"spring_without_hertz.json", "constraints[0].hertz"},
    {"moving_plane.json", "bodies[0].shape"},
    {"ninja_unknown_action.json", "ninja_rope.actions[0].do"},
    {"ninja_in_3d.json", "ninja_rope"},
    {"ninja_fire_without_aim.json", "ninja_rope.actions[0].aim"},
    {"spring_hertz_and_stiffness.json", "constraints[0].stiffness"},
    {"prismatic_without_axis_3d.json", "constraints[0].axis"},
    {"unknown_body_name.json", "constraints[0].b"},
    {"constraint_to_itself.json", "constraints[0].b"},
    {"two_static_bodies.json", "constraints[0]"},
    {"negative_length.json", "constraints[0].length"},
    {"unknown_solver.json", "solver.type"},
    {"zero_substeps.json", "solver.substeps"},
    {"fractional_iterations.json", "solver.iterations"},
    {"huge_iterations.json", "solver.iterations"},
    {"huge_substeps.json", "solver.substeps"},
    {"zero_iterations.json", "solver.iterations"},
    {"number_too_large.json", "dt (line 2, column 9)"},
    {"missing_shape_type.json", "bodies[0].shape.type: missing"},
    {"missing_constraint_type.json", "constraints[0].type: missing"},
    {"tiny_radius.json", "bodies[0].shape.radius"},
    {"generator_unknown_from.json", "generators[0].from"},
    {"nested_too_deep.json", "nested more than 64 levels"},
    {"beta_out_of_range.json", "solver.beta"},
    {"warm_start_not_bool.json", "solver.warm_start"},
    {"bad_order.json", "solver.order"},
    {"bad_stabilisation.json", "solver.stabilisation"},
    {"negative_compliance.json", "solver.compliance"},
    {"avbd_alpha_out_of_range.json", "solver.avbd_alpha"},
    {"relaxation_out_of_range.json", "solver.relaxation"},
    {"misspelled_field.json", "bodies[0].inverse_mas"},
    {"zero_quaternion.json", "bodies[0].orientation"},
    {"bodies_not_array.json", "bodies"},
    {"generator_bad_template.json", "generators[0].body.mass"},
    {"generator_zero_count.json", "generators[0].count"},
    {"terrain_missing_image.json", "terrain.image"},
    {"terrain_not_a_png.json", "terrain.image"},
    {"terrain_every_pixel_opaque.json", "terrain.image"},
    {"terrain_without_cell_size.json", "terrain.cell_size"},
    {"terrain_negative_cell_size.json", "terrain.cell_size"},
    {"terrain_misspelled_field.json", "terrain.orign"},
    {"terrain_in_3d.json", "terrain"},
    {"ninja_explode_without_terrain.json", "ninja_rope.actions[0].do"},
    {"ninja_explode_without_radius.json", "ninja_rope.actions[0].radius"},
};

TEST_F(Cli, EveryMalformedSceneGetsOneMessageAndNoOutput) {
  int checked = 0;
  for (const BadScene& bad : badScenes) {
    const std::string scene = std::string(BAD_SCENE_DIR) + "/" + bad.file;
    const Result r = run("run " + scene + " --state-out " + (dir_ / "state.json").string() + " --metrics " +
                         (dir_ / "metrics.csv").string());
    const std::string label = std::string("run ") + bad.file;
    EXPECT_EQ(r.status, 1) << label << ": " << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << label << ": " << r.err;
    EXPECT_NE(r.err.find(scene), std::string::npos) << label << " does not name the file: " << r.err;
    EXPECT_NE(r.err.find(bad.field), std::string::npos) << label << " does not name " << bad.field << ": " << r.err;
    EXPECT_TRUE(filesInDir().empty()) << label << " left output behind";
    ++checked;
  }
  // Every file in the folder is in the table.
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(BAD_SCENE_DIR)) ++files;
  EXPECT_EQ(checked, files);
}

// A level image that cannot be used: the message names the scene file, the field, the
// image as the scene gives it and what is wrong with it; nothing is written.
TEST_F(Cli, TerrainImageProblemsNameTheImage) {
  const struct {
    const char* scene;
    const char* mentions;
  } cases[] = {
      {"terrain_missing_image.json", "\"no_such_level.png\": cannot read"},
      {"terrain_not_a_png.json", "is not a PNG image"},
      {"terrain_every_pixel_opaque.json", "expected transparent pixels for the air"},
  };
  for (const auto& c : cases) {
    const std::string scene = std::string(BAD_SCENE_DIR) + "/" + c.scene;
    const Result r = run("snapshot " + scene + " --out " + (dir_ / "frame.png").string());
    expectOneLineError(r, 1, c.mentions);
    EXPECT_NE(r.err.find(scene + ": terrain.image: expected"), std::string::npos) << r.err;
    EXPECT_TRUE(filesInDir().empty()) << c.scene;
  }
}

// The run subcommand goes first in these argument lists.
TEST_F(Cli, RunWritesStateAndMetrics) {
  const fs::path state = dir_ / "state.json", metrics = dir_ / "metrics.csv";
  const Result r = run("run pendulum --steps 10 --state-out " + state.string() + " --metrics " + metrics.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const auto json = nlohmann::json::parse(readAll(state));
  EXPECT_EQ(json["scene"], "pendulum");
  EXPECT_EQ(json["dimension"], 2);
  EXPECT_EQ(json["steps"], 10);
  EXPECT_DOUBLE_EQ(json["time"].get<double>(), 10 * 0.004166666666666667);
  ASSERT_EQ(json["bodies"].size(), 2u);
  EXPECT_EQ(json["bodies"][0]["name"], "pivot");
  EXPECT_EQ(json["bodies"][1]["name"], "bob");
  EXPECT_EQ(json["bodies"][1]["position"].size(), 2u);
  EXPECT_TRUE(json["bodies"][1]["orientation"].is_number());
  ASSERT_EQ(json["constraints"].size(), 1u);
  EXPECT_EQ(json["constraints"][0]["name"], "rod");
  EXPECT_EQ(json["constraints"][0]["type"], "distance");
  EXPECT_LT(json["constraints"][0]["impulse"].get<double>(), 0.0);  // the rod holds the bob up
  EXPECT_TRUE(json["energy"]["kinetic"].get<double>() > 0.0);
  const std::string csv = readAll(metrics);
  EXPECT_EQ(lineCount(csv), 1 + 11);  // header, step 0, steps 1..10
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "step,time,max_error,rms_error,kinetic_energy,potential_energy,energy");
}

TEST_F(Cli, RunOverridesAndThreeDimensionalState) {
  const fs::path state = dir_ / "bridge.json";
  const Result r = run("run seed_rope_bridge --time 0.5 --iterations 4 --beta 0.2 --warm-start off --state-out " +
                       state.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto json = nlohmann::json::parse(readAll(state));
  EXPECT_EQ(json["steps"], 60);  // 0.5 s at 120 Hz
  EXPECT_EQ(json["solver"]["iterations"], 4);
  EXPECT_EQ(json["solver"]["warm_start"], false);
  EXPECT_EQ(json["bodies"].size(), 12u);
  EXPECT_EQ(json["bodies"][2]["name"], "link1");
  EXPECT_EQ(json["bodies"][2]["orientation"].size(), 4u);
  EXPECT_EQ(json["constraints"].size(), 11u);
  EXPECT_EQ(json["constraints"][10]["name"], "rod11");
}

TEST_F(Cli, SameRunTwiceGivesIdenticalFiles) {
  const fs::path a = dir_ / "a.json", b = dir_ / "b.json";
  ASSERT_EQ(run("run hanging_chain --steps 120 --state-out " + a.string()).status, 0);
  ASSERT_EQ(run("run hanging_chain --steps 120 --state-out " + b.string()).status, 0);
  EXPECT_EQ(readAll(a), readAll(b));
}

TEST_F(Cli, ListShowsEveryBuiltinScene) {
  const Result r = run("list");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* id : {"seed_rope_bridge", "rope_bridge_si", "pendulum", "hanging_chain", "stretched_chain",
                         "ninja_rope_swing"}) {
    EXPECT_NE(r.out.find(id), std::string::npos) << id;
  }
  EXPECT_EQ(r.out.find("invalid"), std::string::npos) << r.out;
}


TEST_F(Cli, MissingSceneFile) {
  expectOneLineError(run("run no_such_scene.json"), 1, "no_such_scene.json");
  expectOneLineError(run("run no_such_builtin"), 1, "sandbox list");
  expectOneLineError(run("run pendulm"), 1, "did you mean 'pendulum'?");
  expectOneLineError(run("run /no/such/dir/scene.json"), 1, "cannot read scene file '/no/such/dir/scene.json'");
}

TEST_F(Cli, UnwritableOutputFailsBeforeRunningAndWritesNothing) {
  expectOneLineError(run("run pendulum --state-out /nonexistent_dir/state.json"), 1, "/nonexistent_dir/state.json");
  expectOneLineError(run("run pendulum --metrics " + dir_.string()), 1, "is a directory");
  // Metrics writable, state not: neither appears.
  const fs::path metrics = dir_ / "m.csv";
  expectOneLineError(run("run pendulum --metrics " + metrics.string() + " --state-out /nonexistent_dir/s.json"), 1,
                     "/nonexistent_dir/s.json");
  EXPECT_TRUE(filesInDir().empty());
}

TEST_F(Cli, FailedRunLeavesAnExistingFileUntouched) {
  const fs::path state = dir_ / "state.json";
  std::ofstream(state) << "previous results\n";
  const Result r = run(std::string("run ") + BAD_SCENE_DIR + "/negative_mass.json --state-out " + state.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(readAll(state), "previous results\n");
  EXPECT_EQ(filesInDir().size(), 1u);
}

TEST_F(Cli, BadOptionValues) {
  expectOneLineError(run("run pendulum --dt 0"), 2, "--dt");
  expectOneLineError(run("run pendulum --dt nan"), 2, "--dt");
  expectOneLineError(run("run pendulum --substeps 0"), 2, "--substeps");
  expectOneLineError(run("run pendulum --beta 2"), 2, "--beta");
  expectOneLineError(run("run pendulum --solver magic"), 2, "magic");
  expectOneLineError(run("run pendulum --warm-start maybe"), 2, "--warm-start");
  expectOneLineError(run("run pendulum --steps 10 --time 1"), 2, "--time");
  expectOneLineError(run("run pendulum --steps ten"), 2, "--steps");
  expectOneLineError(run("run pendulum --bogus 3"), 2, "--bogus");
  expectOneLineError(run("run pendulum --time 1e300"), 2, "--time");
  expectOneLineError(run("run pendulum --state-out " + (dir_ / "x").string() + " --metrics " + (dir_ / "." / "x").string()),
                     2, "same file");
  expectOneLineError(run("fly"), 2, "fly");
}

// Rendering from the command line: what is written, and the message for what cannot be.
bool startsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }
const std::string pngSignature("\x89PNG\r\n\x1a\n", 8);

TEST_F(Cli, SnapshotWritesAPng) {
  const fs::path out = dir_ / "bridge.png";
  const Result r = run("snapshot seed_rope_bridge --step 30 --size 320x180 --overlay --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(startsWith(readAll(out), pngSignature));
  EXPECT_NE(r.out.find("step 30"), std::string::npos) << r.out;
}

TEST_F(Cli, SnapshotBadInputWritesNothing) {
  expectOneLineError(run("snapshot pendulum --size 12x12 --out " + (dir_ / "a.png").string()), 2, "--size");
  expectOneLineError(run("snapshot pendulum --size 640 --out " + (dir_ / "a.png").string()), 2, "WIDTHxHEIGHT");
  expectOneLineError(run("snapshot pendulum --colour-by mass --out " + (dir_ / "a.png").string()), 2, "--colour-by");
  expectOneLineError(run("snapshot pendulum --labels some --out " + (dir_ / "a.png").string()), 2, "--labels");
  expectOneLineError(run("snapshot pendulum --out /no/such/dir/a.png"), 1, "/no/such/dir/a.png");
  expectOneLineError(run("snapshot no_such_scene --out " + (dir_ / "a.png").string()), 1, "no_such_scene");
  expectOneLineError(run("snapshot pendulum --time -1 --out " + (dir_ / "a.png").string()), 2, "--time");
  EXPECT_TRUE(filesInDir().empty());
}

TEST_F(Cli, FramesEveryNthStep) {
  const fs::path frames = dir_ / "frames";
  const Result r = run("run pendulum --steps 20 --every 10 --size 160x90 --frames " + frames.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"frame_000000.png", "frame_000001.png", "frame_000002.png"}) {
    EXPECT_TRUE(startsWith(readAll(frames / name), pngSignature)) << name;
  }
  EXPECT_FALSE(fs::exists(frames / "frame_000003.png"));
  expectOneLineError(run("run pendulum --steps 2 --every 0 --frames " + frames.string()), 2, "--every");
  expectOneLineError(run("run pendulum --steps 2 --frames /proc/tether_frames"), 1, "/proc/tether_frames");
}

TEST_F(Cli, VideoNeedsFfmpegAndSaysSo) {
  const fs::path video = dir_ / "swing.mp4";
  // An empty PATH hides ffmpeg (the sandbox itself is run by its full path).
  expectOneLineError(run("run pendulum --steps 2 --video " + video.string(), "env PATH=" + dir_.string()), 1,
                     "needs ffmpeg, which is not installed");
  expectOneLineError(run("run pendulum --steps 2 --video " + (dir_ / "swing.avi").string()), 2, ".mp4 or .gif");
  EXPECT_TRUE(filesInDir().empty());
}

TEST_F(Cli, VideoThroughFfmpeg) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path gif = dir_ / "swing.gif", mp4 = dir_ / "swing.mp4";
  Result r = run("run pendulum --steps 12 --every 2 --size 160x90 --video " + gif.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(startsWith(readAll(gif), "GIF89a"));
  r = run("run pendulum --steps 12 --size 161x91 --video " + mp4.string());  // odd sides are padded
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(readAll(mp4).find("ftyp"), std::string::npos);
  EXPECT_EQ(filesInDir().size(), 2u);  // no temporary files left behind
}

TEST_F(Cli, ViewWithoutDisplaySaysSoAndPointsToSnapshot) {
  const Result r = run("view pendulum", "env -u DISPLAY -u WAYLAND_DISPLAY");
  expectOneLineError(r, 1, "no display");
  EXPECT_NE(r.err.find("sandbox snapshot"), std::string::npos);
  EXPECT_NE(r.err.find("--frames"), std::string::npos);
  // Bad input is reported as such even without a display.
  expectOneLineError(run("view no_such_scene", "env -u DISPLAY"), 1, "no_such_scene");
  expectOneLineError(run("view pendulum --screenshot " + (dir_ / "s.png").string(), "env -u DISPLAY"), 2,
                     "--exit-after");
}

// The trace: one line per row per iteration, the INTERFACE.md columns first.
TEST_F(Cli, TraceHasALinePerRowPerIteration) {
  const fs::path trace = dir_ / "trace.csv";
  // seed_rope_bridge: 11 one-row rods; 3 steps x 2 substeps x 4 iterations x 11 rows.
  Result r = run("run seed_rope_bridge --steps 3 --substeps 2 --iterations 4 --trace " + trace.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = readAll(trace);
  EXPECT_EQ(lineCount(text), 1 + 3 * 2 * 4 * 11);
  EXPECT_TRUE(startsWith(text, "step,substep,iteration,constraint,row,C,jv_before,bias,effective_mass,delta_lambda,"
                               "lambda,lower,upper,clamped,jv_after,"));
  EXPECT_NE(text.find("\n1,0,1,rod1,0,"), std::string::npos);
  EXPECT_NE(text.find("\n3,1,4,rod11,0,"), std::string::npos);

  r = run("run seed_rope_bridge --steps 10 --trace-steps 4:5 --trace-constraints rod2,rod7 --trace " + trace.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lineCount(readAll(trace)), 1 + 2 * 10 * 2);
}

// Contacts are rows too: the trace names them as they come ("contact platform/crate"),
// and a contact's normal row only pushes (lambda >= 0).
TEST_F(Cli, TraceNamesContactRows) {
  const fs::path trace = dir_ / "trace.csv";
  Result r = run("run lift --steps 3 --trace " + trace.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(readAll(trace));
  std::string line;
  std::getline(lines, line);  // header
  int contactNormals = 0;
  while (std::getline(lines, line)) {
    if (line.find("contact platform/crate,0,") == std::string::npos) continue;
    ++contactNormals;
    // lambda is the 11th column
    std::istringstream fields(line);
    std::string field;
    for (int k = 0; k < 11; ++k) std::getline(fields, field, ',');
    EXPECT_GE(std::stod(field), 0.0) << line;
  }
  EXPECT_GT(contactNormals, 0);
}

TEST_F(Cli, TraceFiltersAreChecked) {
  const std::string trace = " --trace " + (dir_ / "t.csv").string();
  expectOneLineError(run("run seed_rope_bridge --steps 2 --trace-steps 5:2" + trace), 2, "--trace-steps");
  expectOneLineError(run("run seed_rope_bridge --steps 2 --trace-steps x" + trace), 2, "--trace-steps");
  expectOneLineError(run("run seed_rope_bridge --steps 2 --trace-constraints rod1,nope" + trace), 2, "'nope'");
  expectOneLineError(run("run seed_rope_bridge --steps 2 --trace-steps 1:2"), 2, "need --trace");
  // 10,000 steps of a long chain unfiltered would be gigabytes: refused, with the way out.
  expectOneLineError(run("run heavy_rope --steps 100000" + trace), 2, "--trace-steps A:B");
  EXPECT_TRUE(filesInDir().empty());
}

TEST_F(Cli, SnapshotInsideAStep) {
  const fs::path out = dir_ / "panel.png";
  Result r = run("snapshot seed_rope_bridge --step 1 --iteration 10 --overlay solver --size 640x400 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("inside step 1, after iteration 10"), std::string::npos) << r.out;
  EXPECT_TRUE(startsWith(readAll(out), pngSignature));
  fs::remove(out);
  expectOneLineError(run("snapshot seed_rope_bridge --step 1 --iteration 11 --out " + out.string()), 2, "10 iterations");
  expectOneLineError(run("snapshot seed_rope_bridge --step 0 --iteration 1 --out " + out.string()), 2, "--iteration");
  expectOneLineError(run("snapshot seed_rope_bridge --overlay panel --out " + out.string()), 2, "--overlay");
  expectOneLineError(run("snapshot seed_rope_bridge --highlight rod99 --out " + out.string()), 2, "'rod99'");
  EXPECT_EQ(run("snapshot seed_rope_bridge --iteration 2 --out " + out.string()).status, 2);  // needs --step
  EXPECT_TRUE(filesInDir().empty());
}

// --compare: one table, a line per solver, in the order asked.
TEST_F(Cli, CompareRunsEachSolverAndPrintsATable) {
  Result r = run("run loaded_chain --time 1 --compare gauss-seidel,direct,xpbd");
  ASSERT_EQ(r.status, 0) << r.err;
  const size_t gs = r.out.find("| gauss-seidel |"), direct = r.out.find("| direct |"), xpbd = r.out.find("| xpbd |");
  ASSERT_NE(gs, std::string::npos) << r.out;
  ASSERT_NE(direct, std::string::npos) << r.out;
  ASSERT_NE(xpbd, std::string::npos) << r.out;
  EXPECT_LT(gs, direct);
  EXPECT_LT(direct, xpbd);
  r = run("run pendulum --time 0.5 --compare all");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* solver : {"gauss-seidel", "jacobi", "soft-step", "xpbd", "position-projection", "direct", "tutorial"}) {
    EXPECT_NE(r.out.find(std::string("| ") + solver + " |"), std::string::npos) << solver;
  }
  expectOneLineError(run("run pendulum --compare gauss-seidel,magic"), 2, "magic");
  expectOneLineError(run("run pendulum --compare direct --state-out " + (dir_ / "s.json").string()), 2, "--compare");
  expectOneLineError(run("run pendulum --relaxation 5"), 2, "--relaxation");
  EXPECT_EQ(run("run pendulum --order sideways").status, 2);
  EXPECT_TRUE(filesInDir().empty());
}

// The width and height a PNG's header gives.
std::pair<int, int> pngSize(const std::string& png) {
  auto at = [&](size_t i) {
    return (int(std::uint8_t(png[i])) << 24) | (int(std::uint8_t(png[i + 1])) << 16) |
           (int(std::uint8_t(png[i + 2])) << 8) | int(std::uint8_t(png[i + 3]));
  };
  if (png.size() < 24) return {0, 0};
  return {at(16), at(20)};
}

// --compare with frames: the solvers side by side in tiled frames of the size asked for;
// alone it stays the table.
TEST_F(Cli, CompareWithFramesOrSnapshotWritesTiledFrames) {
  const fs::path frames = dir_ / "frames", shot = dir_ / "tiles.png";
  Result r = run("run pendulum --steps 20 --every 10 --size 320x180 --compare gauss-seidel,xpbd --frames " +
                 frames.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("gauss-seidel, xpbd, side by side"), std::string::npos) << r.out;
  for (const char* name : {"frame_000000.png", "frame_000001.png", "frame_000002.png"}) {
    EXPECT_EQ(pngSize(readAll(frames / name)), std::make_pair(320, 180)) << name;
  }
  EXPECT_FALSE(fs::exists(frames / "frame_000003.png"));
  r = run("snapshot pendulum --step 10 --size 640x360 --compare gauss-seidel,direct,jacobi --out " + shot.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(pngSize(readAll(shot)), std::make_pair(640, 360));
  fs::remove_all(frames);
  fs::remove(shot);
  expectOneLineError(run("run pendulum --compare all --frames " + frames.string()), 2, "two to four");
  expectOneLineError(run("snapshot pendulum --compare direct --out " + shot.string()), 2, "two to four");
  expectOneLineError(run("snapshot pendulum --compare direct,xpbd --step 1 --iteration 1 --out " + shot.string()), 2,
                     "--iteration");
  expectOneLineError(run("snapshot pendulum --compare direct,xpbd --overlay solver --out " + shot.string()), 2,
                     "--overlay solver");
  expectOneLineError(run("run pendulum --compare direct,xpbd --frames " + frames.string() + " --metrics " +
                         (dir_ / "m.csv").string()),
                     2, "--compare");
  EXPECT_TRUE(filesInDir().empty());
}

}  // namespace

namespace {

using namespace tether::testing;

// Breakable joints as a user sees them: the trace's "break" lines (step, the last
// substep, iteration 0, one per row), "broken" in the state file for breakable
// constraints only, and a run resumed from a state after the break goes on as the run
// straight through (the broken joint stays broken).
TEST_F(Cli, BreakableJointsBreakInTheTraceAndTheState) {
  const fs::path trace = dir_ / "trace.csv", state = dir_ / "state.json";
  Result r = run("run snapping_bridge --solver gauss-seidel --steps 60 --trace-steps 50:60 --trace " + trace.string() +
                 " --state-out " + state.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(readAll(trace));
  std::string line;
  std::vector<std::string> breaks;
  while (std::getline(lines, line)) {
    if (line.find(",break,") != std::string::npos) breaks.push_back(line);
  }
  // gauss-seidel at the scene's 4 substeps: joint10's two point rows break in step 54.
  ASSERT_EQ(breaks.size(), 2u) << readAll(trace).substr(0, 400);
  EXPECT_TRUE(startsWith(breaks[0], "54,3,0,joint10,0,")) << breaks[0];
  EXPECT_TRUE(startsWith(breaks[1], "54,3,0,joint10,1,")) << breaks[1];
  const nlohmann::json s = nlohmann::json::parse(readAll(state));
  for (const auto& c : s["constraints"]) {
    EXPECT_EQ(c["broken"].get<bool>(), c["name"] == "joint10") << c.dump();
    if (c["name"] == "joint10") {
      EXPECT_EQ(c["error"].get<double>(), 0.0);
    }
  }
  // A scene without breakable constraints says nothing of breaking.
  r = run("run pendulum --steps 2 --state-out " + state.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(readAll(state).find("broken"), std::string::npos);

  const fs::path first = dir_ / "first.json", resumed = dir_ / "resumed.json", straight = dir_ / "straight.json";
  ASSERT_EQ(run("run snapping_bridge --solver gauss-seidel --steps 60 --state-out " + first.string()).status, 0);
  r = run("run snapping_bridge --solver gauss-seidel --steps 30 --resume " + first.string() + " --state-out " +
          resumed.string());
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(run("run snapping_bridge --solver gauss-seidel --steps 90 --state-out " + straight.string()).status, 0);
  const nlohmann::json a = nlohmann::json::parse(readAll(resumed)), b = nlohmann::json::parse(readAll(straight));
  EXPECT_EQ(a["steps"], b["steps"]);
  EXPECT_EQ(a["bodies"], b["bodies"]);
  EXPECT_EQ(a["constraints"], b["constraints"]);
}

}  // namespace
