#pragma once
// The settings a scene file (or the command line) gives the solver. Each solver reads
// the ones that concern it; the rest are ignored.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace tether {

// How position error is fed back: Baumgarte (beta, slop), none, or position (no bias;
// nonlinear Gauss-Seidel position iterations after the positions move).
// Auto is each solver's own choice (Solver::automaticStabilisation): Baumgarte, and
// split impulse for Jacobi.
enum class Stabilisation { Auto, Baumgarte, None, Position, Split };
// The sweep order of Gauss-Seidel's rows and soft step's blocks (SweepOrder.h): as the
// scene lists them, the other way round, a new shuffle every substep, or colour by
// colour of a graph colouring (RowColouring.h).
enum class RowOrder { Forward, Reverse, Shuffled, Colour };

// Each choice's name in scene files, on the command line and in Python.
inline constexpr std::array<std::pair<Stabilisation, const char*>, 5> stabilisationNames{
    {{Stabilisation::Auto, "auto"}, {Stabilisation::Baumgarte, "baumgarte"}, {Stabilisation::None, "none"}, {Stabilisation::Position, "position"},
     {Stabilisation::Split, "split"}}};
inline constexpr std::array<std::pair<RowOrder, const char*>, 4> rowOrderNames{
    {{RowOrder::Forward, "forward"}, {RowOrder::Reverse, "reverse"}, {RowOrder::Shuffled, "shuffled"}, {RowOrder::Colour, "colour"}}};

template <class Enum, size_t N>
const char* nameOf(Enum value, const std::array<std::pair<Enum, const char*>, N>& names) {
  for (const auto& [choice, name] : names) {
    if (choice == value) return name;
  }
  return "?";
}
template <class Enum, size_t N>
std::optional<Enum> choiceNamed(std::string_view text, const std::array<std::pair<Enum, const char*>, N>& names) {
  for (const auto& [choice, name] : names) {
    if (text == name) return choice;
  }
  return std::nullopt;
}
// "a", "b" or "c" (or without the quotes): the names for a message.
template <class Enum, size_t N>
std::string listOfNames(const std::array<std::pair<Enum, const char*>, N>& names, bool quoted = true) {
  const std::string quote = quoted ? "\"" : "";
  std::string text;
  for (size_t i = 0; i < N; ++i) text += std::string(i == 0 ? "" : i + 1 == N ? " or " : ", ") + quote + names[i].second + quote;
  return text;
}
inline const char* nameOf(Stabilisation s) { return nameOf(s, stabilisationNames); }
inline const char* nameOf(RowOrder o) { return nameOf(o, rowOrderNames); }
// What a one-line summary of the settings adds for a stabilisation that is not
// Baumgarte (", split stabilisation"), given the one the solver uses
// (Solver::stabilisation: "auto" resolved); nothing for Baumgarte.
inline std::string stabilisationSuffix(Stabilisation used) {
  return used == Stabilisation::Baumgarte ? std::string() : std::string(", ") + nameOf(used) + " stabilisation";
}

// The most a scene file or the command line may ask for: beyond them a step takes longer
// than anyone waits for, and a typo (1e9 iterations) would hang the program.
constexpr int maxIterations = 10'000;
constexpr int maxSubsteps = 10'000;
constexpr int maxPositionIterations = 1'000;

struct SolverSettings {
  std::string type = "gauss-seidel";
  int iterations = 10;    // solver iterations per substep
  int substeps = 1;       // the step dt is split into this many substeps h = dt / substeps
  double beta = 0.1;      // Baumgarte factor: the fraction of C removed per substep
  double slop = 0.0;      // |C| (metres or radians) tolerated before the bias acts
  bool warmStart = true;  // start each substep from the previous substep's lambda
  Stabilisation stabilisation = Stabilisation::Auto;  // auto: Baumgarte (Jacobi: split)
  int positionIterations = 3;     // with position stabilisation
  // direct: after the positions move, Newton steps that project them onto C(x) = 0 (at
  // most DirectSolver::maxNewtonSteps of them; off to watch the velocity solve drift)
  bool projectPositions = true;
  bool accumulate = true;         // clamp the accumulated lambda (off: clamp each increment);
                                  // every iterative solver but the tutorial's (RowUpdate.h)
  RowOrder order = RowOrder::Forward;  // gauss-seidel, soft-step
  unsigned seed = 1;              // gauss-seidel, soft-step: the shuffled order
  double relaxation = 0.5;        // jacobi: omega, the fraction of each row's update applied
  double hertz = 60.0;            // soft-step: stiffness of the soft constraint
  double dampingRatio = 2.0;      // soft-step: its damping ratio zeta (Box2D v3's joint default)
  double compliance = 0.0;        // xpbd: alpha, metres per newton (0: rigid)
  // avbd (AvbdSolver.h): the fraction of the error a substep starts with that it keeps,
  // the penalty ramp (N/m per metre of error), the warm start's decay
  double avbdAlpha = 0.8;
  double avbdBeta = 1e6;
  double avbdGamma = 0.99;
};

}  // namespace tether
