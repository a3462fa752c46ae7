// Faults a careless or hostile user meets the program with (the hard-input issue's
// list): a crash, replaced devices and links, a corrupt video, hangs, non-finite
// outputs, half-written files, the trace's size, unclear messages, careless options.
// Each is run as a user runs the program; what must hold: one line on stderr naming what
// is wrong, a status that says what kind of fault it was, and nothing left behind.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "tests/cli/CliFixture.h"

extern char** environ;

namespace {

using namespace tether::testing;
namespace fs = std::filesystem;

class Fault : public Cli {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  // Every file in the test's folder whose name starts with a dot: a temporary left behind.
  std::vector<std::string> hiddenFiles(const fs::path& folder) const {
    std::vector<std::string> hidden;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
      if (entry.path().filename().string().rfind('.', 0) == 0) hidden.push_back(entry.path().string());
    }
    return hidden;
  }
};

// 1. A value nested tens of thousands of levels deep in a field that is rejected.
TEST_F(Fault, DeeplyNestedValueIsRefusedNotACrash) {
  const std::string deep(70000, '[');
  const fs::path scene = write("deep.json", "{ \"dimension\": " + deep + std::string(70000, ']') + ", \"bodies\": [] }");
  expectOneLineError(run("run " + scene.string()), 1, "nested more than 64 levels deep");
}

// 2. A device is written, not replaced; a symbolic link is written through.
TEST_F(Fault, DevicesAndFifosAreWrittenLinksWrittenThrough) {
  const fs::path fifo = dir_ / "metrics.fifo", received = dir_ / "received.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string reader = "cat " + fifo.string() + " > " + received.string() + " &";
  ASSERT_EQ(std::system(reader.c_str()), 0);
  ASSERT_EQ(run("run pendulum --steps 5 --metrics " + fifo.string()).status, 0);
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced";
  for (int i = 0; i < 50 && lineCount(readAll(received)) < 7; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(lineCount(readAll(received)), 7);  // header, steps 0 to 5
  ASSERT_EQ(run("run pendulum --steps 5 --metrics /dev/null").status, 0);
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));

  const fs::path target = dir_ / "target.json", link = dir_ / "link.json";
  std::ofstream(target) << "old";
  fs::create_symlink(target, link);
  ASSERT_EQ(run("run pendulum --steps 5 --state-out " + link.string()).status, 0);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(nlohmann::json::parse(readAll(target))["steps"], 5);
  expectOneLineError(run("run pendulum --steps 5 --metrics /dev/full"), 1, "No space left on device");
}

// 3. A video cut short by a full disk (here a file-size limit) is an error, not "written".
TEST_F(Fault, AVideoCutShortIsAnError) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path video = dir_ / "cut.mp4", state = dir_ / "state.json";
  const Result r = run("run pendulum --steps 200 --size 160x90 --video " + video.string() + " --state-out " +
                           state.string(),
                       "ulimit -f 2;");
  expectOneLineError(r, 1, "--video");
  EXPECT_FALSE(fs::exists(video));
  EXPECT_FALSE(fs::exists(state)) << "the state was written although the video failed";
  EXPECT_TRUE(hiddenFiles(dir_).empty());
}

// 4. Work beyond a stated limit is refused, with an override; files that never end or
// block are not read.
TEST_F(Fault, WorkBeyondTheLimitAndEndlessFilesAreRefused) {
  expectOneLineError(run("run pendulum --iterations 1000000000"), 2, "--iterations");
  expectOneLineError(run("run hanging_chain --iterations 10000 --substeps 10000"), 2, "--allow-long-run");
  EXPECT_EQ(run("run hanging_chain --iterations 10000 --substeps 10000 --steps 0 --allow-long-run").status, 0);
  const fs::path fifo = dir_ / "scene.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectOneLineError(run("run " + fifo.string(), "timeout 20"), 1, "not a regular file");
  expectOneLineError(run("run /dev/zero", "timeout 20"), 1, "not a regular file");
  const fs::path big = dir_ / "big.json";
  {
    std::ofstream out(big);
    out << "{ \"dimension\": 2, \"description\": \"" << std::string(65 << 20, 'x') << "\" }";
  }
  expectOneLineError(run("run " + big.string()), 1, "larger than 64 MB");
}

