#include "sandbox/bench/BenchCases.h"

#include <cmath>
#include <numbers>
#include <string>

#include "sandbox/commands/SceneCatalog.h"
#include "sandbox/bench/DiscreteCatenary.h"

namespace tether::sandbox {

namespace {

using json = nlohmann::json;

constexpr double g = 9.81;

json solverDefaults() {
  return {{"type", "gauss-seidel"}, {"iterations", 8}, {"substeps", 1}, {"beta", 0.1}, {"warm_start", true}};
}

json sceneHeader(const std::string& name, const std::string& description, double dt, double duration) {
  return {{"name", name},         {"description", description}, {"dimension", 2},
          {"gravity", {0.0, -g}}, {"dt", dt},                   {"duration", duration},
          {"solver", solverDefaults()}};
}

json box(double halfX, double halfY) { return {{"type", "box"}, {"half_extents", {halfX, halfY}}}; }
json point() { return {{"type", "point"}}; }

// A built-in scene file, with the bench's changes (dt, duration) on top.
json builtinScene(const std::string& id) { return json::parse(readTextFile(resolveScenePath(id))); }

// P3: 10 links of 0.5 x 0.1 m and 1 kg hanging along -y from a static pin, and a 0.5 m
// box of M kg pinned at its top centre to the last link's end; at rest, which is its
// exact equilibrium (every joint carries the weight below it).
json loadedChainScene(double loadMass) {
  json scene = sceneHeader("P3: chain with a " + std::to_string(int(loadMass)) + " kg load",
                           "10 box links of 0.5 x 0.1 m and 1 kg on pin joints hanging at rest, a 0.5 m box of " +
                               std::to_string(int(loadMass)) + " kg pinned below (HARD_CASES P3)",
                           1.0 / 60.0, 10.0);
  scene["bodies"] = {{{"name", "pin"}, {"shape", point()}, {"position", {0.0, 0.0}}, {"static", true}},
                     {{"name", "load"}, {"shape", box(0.25, 0.25)}, {"position", {0.0, -5.25}}, {"mass", loadMass}}};
  scene["generators"] = {{{"type", "chain"},
                          {"count", 10},
                          {"prefix", "link"},
                          {"from", "pin"},
                          {"to", "load"},
                          {"first_position", {0.0, -0.25}},
                          {"spacing", {0.0, -0.5}},
                          {"body", {{"shape", box(0.05, 0.25)}, {"mass", 1.0}}},
                          {"joint", {{"type", "ball_socket"}, {"anchor_a", {0.0, -0.25}}, {"anchor_b", {0.0, 0.25}}, {"prefix", "pin"}}},
                          {"from_anchor", {0.0, 0.0}},
                          {"to_anchor", {0.0, 0.25}}}};
  return scene;
}

// P4: 20 planks (1 x 0.2 m, 1 kg) pinned end to end between pins 18 m apart, 100 kg
// pinned to the middle node, started in the exact equilibrium: the nodes of a discrete
// catenary in which every inner node carries half of each of its planks (1 kg) and the
// middle one also the load.
json loadedBridgeAtRest() {
  constexpr int planks = 20;
  constexpr double span = 18.0, load = 100.0;
  std::vector<double> weights(planks - 1, 1.0 * g), lengths(planks, 1.0);
  weights[planks / 2 - 1] += load * g;
  const CatenaryShape shape = discreteCatenary(weights, lengths, span);
  json scene = sceneHeader("P4: loaded bridge at rest",
                      "20 planks (1 x 0.2 m, 1 kg) on pin joints between pins 18 m apart, 100 kg pinned to the middle "
                      "node, started in its exact equilibrium (HARD_CASES P4)",
                      1.0 / 60.0, 10.0);
  json bodies = {{{"name", "left"}, {"shape", point()}, {"position", {0.0, 0.0}}, {"static", true}},
                 {{"name", "right"}, {"shape", point()}, {"position", {span, 0.0}}, {"static", true}}};
  json constraints = json::array();
  auto node = [&](int k) { return json{shape.nodes[size_t(k)].x(), shape.nodes[size_t(k)].y()}; };
  for (int k = 0; k < planks; ++k) {
    const Eigen::Vector2d a = shape.nodes[size_t(k)], b = shape.nodes[size_t(k + 1)];
    const Eigen::Vector2d centre = 0.5 * (a + b);
    bodies.push_back({{"name", "plank" + std::to_string(k + 1)},
                      {"shape", box(0.5, 0.1)},
                      {"position", {centre.x(), centre.y()}},
                      {"orientation", std::atan2(b.y() - a.y(), b.x() - a.x())},
                      {"mass", 1.0}});
    const std::string left = k == 0 ? "left" : "plank" + std::to_string(k);
    constraints.push_back({{"type", "ball_socket"},
                           {"name", k == 0 ? "pin_left" : "joint" + std::to_string(k)},
                           {"a", left},
                           {"b", "plank" + std::to_string(k + 1)},
                           {"pivot", node(k)}});
  }
  constraints.push_back({{"type", "ball_socket"}, {"name", "pin_right"}, {"a", "plank20"}, {"b", "right"}, {"pivot", node(planks)}});
  bodies.push_back({{"name", "load"}, {"shape", point()}, {"position", node(planks / 2)}, {"mass", load}});
  constraints.push_back({{"type", "ball_socket"}, {"name", "load_pin"}, {"a", "plank10"}, {"b", "load"}, {"pivot", node(planks / 2)}});
  scene["bodies"] = bodies;
  scene["constraints"] = constraints;
  return scene;
}

// HARD_CASES 10: a side x side grid of 0.4 m boxes of 1 kg, 0.5 m apart, each joined to
// its right and upper neighbour by a pin joint half-way between them; the top row's
// corners and middle body are static.
json jointGridScene(int side, double duration) {
  json scene = sceneHeader("joint grid " + std::to_string(side) + " x " + std::to_string(side),
                           "a grid of boxes joined to their neighbours by pin joints, hanging from three static bodies "
                           "of its top row (HARD_CASES 10)",
                           1.0 / 60.0, duration);
  json bodies = json::array(), constraints = json::array();
  auto name = [&](int x, int y) { return "b" + std::to_string(x) + "_" + std::to_string(y); };
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      json body = {{"name", name(x, y)}, {"shape", box(0.2, 0.2)}, {"position", {0.5 * x, 0.5 * y}}};
      if (y == side - 1 && (x == 0 || x == side - 1 || x == side / 2)) body["static"] = true;
      else body["mass"] = 1.0;
      bodies.push_back(body);
    }
  }
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      if (x + 1 < side) {
        constraints.push_back({{"type", "ball_socket"}, {"a", name(x, y)}, {"b", name(x + 1, y)}, {"pivot", {0.5 * x + 0.25, 0.5 * y}}});
      }
      if (y + 1 < side) {
        constraints.push_back({{"type", "ball_socket"}, {"a", name(x, y)}, {"b", name(x, y + 1)}, {"pivot", {0.5 * x, 0.5 * y + 0.25}}});
      }
    }
  }
  scene["bodies"] = bodies;
  scene["constraints"] = constraints;
  return scene;
}

