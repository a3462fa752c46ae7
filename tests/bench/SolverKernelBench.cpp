// Micro-benchmarks of the solver's hot loops, per row (Google Benchmark; not part of the
// test suite). Run: build/tests/solver_kernel_bench
//
// The rows of a hanging chain of N point masses on rods (one row per rod), built once
// from the chain at rest under gravity; then, each timed alone:
//   BuildRows        every constraint writes its rows (J, M^-1 J^T, C, K)
//   GaussSeidelSweep one Gauss-Seidel iteration over all rows, in the chain's order
//                    (each row reads the velocity the row before it just wrote: bound by
//                    the latency of that chain of dependences)
//   GaussSeidelSweepColour  the same in the colour order (RowColouring.h): the rows of a
//                    colour share no body, so the processor overlaps them
//   JacobiSweep      one Jacobi iteration
//   DirectSolve      the exact solve: assemble K = J M^-1 J^T, factor (sparse LDL^T), solve
// The counter per_row is the time per row (per row and sweep for the sweeps).

#include <benchmark/benchmark.h>

#include <vector>

#include "physics/solvers/ExactRowSolve.h"
#include "physics/solvers/GaussSeidelSolver.h"
#include "physics/solvers/JacobiSolver.h"
#include "tests/support/TestWorlds.h"

namespace {

using namespace tether;

struct ChainRows {
  World<2> world;
  std::vector<Body<2>> bodies;
  std::vector<Row<2>> rows;
};

ChainRows chainRows(int links) {
  auto settings = testing::settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 8);
  ChainRows chain{testing::hangingChain<2>(links, 0.5, 1.0, settings), {}, {}};
  chain.world.step();  // lambda and velocities as a step leaves them
  chain.bodies.assign(chain.world.bodies().begin(), chain.world.bodies().end());
  chain.rows.resize(size_t(links));
  for (size_t c = 0; c < chain.world.constraints().size(); ++c) {
    chain.world.constraints()[c]->buildRows(chain.bodies, chain.rows.data() + c);
  }
  return chain;
}

void perRow(benchmark::State& state, double rows) {
  state.counters["per_row"] =
      benchmark::Counter(rows, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BuildRows(benchmark::State& state) {
  ChainRows chain = chainRows(int(state.range(0)));
  const auto constraints = chain.world.constraints();
  for (auto _ : state) {
    for (size_t c = 0; c < constraints.size(); ++c) constraints[c]->buildRows(chain.bodies, chain.rows.data() + c);
    benchmark::ClobberMemory();
  }
  perRow(state, double(chain.rows.size()));
}
BENCHMARK(BuildRows)->Arg(100)->Arg(1000)->Arg(10000);

template <class SolverType>
void sweep(benchmark::State& state, const char* order = "forward") {
  ChainRows chain = chainRows(int(state.range(0)));
  SolverSettings settings;
  settings.order = choiceNamed(std::string_view(order), rowOrderNames).value();
  SolverType solver;
  SolverContext<2> context{chain.rows, chain.bodies, settings, 1.0 / 60.0};
  solver.prepare(context);
  for (auto _ : state) {
    solver.iterate(context);
    benchmark::ClobberMemory();
  }
  perRow(state, double(chain.rows.size()));
}

void GaussSeidelSweep(benchmark::State& state) { sweep<GaussSeidelSolver<2>>(state); }
BENCHMARK(GaussSeidelSweep)->Arg(100)->Arg(1000)->Arg(10000);

void GaussSeidelSweepColour(benchmark::State& state) { sweep<GaussSeidelSolver<2>>(state, "colour"); }
BENCHMARK(GaussSeidelSweepColour)->Arg(100)->Arg(1000)->Arg(10000);

void JacobiSweep(benchmark::State& state) { sweep<JacobiSolver<2>>(state); }
BENCHMARK(JacobiSweep)->Arg(100)->Arg(1000)->Arg(10000);

void DirectSolve(benchmark::State& state) {
  ChainRows chain = chainRows(int(state.range(0)));
  ExactRowSolve<2> exact;
  std::vector<double> lambda;
  for (auto _ : state) {
    benchmark::DoNotOptimize(exact.solve(chain.rows, chain.bodies, lambda));
    benchmark::ClobberMemory();
  }
  perRow(state, double(chain.rows.size()));
}
BENCHMARK(DirectSolve)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