// 5. Every number written is checked: a finite state whose energy overflows diverged.
TEST_F(Fault, NonFiniteOutputsAreADivergence) {
  const fs::path fast = write("fast.json", R"({ "dimension": 2, "gravity": [0, 0], "bodies": [
      { "name": "a", "shape": { "type": "circle", "radius": 1 }, "position": [0, 0], "mass": 1,
        "linear_velocity": [1e200, 0] } ] })");
  const fs::path state = dir_ / "state.json", metrics = dir_ / "metrics.csv";
  expectOneLineError(run("run " + fast.string() + " --steps 2 --state-out " + state.string()), 3, "energy.kinetic");
  expectOneLineError(run("run " + fast.string() + " --steps 2 --metrics " + metrics.string()), 3, "not finite");
  EXPECT_FALSE(fs::exists(state));
  EXPECT_FALSE(fs::exists(metrics));
  // Huge quaternion components are normalised, not turned into a zero rotation.
  const fs::path turned = write("turned.json", R"({ "dimension": 3, "gravity": [0, 0, 0], "bodies": [
      { "name": "a", "shape": { "type": "sphere", "radius": 1 }, "position": [0, 0, 0], "mass": 1,
        "orientation": [1e300, 1e300, 1e300, 1e300] } ] })");
  ASSERT_EQ(run("run " + turned.string() + " --steps 2 --state-out " + state.string()).status, 0);
  const auto q = nlohmann::json::parse(readAll(state))["bodies"][0]["orientation"];
  for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(q[size_t(k)].get<double>(), 0.5);
}

// 6. Outputs appear together at the end or not at all, also when interrupted or killed.
TEST_F(Fault, NothingHalfWrittenWhenARunFailsIsInterruptedOrKilled) {
  // A run that diverges after it has written frames: no frames, no folder.
  const fs::path blowUp = write("blowup.json", R"({ "dimension": 2, "gravity": [0, 0], "dt": 1, "bodies": [
      { "name": "a", "shape": { "type": "circle", "radius": 1 }, "position": [0, 0], "mass": 1,
        "linear_velocity": [1e308, 0] } ] })");
  const fs::path frames = dir_ / "frames";
  expectOneLineError(run("run " + blowUp.string() + " --steps 5 --frames " + frames.string() + " --size 64x64"), 3,
                     "diverged");
  EXPECT_FALSE(fs::exists(frames));

  for (int signal : {SIGINT, SIGTERM, SIGHUP, SIGKILL}) {
    const fs::path out = dir_ / ("signal" + std::to_string(signal));
    fs::create_directories(out);
    const std::vector<std::string> words = {SANDBOX_EXECUTABLE, "run", "hanging_chain", "--steps", "5000000",
                                            "--state-out", (out / "s.json").string(), "--metrics", (out / "m.csv").string(),
                                            "--trace", (out / "t.csv").string(), "--trace-steps", "1:2", "--frames",
                                            (out / "frames").string(), "--every", "100000", "--size", "64x64"};
    std::vector<char*> argv;
    for (const std::string& w : words) argv.push_back(const_cast<char*>(w.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 2, (dir_ / ("stderr" + std::to_string(signal))).c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (signal == SIGKILL) {
      EXPECT_TRUE(WIFSIGNALED(status));
    } else {
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << "signal " << signal;
      EXPECT_NE(readAll(dir_ / ("stderr" + std::to_string(signal))).find("interrupted"), std::string::npos);
    }
    std::vector<std::string> left;
    for (const auto& entry : fs::recursive_directory_iterator(out)) left.push_back(entry.path().string());
    // A killed run cannot remove the frames folder it made, but leaves no file in it.
    if (signal == SIGKILL && left.size() == 1 && fs::is_directory(left[0])) left.clear();
    EXPECT_TRUE(left.empty()) << "signal " << signal << " left " << left.size() << " entries, the first " << left[0];
  }
}

// 7. The trace's size is judged in bytes, relax iterations counted.
TEST_F(Fault, TraceGuardCountsRelaxIterationsAndBytes) {
  const fs::path trace = dir_ / "t.csv";
  // 30,000 steps x 8 iterations x 100 rows = 2.4e7 lines; soft step relaxes 8 more.
  expectOneLineError(run("run hanging_chain --steps 30000 --trace " + trace.string()), 2, "2.4e+07 lines (about 4.8 GB");
  expectOneLineError(run("run hanging_chain --steps 30000 --solver soft-step --trace " + trace.string()), 2,
                     "4.8e+07 lines (about 9.6 GB");
  // 2 GB is about 1e7 lines: 7,000 steps of soft step are over it because of their relax
  // iterations (Gauss-Seidel's 5.6e6 lines would be written).
  expectOneLineError(run("run hanging_chain --steps 7000 --solver soft-step --trace " + trace.string()), 2,
                     "11200000 lines");
  EXPECT_FALSE(fs::exists(trace));
}

// 8. Messages that name the field, the line and the option actually given.
TEST_F(Fault, MessagesNameWhatIsWrong) {
  const fs::path tiny = write("tiny_dt.json", R"({ "dimension": 2, "dt": 1e-300, "bodies": [] })");
  const Result tooMany = run("run " + tiny.string());
  expectOneLineError(tooMany, 2, "the scene's dt");
  EXPECT_EQ(tooMany.err.find("--time"), std::string::npos) << "blames --time, which was not given";
  expectOneLineError(run("run pendulum --dt 1e308"), 2, "not one step would run");
  const fs::path axis = write("axis.json", R"({ "dimension": 3, "bodies": [
      { "name": "a", "shape": { "type": "point" }, "position": [0, 0, 0], "static": true },
      { "name": "b", "shape": { "type": "box", "half_extents": [1, 1, 1] }, "position": [0, -2, 0], "mass": 1 } ],
    "constraints": [ { "type": "hinge", "a": "a", "b": "b", "pivot": [0, 0, 0], "axis": [1e300, 1e300, 1e300] } ] })");
  EXPECT_EQ(run("run " + axis.string() + " --steps 10").status, 0) << "a huge axis is a direction";
  fs::create_symlink(dir_ / "loop_b.json", dir_ / "loop_a.json");
  fs::create_symlink(dir_ / "loop_a.json", dir_ / "loop_b.json");
  expectOneLineError(run("run " + (dir_ / "loop_a.json").string()), 1, "a loop of symbolic links");
  expectOneLineError(run("run pendulum --steps 1 -- extra"), 2, "unexpected argument 'extra'");
  expectOneLineError(run("run pendulum --steps 1 --state-out ''"), 2, "--state-out: expected a file name");
  // A scene without a name is called after its file, wherever it is run from.
  const fs::path unnamed = write("unnamed_scene.json", R"({ "dimension": 2, "bodies": [] })");
  const fs::path state = dir_ / "state.json";
  ASSERT_EQ(run("run " + unnamed.string() + " --steps 1 --state-out " + state.string()).status, 0);
  EXPECT_EQ(nlohmann::json::parse(readAll(state))["scene"], "unnamed_scene");
}