// The large-amplitude period of a pendulum, T = 4 sqrt(L / g) K(sin(theta0 / 2)), with
// the complete elliptic integral K(k) = pi / (2 AGM(1, sqrt(1 - k^2))).
double pendulumPeriod(double length, double amplitude) {
  const double k = std::sin(amplitude / 2.0);
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 40; ++i) {
    const double mean = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = mean;
  }
  return 4.0 * std::sqrt(length / g) * std::numbers::pi / (2.0 * a);
}

}  // namespace

const char* metricName(BenchMetric metric) {
  switch (metric) {
    case BenchMetric::JointErrorOverRun: return "max_joint_error_run";
    case BenchMetric::JointErrorAtEnd: return "max_joint_error_end";
    case BenchMetric::EnergyDrift: return "energy_drift";
    case BenchMetric::EquilibriumAtEnd: return "equilibrium_error";
  }
  return "?";
}

json pinnedChainScene(int links, double dt, double duration) {
  json scene = sceneHeader(std::to_string(links) + "-link chain released horizontal",
                           std::to_string(links) + " box links of 0.5 x 0.1 m and 1 kg on pin joints, pinned at the "
                           "origin, released from horizontal (HARD_CASES 3, P2 at 100 links)",
                           dt, duration);
  scene["bodies"] = {{{"name", "pin"}, {"shape", point()}, {"position", {0.0, 0.0}}, {"static", true}}};
  scene["generators"] = {{{"type", "chain"},
                          {"count", links},
                          {"prefix", "link"},
                          {"from", "pin"},
                          {"first_position", {0.25, 0.0}},
                          {"spacing", {0.5, 0.0}},
                          {"body", {{"shape", box(0.25, 0.05)}, {"mass", 1.0}}},
                          {"joint", {{"type", "ball_socket"}, {"anchor_a", {0.25, 0.0}}, {"anchor_b", {-0.25, 0.0}}, {"prefix", "pin"}}},
                          {"from_anchor", {0.0, 0.0}}}};
  return scene;
}

