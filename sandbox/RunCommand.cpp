#include "sandbox/RunCommand.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "physics/world/Measures.h"
#include "sandbox/CommandError.h"
#include "sandbox/FrameRecorder.h"
#include "sandbox/MetricsWriter.h"
#include "sandbox/NumberFormat.h"
#include "sandbox/OutputFile.h"
#include "sandbox/SceneDrawing.h"
#include "sandbox/StateWriter.h"
#include "sandbox/SolverComparison.h"
#include "sandbox/TraceWriter.h"
#include "physics/solvers/SolverFactory.h"

namespace tether::sandbox {

namespace fs = std::filesystem;

namespace {

// Options that cannot work together or are not built yet, before anything is loaded.
void checkOptions(const RunOptions& options) {
  if (options.trace.empty() && (!options.traceSteps.empty() || !options.traceConstraints.empty())) {
    throw CommandError("--trace-steps and --trace-constraints need --trace FILE.csv");
  }
  if (options.every < 1) throw CommandError("--every: expected a whole number >= 1, got " + std::to_string(options.every));
  std::error_code ec;
  const std::pair<const char*, const std::string*> outputs[] = {
      {"--state-out", &options.stateOut}, {"--metrics", &options.metrics}, {"--trace", &options.trace}};
  for (size_t i = 0; i < 3; ++i) {
    for (size_t j = i + 1; j < 3; ++j) {
      if (!outputs[i].second->empty() && !outputs[j].second->empty() &&
          fs::weakly_canonical(*outputs[i].second, ec) == fs::weakly_canonical(*outputs[j].second, ec)) {
        throw CommandError(std::string(outputs[i].first) + " and " + outputs[j].first + " name the same file '" +
                           *outputs[i].second + "'");
      }
    }
  }
}

template <int D>
int runWorld(World<D>& world, const SceneInfo& info, const RunOptions& options) {
  const long steps = stepsToRun(options.simulation, info, world.settings().dt);

  std::unique_ptr<OutputFile> state, metrics, trace;
  if (!options.stateOut.empty()) state = std::make_unique<OutputFile>(options.stateOut, "state");
  if (!options.metrics.empty()) metrics = std::make_unique<OutputFile>(options.metrics, "metrics");
  std::unique_ptr<TraceWriter<D>> traceWriter;
  if (!options.trace.empty()) {
    TraceFilter filter = options.traceSteps.empty() ? TraceFilter{} : parseTraceSteps(options.traceSteps);
    if (!options.traceConstraints.empty()) filter.constraints = parseNameList(options.traceConstraints);
    trace = std::make_unique<OutputFile>(options.trace, "trace");
    traceWriter = std::make_unique<TraceWriter<D>>(trace->stream(), world, filter);
    // A guard against gigabytes by accident: about 100 bytes a line.
    const auto& s = world.settings();
    const long tracedSteps = (filter.lastStep == -1 ? steps : std::min(steps, filter.lastStep)) - filter.firstStep + 1;
    const double lines = double(std::max(tracedSteps, 0L)) * s.solver.substeps * s.solver.iterations *
                         double(traceWriter->rowsPerIteration());
    if (lines > 2e7) {
      throw CommandError("--trace: this run would write " + formatNumber(std::round(lines)) +
                         " lines (about " + formatNumber(std::round(lines * 1e-7) / 100.0) +
                         " GB); narrow it with --trace-steps A:B or --trace-constraints NAMES");
    }
    world.setTraceSink(traceWriter.get());
  }

  std::unique_ptr<FrameRecorder> recorder;
  FrameSettings frameLook;
  FrameView view;
  if (!options.frames.empty() || !options.video.empty()) {
    // A GIF at 1280x720 is large; it defaults to half that.
    const bool gifOnly = options.frames.empty() && videoFormat(options.video) == "gif";
    frameLook = frameSettings(options.frame, info.name, gifOnly ? 640 : 1280, gifOnly ? 360 : 720);
    if (frameLook.solverPanel) {
      throw CommandError("--overlay solver: frames of a run show the text overlay only; the solver panel is in "
                         "`sandbox snapshot SCENE --step N --iteration K --overlay solver` and `sandbox view`");
    }
    frameLook.draw.highlightConstraint = highlightedConstraint(options.frame, world);
    recorder = std::make_unique<FrameRecorder>(FrameOutputs{options.frames, options.video, options.every},
                                               frameLook, steps, world.settings().dt);
    view = frameView(info.camera, boundsOverRun(options.scene, options.simulation, steps, options.every, frameLook.draw), D,
                     frameLook.width, frameLook.height);
  }
  auto recordFrame = [&] {
    if (recorder && recorder->wantsFrame(world.stepCount())) recorder->record(buildDrawList(world, frameLook.draw), view);
  };

  if (metrics) {
    writeMetricsHeader(metrics->stream());
    writeMetricsLine(metrics->stream(), world);
  }
  recordFrame();
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) {
    stepChecked(world);
    if (metrics) writeMetricsLine(metrics->stream(), world);
    recordFrame();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (state) {
    writeState(state->stream(), info, world);
    state->commit();
  }
  if (metrics) metrics->commit();
  if (trace) {
    world.setTraceSink(nullptr);
    trace->commit();
  }

  const ConstraintErrorSummary errors = constraintErrors(world);
  const auto& s = world.settings();
  std::cout << info.name << ": " << steps << " steps of " << formatNumber(s.dt) << " s (t = "
            << formatNumber(world.time()) << " s), " << s.solver.type << " x"
            << s.solver.iterations << " iterations, " << s.solver.substeps << " substep(s), beta "
            << formatNumber(s.solver.beta) << ", warm start " << (s.solver.warmStart ? "on" : "off")
            << "\n  max |C| " << formatNumber(errors.max) << ", rms |C| " << formatNumber(errors.rms)
            << ", energy " << formatNumber(kineticEnergy(world) + potentialEnergy(world)) << " J, "
            << formatNumber(seconds * 1e6 / double(std::max(steps, 1L))) << " us per step"
            << (recorder ? " (with frames)" : "") << "\n";
  if (state) std::cout << "  state written to " << state->path() << '\n';
  if (metrics) std::cout << "  metrics written to " << metrics->path() << '\n';
  if (trace) std::cout << "  trace of " << traceWriter->lines() << " lines written to " << trace->path() << '\n';
  if (recorder) recorder->finish();
  return exitOk;
}

}  // namespace

void addRunCommand(CLI::App& app, RunOptions& run) {
  CLI::App* command = app.add_subcommand("run", "Simulate a scene headless");
  command->add_option("scene", run.scene, "Scene file or built-in scene name")->required();
  addSimulationOptions(*command, run.simulation, true);
  command->add_option("--state-out", run.stateOut, "Write the final state (JSON)");
  command->add_option("--metrics", run.metrics, "Write per-step metrics (CSV)");
  command->add_option("--trace", run.trace, "Write the solver trace: a CSV line per row per iteration");
  command->add_option("--trace-steps", run.traceSteps, "With --trace: only steps A:B (from 1)");
  command->add_option("--trace-constraints", run.traceConstraints, "With --trace: only these constraints (a,b,c)");
  command->add_option("--frames", run.frames, "Write PNG frames into this folder");
  command->add_option("--every", run.every, "With --frames/--video: a frame every N steps (default 1)");
  command->add_option("--video", run.video, "Write a video, .mp4 or .gif (needs ffmpeg)");
  addFrameOptions(*command, run.frame);
  command->add_option("--compare", run.compare, "Run under each of these solvers (a,b,c or all) and print a table");
}

int runCommand(const RunOptions& options) {
  checkOptions(options);
  if (!options.compare.empty()) {
    if (!options.stateOut.empty() || !options.metrics.empty() || !options.trace.empty() || !options.frames.empty() ||
        !options.video.empty()) {
      throw CommandError("--compare prints a table only: run one solver at a time for --state-out, --metrics, "
                         "--trace, --frames or --video");
    }
    const std::vector<std::string> solvers =
        options.compare == "all" ? availableSolvers() : parseNameList(options.compare, "--compare");
    const Scene scene = loadSceneWithOptions(options.scene, options.simulation);
    std::cout << comparisonTable(scene.info.name, compareSolvers(options.scene, options.simulation, solvers));
    return exitOk;
  }
  Scene scene = loadSceneWithOptions(options.scene, options.simulation);
  return std::visit([&](auto& world) { return runWorld(world, scene.info, options); }, scene.world);
}

}  // namespace tether::sandbox
