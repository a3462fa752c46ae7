// Micro-benchmarks of the step (Google Benchmark; not part of the test suite: speed
// targets live here, never in timed unit tests). Run: build/tests/step_bench
//
// A chain of N point masses hanging from a pin, Gauss-Seidel with 8 iterations: the
// cost per step, and per row and iteration (the counter row_iterations).

#include <benchmark/benchmark.h>

#include "tests/support/TestWorlds.h"

namespace {

using namespace tether;

void hangingChainStep(benchmark::State& state) {
  const int links = int(state.range(0));
  const int iterations = 8;
  auto settings = testing::settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, iterations);
  World<2> world = testing::hangingChain<2>(links, 0.5, 1.0, settings);
  for (int i = 0; i < 10; ++i) world.step();
  for (auto _ : state) {
    world.step();
    benchmark::ClobberMemory();
  }
  state.counters["row_iterations"] =
      benchmark::Counter(double(links) * iterations, benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}
BENCHMARK(hangingChainStep)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

// The same with a trace sink attached that only counts: the price of watching.
// hangingChainStep above is the price without a sink, which is the solver's plain loop.
class CountingSink final : public TraceSink {
 public:
  void record(const TracePoint&, const RowIterationRecord& row) override { sum += row.deltaLambda; }
  double sum = 0.0;
};

void hangingChainStepTraced(benchmark::State& state) {
  const int links = int(state.range(0));
  auto settings = testing::settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 8);
  World<2> world = testing::hangingChain<2>(links, 0.5, 1.0, settings);
  CountingSink sink;
  world.setTraceSink(&sink);
  for (int i = 0; i < 10; ++i) world.step();
  for (auto _ : state) {
    world.step();
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(sink.sum);
}
BENCHMARK(hangingChainStepTraced)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

// The direct solver on the same chains: sparse LDL^T of the tridiagonal K, linear in N.
void hangingChainStepDirect(benchmark::State& state) {
  const int links = int(state.range(0));
  auto settings = testing::settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 1);
  settings.solver.type = "direct";
  World<2> world = testing::hangingChain<2>(links, 0.5, 1.0, settings);
  for (int i = 0; i < 10; ++i) world.step();
  for (auto _ : state) {
    world.step();
    benchmark::ClobberMemory();
  }
  state.counters["per_row"] = benchmark::Counter(double(links), benchmark::Counter::kIsIterationInvariantRate |
                                                                     benchmark::Counter::kInvert);
}
BENCHMARK(hangingChainStepDirect)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void hangingChainStep3D(benchmark::State& state) {
  const int links = int(state.range(0));
  auto settings = testing::settingsWith<3>({0.0, -9.81, 0.0}, 1.0 / 60.0, 8);
  World<3> world = testing::hangingChain<3>(links, 0.5, 1.0, settings);
  for (int i = 0; i < 10; ++i) world.step();
  for (auto _ : state) {
    world.step();
    benchmark::ClobberMemory();
  }
}
BENCHMARK(hangingChainStep3D)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
