#include "sandbox/commands/RunCommand.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "physics/world/Measures.h"
#include "sandbox/commands/CommandError.h"
#include "sandbox/output/FrameRecorder.h"
#include "sandbox/output/MetricsWriter.h"
#include "sandbox/output/NumberFormat.h"
#include "sandbox/output/OutputFile.h"
#include "sandbox/commands/Progress.h"
#include "sandbox/commands/SceneCatalog.h"
#include "sandbox/drawing/OffscreenFrames.h"
#include "sandbox/drawing/SceneDrawing.h"
#include "sandbox/drawing/SolverTiles.h"
#include "sandbox/commands/SolverComparison.h"
#include "sandbox/output/StateReader.h"
#include "sandbox/output/StateWriter.h"
#include "sandbox/output/TraceWriter.h"

namespace tether::sandbox {

namespace fs = std::filesystem;

namespace {

// A trace larger than this is refused before the run (estimated) or stopped when it gets
// there (counted): gigabytes by accident help no one.
constexpr double maxTraceBytes = 2e9;
constexpr double bytesPerTraceLine = 200.0;  // about, with numbers in full precision

void checkDistinctOutputs(const RunPlan& plan) {
  std::error_code ec;
  const std::pair<const char*, const std::string*> outputs[] = {
      {"--state-out", &plan.stateOut}, {"--metrics", &plan.metrics}, {"--trace", plan.trace ? &plan.trace->path : nullptr}};
  for (size_t i = 0; i < 3; ++i) {
    for (size_t j = i + 1; j < 3; ++j) {
      if (outputs[i].second && outputs[j].second && !outputs[i].second->empty() && !outputs[j].second->empty() &&
          fs::weakly_canonical(*outputs[i].second, ec) == fs::weakly_canonical(*outputs[j].second, ec)) {
        throw CommandError(std::string(outputs[i].first) + " and " + outputs[j].first + " name the same file '" +
                               *outputs[i].second + "'",
                           exitUsage);
      }
    }
  }
}

// The trace's size, before the run: every traced step, substep, iteration (the relax ones
// too) and row. Contacts come and go, so their rows are counted as they are written.
template <int D>
void checkTraceSize(const World<D>& world, const TraceWriter<D>& writer, const TraceFilter& filter, long steps) {
  if (filter.firstStep > steps) {
    throw CommandError("--trace-steps: the run has " + std::to_string(steps) + " steps, so steps from " +
                           std::to_string(filter.firstStep) + " on would write an empty trace",
                       exitUsage);
  }
  const SolverSettings& s = world.settings().solver;
  const long lastStep = filter.lastStep == -1 ? steps : std::min(steps, filter.lastStep);
  const double iterations = s.iterations + world.solver().relaxIterations(s);
  const double lines = double(lastStep - filter.firstStep + 1) * s.substeps * iterations * double(writer.rowsPerIteration());
  if (lines * bytesPerTraceLine > maxTraceBytes) {
    throw CommandError("--trace: this run would write " + formatNumber(std::round(lines)) + " lines (about " +
                           formatNumber(std::round(lines * bytesPerTraceLine * 1e-7) / 100.0) +
                           " GB, more than the 2 GB a trace may take); narrow it with --trace-steps A:B or "
                           "--trace-constraints NAMES",
                       exitUsage);
  }
}

// How many steps: as asked; resumed without a duration, the rest of the scene's run.
template <int D>
long stepsAfter(const World<D>& world, const SceneInfo& info, const RunPlan& plan) {
  if (plan.resume.empty() || plan.simulation.steps || plan.simulation.time) {
    return stepsToRun(plan.simulation, info, world.settings().dt);
  }
  SimulationOptions whole = plan.simulation;
  return std::max(0L, stepsToRun(whole, info, world.settings().dt) - world.stepCount());
}

template <int D>
int runWorld(World<D>& world, const SceneInfo& info, const RunPlan& plan) {
  if (!plan.resume.empty()) resumeFromState(plan.resume, info, world);
  const long steps = stepsAfter(world, info, plan);
  if (!plan.allowLongRun) checkRunWork(world, steps, "--allow-long-run");

  // Every output is opened now (an unwritable path fails before the run) and named only
  // at the end, all together, when the whole run has succeeded.
  std::unique_ptr<OutputFile> state, metrics, trace;
  if (!plan.stateOut.empty()) state = std::make_unique<OutputFile>(plan.stateOut, "state");
  if (!plan.metrics.empty()) metrics = std::make_unique<OutputFile>(plan.metrics, "metrics");
  std::unique_ptr<TraceWriter<D>> traceWriter;
  if (plan.trace) {
    trace = std::make_unique<OutputFile>(plan.trace->path, "trace");
    traceWriter = std::make_unique<TraceWriter<D>>(trace->stream(), world, plan.trace->filter);
    checkTraceSize(world, *traceWriter, plan.trace->filter, steps);
    world.setTraceSink(traceWriter.get());
  }

  std::unique_ptr<FrameRecorder> recorder;
  std::unique_ptr<OffscreenFrames> frames;
  FrameSettings look = plan.look;
  FrameView view;
  if (!plan.frames.folder.empty() || !plan.frames.video.empty()) {
    look.draw.sceneName = info.name;
    look.draw.highlightConstraint = highlightedConstraint(look, world);
    frames = std::make_unique<OffscreenFrames>(look);
    recorder = std::make_unique<FrameRecorder>(plan.frames, look, steps, world.settings().dt);
    // One camera and one colour scale for every frame of the run.
    const RunPicture picture =
        pictureOfRun(plan.scene, plan.simulation, steps, plan.frames.every, world, info, look.draw, look.width, look.height);
    look.draw = picture.draw;
    view = picture.view;
  }
  auto recordFrame = [&] {
    if (recorder && recorder->wantsFrame(world.stepCount())) {
      recorder->record(frames->render(buildDrawList(world, look.draw), view));
    }
  };

  if (metrics) {
    writeMetricsHeader(metrics->stream());
    writeMetricsLine(metrics->stream(), world);
  }
  recordFrame();
  Progress progress("run", steps, 2.0);
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) {
    stepChecked(world);
    if (metrics) writeMetricsLine(metrics->stream(), world);
    recordFrame();
    if (trace && double(trace->bytesWritten()) > maxTraceBytes) {
      throw CommandError("--trace: the trace passed 2 GB at step " + std::to_string(i + 1) +
                         " (contacts add rows as they come); narrow it with --trace-steps A:B or --trace-constraints "
                         "NAMES; no output written");
    }
    if ((i & 255) == 255) progress.show(i + 1);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  world.setTraceSink(nullptr);

  if (recorder) recorder->finish();
  if (state) writeState(state->stream(), info, world);
  for (OutputFile* file : {state.get(), metrics.get(), trace.get()}) {
    if (file) file->prepare();
  }
  for (OutputFile* file : {state.get(), metrics.get(), trace.get()}) {
    if (file) file->commit();
  }
  if (recorder) recorder->commit();

  const ConstraintErrorSummary errors = constraintErrors(world);
  const auto& s = world.settings();
  std::cout << info.name << ": " << steps << " steps of " << formatNumber(s.dt) << " s (t = "
            << formatNumber(world.time()) << " s), " << s.solver.type << " x" << s.solver.iterations
            << " iterations, " << s.solver.substeps << " substep(s), beta " << formatNumber(s.solver.beta)
            << ", warm start " << (s.solver.warmStart ? "on" : "off")
            << stabilisationSuffix(world.solver().stabilisation(s.solver)) << "\n  max |C| " << formatNumber(errors.max)
            << ", rms |C| " << formatNumber(errors.rms) << ", energy "
            << formatNumber(kineticEnergy(world) + potentialEnergy(world)) << " J, "
            << formatNumber(seconds * 1e6 / double(std::max(steps, 1L))) << " us per step"
            << (recorder ? " (with frames)" : "") << "\n";
  if (state) std::cout << "  state written to " << state->path() << '\n';
  if (metrics) std::cout << "  metrics written to " << metrics->path() << '\n';
  if (trace) std::cout << "  trace of " << traceWriter->lines() << " lines written to " << trace->path() << '\n';
  return exitOk;
}

// --compare with --frames/--video: the scene under each solver, stepped together, in
// tiles of every frame.
int runTiles(const RunPlan& plan) {
  SolverTiles tiles(plan.scene, plan.simulation, plan.compare, plan.look);
  const long steps = stepsToRun(plan.simulation, tiles.info(), tiles.dt());
  if (!plan.allowLongRun) tiles.checkWork(steps, "--allow-long-run");
  FrameRecorder recorder(plan.frames, plan.look, steps, tiles.dt());
  tiles.frameRuns(steps, plan.frames.every);
  recorder.record(tiles.render());
  Progress progress("run", steps, 2.0);
  for (long i = 0; i < steps; ++i) {
    tiles.step();
    if (recorder.wantsFrame(tiles.stepCount())) recorder.record(tiles.render());
    if ((i & 255) == 255) progress.show(i + 1);
  }
  recorder.finish();
  recorder.commit();
  std::string solvers;
  for (const std::string& solver : plan.compare) solvers += (solvers.empty() ? "" : ", ") + solver;
  std::cout << tiles.info().name << ": " << steps << " steps of " << formatNumber(tiles.dt()) << " s under " << solvers
            << ", side by side\n";
  return exitOk;
}

}  // namespace

int runCommand(const RunPlan& plan) {
  checkDistinctOutputs(plan);
  if (!plan.compare.empty() && (!plan.frames.folder.empty() || !plan.frames.video.empty())) return runTiles(plan);
  if (!plan.compare.empty()) {
    const Scene scene = loadSceneWithOptions(plan.scene, plan.simulation);
    std::cout << comparisonTable(scene.info.name, compareSolvers(plan.scene, plan.simulation, plan.compare));
    return exitOk;
  }
  Scene scene = loadSceneWithOptions(plan.scene, plan.simulation);
  return std::visit([&](auto& world) { return runWorld(world, scene.info, plan); }, scene.world);
}

}  // namespace tether::sandbox