std::vector<BenchCase> benchCases() {
  std::vector<BenchCase> cases;
  // atRest: the scene starts at rest in its exact equilibrium (the reference is the start).
  auto add = [&](std::string id, std::string title, std::string reference, json scene, BenchMetric metric, bool quick,
                 bool atRest = false, std::vector<Eigen::Vector3d> equilibrium = {}) {
    cases.push_back(BenchCase{std::move(id), std::move(title), std::move(reference), std::move(scene), metric, atRest,
                              std::move(equilibrium), quick});
  };

  {  // P1: the tutorial's bridge in SI and 2D; it starts straight, every rod 1 m short.
    json scene = builtinScene("rope_bridge_2d");
    std::vector<double> weights(10, 0.2 * g), lengths(11, 3.0);
    const CatenaryShape shape = discreteCatenary(weights, lengths, 24.0);
    std::vector<Eigen::Vector3d> rest = {{0, 0, 0}, {24, 0, 0}};  // start, end, then link1..link10
    for (int i = 1; i <= 10; ++i) rest.emplace_back(shape.nodes[size_t(i)].x(), shape.nodes[size_t(i)].y(), 0.0);
    add("p1_rope_bridge", "P1: rope bridge (2D, SI)", "P1, case 1", scene, BenchMetric::JointErrorAtEnd, true, false, rest);
  }
  add("p2_whip", "P2: 100-link whip", "P2, case 3", pinnedChainScene(100, 1.0 / 60.0, 10.0), BenchMetric::JointErrorOverRun, true);
  for (double load : {100.0, 1000.0}) {
    add("p3_load_" + std::to_string(int(load)), "P3: chain with a " + std::to_string(int(load)) + " kg load",
        "P3, case 4", loadedChainScene(load), BenchMetric::JointErrorOverRun, load == 1000.0, true);
  }
  add("p4_loaded_bridge", "P4: loaded bridge at rest", "P4, case 5", loadedBridgeAtRest(), BenchMetric::JointErrorOverRun,
      true, true);
  add("stretched_chain", "stretched chain", "case 2", builtinScene("stretched_chain"), BenchMetric::JointErrorAtEnd, false);
  add("chain_1000", "1,000-link chain", "case 3", pinnedChainScene(1000, 1.0 / 60.0, 10.0), BenchMetric::JointErrorOverRun, false);
  add("chain_10000", "10,000-link chain", "case 3", pinnedChainScene(10000, 1.0 / 60.0, 10.0), BenchMetric::JointErrorOverRun, false);
  cases.back().shortSweep = true;
  add("ball_and_chain", "ball and chain (670:1)", "case 4", builtinScene("ball_and_chain"), BenchMetric::JointErrorOverRun,
      false, true);
  add("heavy_rope", "heavy rope (1,800:1)", "case 13", builtinScene("heavy_rope"), BenchMetric::JointErrorOverRun, false);
  add("hanging_rope", "hanging rope", "case 14", builtinScene("hanging_rope"), BenchMetric::JointErrorOverRun, false, true);
  add("loaded_bridge", "loaded bridge, released", "case 5", builtinScene("loaded_bridge"), BenchMetric::JointErrorOverRun, false);
  {
    json scene = pinnedChainScene(100, 1.0 / 30.0, 10.0);
    scene["name"] = "100-link chain at dt 1/30";
    add("large_step_chain", "100-link chain at dt = 1/30", "case 6", scene, BenchMetric::JointErrorOverRun, false);
    json ball = builtinScene("ball_and_chain");
    ball["dt"] = 1.0 / 30.0;
    ball["name"] = "ball and chain at dt 1/30";
    add("large_step_ball_and_chain", "ball and chain at dt = 1/30", "case 6", ball, BenchMetric::JointErrorOverRun, false,
        true);
  }
  {
    json scene = builtinScene("pendulum");
    scene["dt"] = 1.0 / 60.0;
    scene["duration"] = 1000.0 * pendulumPeriod(1.0, std::numbers::pi / 2.0);
    scene["name"] = "pendulum over 1,000 periods";
    add("pendulum_energy", "pendulum, 1,000 periods from 90 degrees", "case 7", scene, BenchMetric::EnergyDrift, false);
  }
  add("joint_grid", "joint grid 100 x 100", "case 10", jointGridScene(100, 2.0), BenchMetric::JointErrorOverRun, false);
  cases.back().shortSweep = true;
  add("weld_cantilever", "weld cantilever", "case 16", builtinScene("weld_cantilever"), BenchMetric::JointErrorOverRun, false);
  add("stiff_rod", "stiff rod (AVBD)", "case 16", builtinScene("stiff_rod"), BenchMetric::JointErrorOverRun, false);
  // Boxes of 1 to 32 m stacked at rest, touching: the rest position is the start.
  add("stack_ratio", "stack of rising mass (1 to 1,024 kg)", "contacts", builtinScene("stack_ratio"),
      BenchMetric::EquilibriumAtEnd, false, true);
  add("spring_ratio", "spring ratio (1e3 : 1e6 N/m)", "case 15", builtinScene("spring_ratio"), BenchMetric::EnergyDrift, false);
  add("newtons_cradle", "Newton's cradle", "contacts", builtinScene("newtons_cradle"), BenchMetric::EnergyDrift, false);
  return cases;
}

}  // namespace tether::sandbox
