// `sandbox bench` as a user runs it: a tiny bench (one scene, two solvers) whose CSV
// agrees with `sandbox run` of the same scene file and settings; the peers, when built,
// against the numbers Box2D and Bullet are known to reach; bad options. Nothing here is
// timed: the bench's times are reported, never asserted.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/CliFixture.h"

namespace {

using namespace tether::testing;
namespace fs = std::filesystem;

using CsvRow = std::map<std::string, std::string>;

// A CSV file with a header row; fields hold no quoted commas in the columns read here.
std::vector<CsvRow> readCsv(const fs::path& path) {
  std::istringstream in(readAll(path));
  std::string line;
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
  auto split = [](const std::string& text) {
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (char c : text) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) fields.push_back(std::exchange(field, ""));
      else field += c;
    }
    fields.push_back(field);
    return fields;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const auto fields = split(line);
    CsvRow row;
    for (size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

class Bench : public Cli {};

TEST_F(Bench, TinyBenchAgreesWithARunOfTheSameSettings) {
  const fs::path out = dir_ / "bench";
  const Result r = run("bench --scenes p3_load_100 --solvers gauss-seidel,direct --quick --scaling off --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "summary.md"));
  EXPECT_TRUE(fs::exists(out / "scenes" / "p3_load_100.json"));
  EXPECT_TRUE(fs::exists(out / "plots" / "p3_load_100.png")) << r.err;  // matplotlib comes with install-deps
  const auto rows = readCsv(out / "bench.csv");
  ASSERT_EQ(rows.size(), 6u + 2u);  // gauss-seidel: 3 iteration counts x 2 substep counts; direct: 2 substep counts
  int checked = 0;
  for (const CsvRow& row : rows) {
    EXPECT_EQ(row.at("scene"), "p3_load_100");
    ASSERT_TRUE(row.at("status") == "ok" || row.at("status") == "blew_up") << row.at("status");
    if (row.at("status") != "ok") continue;
    // The same settings through `sandbox run`, step by step in its metrics file.
    const fs::path metrics = dir_ / "metrics.csv";
    const Result again = run("run " + (out / "scenes" / "p3_load_100.json").string() + " --solver " + row.at("solver") +
                             " --iterations " + row.at("iterations") + " --substeps " + row.at("substeps") +
                             " --metrics " + metrics.string());
    ASSERT_EQ(again.status, 0) << again.err;
    const auto steps = readCsv(metrics);
    ASSERT_EQ(long(steps.size()), std::stol(row.at("steps")) + 1);  // step 0 too
    double largest = 0.0;
    for (size_t i = 1; i < steps.size(); ++i) largest = std::max(largest, std::stod(steps[i].at("max_error")));
    EXPECT_EQ(std::stod(row.at("max_joint_error_end")), std::stod(steps.back().at("max_error"))) << row.at("effort");
    EXPECT_EQ(std::stod(row.at("max_joint_error_run")), largest) << row.at("effort");
    // P3 starts in its exact equilibrium: the direct solver keeps it there.
    if (row.at("solver") == "direct") {
      EXPECT_LT(std::stod(row.at("equilibrium_error")), 1e-9);
    }
    EXPECT_GT(std::stod(row.at("us_per_step")), 0.0);
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

// Box2D 2.4.1 with 8 velocity and 3 position iterations on P3 with 100 kg reaches 9.2 mm
// at t = 10 s, and Bullet's sequential impulse at 8 iterations 37 cm: the numbers the
// hard-case list has from the peers' own benchmark of the same scene.
TEST_F(Bench, PeersReachWhatTheyAreKnownToReach) {
  const Result list = run("bench --list");
  ASSERT_EQ(list.status, 0) << list.err;
  if (list.out.find("box2d (not built") != std::string::npos) GTEST_SKIP() << "Box2D is not built in";
  const fs::path out = dir_ / "bench";
  const Result r = run("bench --scenes p3_load_100 --solvers box2d,bullet-si,bullet-multibody --quick --scaling off --out " +
                       out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  bool box2d = false, bullet = false, multibody = false;
  for (const CsvRow& row : readCsv(out / "bench.csv")) {
    ASSERT_EQ(row.at("status"), "ok") << row.at("contender") << " " << row.at("note");
    const double error = std::stod(row.at("max_joint_error_end"));
    if (row.at("contender") == "box2d" && row.at("effort") == "8+3") {
      EXPECT_NEAR(error, 9.2e-3, 0.5e-3);
      box2d = true;
    }
    if (row.at("contender") == "bullet-si" && row.at("effort") == "8 it") {
      EXPECT_NEAR(error, 0.37, 0.02);
      bullet = true;
    }
    if (row.at("contender") == "bullet-multibody") {  // reduced coordinates: no joint error
      EXPECT_LT(error, 1e-9);
      multibody = true;
    }
  }
  EXPECT_TRUE(box2d && bullet && multibody);
}

TEST_F(Bench, SaysWhatAPeerCannotBuild) {
  const Result list = run("bench --list");
  if (list.out.find("bullet-si (not built") != std::string::npos) GTEST_SKIP() << "Bullet is not built in";
  const fs::path out = dir_ / "bench";
  const Result r = run("bench --scenes p1_rope_bridge --solvers bullet-si --quick --scaling off --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = readCsv(out / "bench.csv");
  ASSERT_EQ(rows.size(), 1u);  // one line for the scene, not one per effort
  EXPECT_EQ(rows[0].at("status"), "unsupported");
  EXPECT_NE(rows[0].at("note").find("distance joint"), std::string::npos) << rows[0].at("note");
}

TEST_F(Bench, BadOptions) {
  expectOneLineError(run("bench --scenes p9 --out " + (dir_ / "b").string()), 2, "p9");
  expectOneLineError(run("bench --solvers magic --out " + (dir_ / "b").string()), 2, "magic");
  expectOneLineError(run("bench --repeats 0 --out " + (dir_ / "b").string()), 2, "--repeats");
  expectOneLineError(run("bench --scaling maybe"), 2, "--scaling");
  std::ofstream(dir_ / "file") << "x";
  expectOneLineError(run("bench --quick --out " + (dir_ / "file").string()), 1, "not a folder");
  EXPECT_FALSE(fs::exists(dir_ / "b"));
}

}  // namespace