// 9. Options as careful as scene files.
TEST_F(Fault, CarelessOptions) {
  expectOneLineError(run("run pendulum --stpes 10"), 2, "did you mean '--steps'?");
  expectOneLineError(run("run pendulum --iterations 0"), 2, "--iterations");
  expectOneLineError(run("snapshot pendulum --out " + (dir_ / "x.jpg").string()), 2, ".png");
  expectOneLineError(run("run pendulum --size 320x200"), 2, "--size");
  expectOneLineError(run("run pendulum --colour-by type"), 2, "--colour-by");
  expectOneLineError(run("run pendulum --steps 10 --trace " + (dir_ / "t.csv").string() + " --trace-steps 20:30"), 2,
                     "empty trace");
  EXPECT_TRUE(filesInDir().empty());
  // A long run says how far it is (after two seconds).
  const Result longRun = run("run hanging_chain --steps 6000 --iterations 400");
  ASSERT_EQ(longRun.status, 0) << longRun.err;
  EXPECT_NE(longRun.err.find("run ["), std::string::npos) << "no progress shown: " << longRun.err;
}

// Save and resume: a run stopped half-way and resumed from its state file ends exactly
// as the run that never stopped, for every built-in scene (contacts, controllers, every
// solver the scenes use).
TEST_F(Fault, ResumeIsBitIdenticalForEveryBuiltInScene) {
  const Result list = run("list");
  ASSERT_EQ(list.status, 0);
  std::istringstream lines(list.out);
  int scenes = 0;
  for (std::string line; std::getline(lines, line);) {
    const std::string id = line.substr(0, line.find(' '));
    const fs::path whole = dir_ / "whole.json", half = dir_ / "half.json", resumed = dir_ / "resumed.json";
    ASSERT_EQ(run("run " + id + " --steps 40 --state-out " + whole.string()).status, 0) << id;
    ASSERT_EQ(run("run " + id + " --steps 20 --state-out " + half.string()).status, 0) << id;
    const Result r = run("run " + id + " --resume " + half.string() + " --steps 20 --state-out " + resumed.string());
    ASSERT_EQ(r.status, 0) << id << ": " << r.err;
    EXPECT_EQ(readAll(resumed), readAll(whole)) << id << ": the resumed run differs from the whole one";
    ++scenes;
  }
  EXPECT_GE(scenes, 25);
  // Without a duration, a resumed run goes on to the end of the scene's.
  const fs::path half = dir_ / "half.json", rest = dir_ / "rest.json";
  ASSERT_EQ(run("run pendulum --steps 600 --state-out " + half.string()).status, 0);
  ASSERT_EQ(run("run pendulum --resume " + half.string() + " --state-out " + rest.string()).status, 0);
  EXPECT_EQ(nlohmann::json::parse(readAll(rest))["steps"], 2400);  // 10 s at 240 Hz
  // A state of another scene, or a damaged one, is refused.
  expectOneLineError(run("run hanging_chain --resume " + half.string()), 1, "another scene");
  std::string damaged = readAll(half);
  damaged.replace(damaged.find("\"warm_start\": ["), 15, "\"warm_start\": [\"x\", ");
  std::ofstream(dir_ / "damaged.json") << damaged;
  expectOneLineError(run("run pendulum --resume " + (dir_ / "damaged.json").string()), 1, "warm_start");
}

}  // namespace
