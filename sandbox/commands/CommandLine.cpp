#include "sandbox/commands/CommandLine.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>

#include "physics/solvers/SolverFactory.h"
#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/Spelling.h"
#include "sandbox/output/VideoEncoder.h"

namespace tether::sandbox {

namespace {

// --- the raw options, as CLI11 fills them ---------------------------------------------------

struct RawSimulation {
  SimulationOptions values;
  std::optional<std::string> warmStart, accumulate, projectPositions;  // on | off
};

void addSimulation(CLI::App& command, RawSimulation& o, bool withDuration) {
  SimulationOptions& v = o.values;
  if (withDuration) {
    auto* steps = command.add_option("--steps", v.steps, "Number of steps");
    command.add_option("--time", v.time, "Simulated seconds")->excludes(steps);
  }
  command.add_option("--dt", v.dt, "Time step, seconds");
  command.add_option("--solver", v.solver, "gauss-seidel, jacobi, soft-step, xpbd, position-projection, direct, tutorial");
  command.add_option("--iterations", v.iterations, "Solver iterations per substep (1 to 10000)");
  command.add_option("--substeps", v.substeps, "Substeps per step (1 to 10000)");
  command.add_option("--beta", v.beta, "Baumgarte factor, 0 to 1");
  command.add_option("--warm-start", o.warmStart, "on or off")->check(CLI::IsMember({"on", "off"}));
  command.add_option("--stabilisation,--stabilization", v.stabilisation, "auto (Baumgarte; Jacobi: split), baumgarte, none, position or split")
      ->check(CLI::IsMember({"auto", "baumgarte", "none", "position", "split"}));
  command.add_option("--position-iterations", v.positionIterations, "Position iterations (0 to 1000)");
  command.add_option("--accumulate", o.accumulate, "Clamp the accumulated impulse: on or off")
      ->check(CLI::IsMember({"on", "off"}));
  command.add_option("--project-positions", o.projectPositions,
                     "Direct solver: Newton steps onto C(x) = 0 after the positions move: on or off")
      ->check(CLI::IsMember({"on", "off"}));
  command.add_option("--order", v.order, "Gauss-Seidel's and soft step's sweep order: forward, reverse, shuffled or colour")
      ->check(CLI::IsMember({"forward", "reverse", "shuffled", "colour"}));
  command.add_option("--seed", v.seed, "Seed of the shuffled order");
  command.add_option("--relaxation", v.relaxation, "Jacobi relaxation omega, 0 to 2");
  command.add_option("--hertz", v.hertz, "Soft step: stiffness in hertz");
  command.add_option("--damping-ratio", v.dampingRatio, "Soft step: damping ratio");
  command.add_option("--compliance", v.compliance, "XPBD compliance, metres per newton");
  command.add_option("--avbd-alpha", v.avbdAlpha, "AVBD: fraction of the substep's starting error kept, 0 to 1");
  command.add_option("--avbd-beta", v.avbdBeta, "AVBD: penalty ramp, N/m per metre of error");
  command.add_option("--avbd-gamma", v.avbdGamma, "AVBD: warm start decay of lambda and penalty, 0 to 1");
}

SimulationOptions checkedSimulation(const RawSimulation& o) {
  SimulationOptions v = o.values;
  if (o.warmStart) v.warmStart = *o.warmStart == "on";
  if (o.accumulate) v.accumulate = *o.accumulate == "on";
  if (o.projectPositions) v.projectPositions = *o.projectPositions == "on";
  checkSimulationOptions(v);
  return v;
}

// The options of how frames look; returns them so a command can ask which were given.
std::vector<CLI::Option*> addLook(CLI::App& command, FrameLook& o) {
  return {command.add_option("--size", o.size, "Frame size WxH (default 1280x720; a GIF alone 640x360)"),
          command
              .add_option("--overlay", o.overlay,
                          "Overlay scene name, time, solver settings and max |C|; `--overlay solver` adds the solver "
                          "panel (snapshot)")
              ->expected(0, 1)
              ->type_name("[solver]"),
          command.add_option("--highlight", o.highlight, "Highlight this constraint and draw its force"),
          command.add_option("--colour-by,--color-by", o.colourBy, "Colour constraints by: type, error or lambda"),
          command.add_option("--labels", o.labels, "Draw names and values: none, bodies, constraints or all")};
}

// A file name an option was given: not empty.
void requireName(const std::string& value, CLI::Option* option) {
  if (option->count() > 0 && value.empty()) usage(option->get_name() + ": expected a file name, got ''");
}

bool endsWithPng(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return extension == ".png";
}

// An argument CLI11 left over: an unknown option (with the closest known one) or a word
// nobody asked for.
void rejectExtras(const CLI::App& command) {
  const std::vector<std::string> extras = command.remaining();
  if (extras.empty()) return;
  const std::string& first = extras.front();
  const std::string where = "`sandbox " + command.get_name() + "`";
  if (first.size() > 1 && first[0] == '-') {
    std::vector<std::string> known;
    for (const CLI::Option* option : command.get_options()) {
      for (const std::string& name : option->get_lnames()) known.push_back("--" + name);
    }
    const std::string word = first.substr(0, first.find('='));
    usage("unknown option " + word + " for " + where + didYouMean(word, known) + " (see `sandbox " +
          command.get_name() + " --help`)");
  }
  usage("unexpected argument '" + first + "' for " + where + " (options start with --; see `sandbox " +
        command.get_name() + " --help`)");
}

// --compare a,b,c or all: solver names, each checked.
std::vector<std::string> checkedSolverList(const std::string& text) {
  std::vector<std::string> solvers = text == "all" ? availableSolvers() : parseNameList(text, "--compare");
  for (const std::string& solver : solvers) {
    SimulationOptions check;
    check.solver = solver;
    checkSimulationOptions(check);
  }
  return solvers;
}

// Tiles side by side: two to four of them.
void checkTileCount(const std::vector<std::string>& solvers) {
  if (solvers.size() < 2 || solvers.size() > 4) {
    usage("--compare: tiles show two to four solvers side by side, got " + std::to_string(solvers.size()) +
          " (`run --compare` without --frames or --video prints a table of any number)");
  }
}

}  // namespace

std::string commandLineText(int argc, const char* const* argv) {
  std::string text = "sandbox";
  for (int i = 1; i < argc; ++i) text += std::string(" ") + argv[i];
  return text;
}

CommandPlan parseCommandLine(int argc, const char* const* argv) {
  CLI::App app{"Tether: a sandbox for watching constraint solvers work", "sandbox"};
  app.require_subcommand(0, 1);
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("sandbox: ") + e.what() + " (see `sandbox --help`)\n";
  });
  CLI::App* list = app.add_subcommand("list", "List the built-in scenes");

  // run
  RunPlan run;
  RawSimulation runSimulation;
  FrameLook runLook;
  std::string traceSteps, traceConstraints, compare;
  CLI::App* runCommand = app.add_subcommand("run", "Simulate a scene headless");
  runCommand->add_option("scene", run.scene, "Scene file or built-in scene name")->required();
  addSimulation(*runCommand, runSimulation, true);
  auto* stateOut = runCommand->add_option("--state-out", run.stateOut, "Write the final state (JSON)");
  auto* metrics = runCommand->add_option("--metrics", run.metrics, "Write per-step metrics (CSV)");
  std::string trace;
  auto* traceOption = runCommand->add_option("--trace", trace, "Write the solver trace: a CSV line per row per iteration");
  auto* traceStepsOption = runCommand->add_option("--trace-steps", traceSteps, "With --trace: only steps A:B (from 1)");
  auto* traceConstraintsOption =
      runCommand->add_option("--trace-constraints", traceConstraints, "With --trace: only these constraints (a,b,c)");
  auto* frames = runCommand->add_option("--frames", run.frames.folder, "Write PNG frames into this folder");
  auto* every = runCommand->add_option("--every", run.frames.every, "With --frames/--video: a frame every N steps (default 1)");
  auto* video = runCommand->add_option("--video", run.frames.video, "Write a video, .mp4 or .gif (needs ffmpeg)");
  const std::vector<CLI::Option*> runLookOptions = addLook(*runCommand, runLook);
  auto* compareOption = runCommand->add_option(
      "--compare", compare,
      "Run under each of these solvers (a,b,c or all) and print a table; with --frames or --video, 2 to 4 of them "
      "side by side in tiled frames");
  auto* resume = runCommand->add_option("--resume", run.resume, "Continue from this state file (written by --state-out)");
  runCommand->add_flag("--allow-long-run", run.allowLongRun, "Run even when the run would take many minutes");

  // snapshot
  SnapshotPlan snapshot;
  RawSimulation snapshotSimulation;
  FrameLook snapshotLook;
  CLI::App* snapshotCommand = app.add_subcommand("snapshot", "Render one frame of a scene to PNG (off-screen)");
  snapshotCommand->add_option("scene", snapshot.scene, "Scene file or built-in scene name")->required();
  auto* out = snapshotCommand->add_option("--out", snapshot.out, "PNG file to write")->required();
  auto* time = snapshotCommand->add_option("--time", snapshot.time, "Simulate this many seconds first (default 0)");
  auto* step = snapshotCommand->add_option("--step", snapshot.step, "Simulate this many steps first")->excludes(time);
  snapshotCommand->add_option("--iteration", snapshot.iteration, "With --step N: stop inside step N after this solver iteration")
      ->needs(step);
  addSimulation(*snapshotCommand, snapshotSimulation, false);
  addLook(*snapshotCommand, snapshotLook);
  std::string snapshotCompare;
  auto* snapshotCompareOption = snapshotCommand->add_option(
      "--compare", snapshotCompare, "The scene under 2 to 4 solvers (a,b,c) side by side, in tiles stepped together");
  snapshotCommand->add_flag("--allow-long-run", snapshot.allowLongRun, "Simulate even when it would take many minutes");

  // view
  ViewPlan view;
  RawSimulation viewSimulation;
  FrameLook viewLook;
  CLI::App* viewCommand = app.add_subcommand("view", "Open a scene in a window with the control panel");
  viewCommand->add_option("scene", view.scene, "Scene file or built-in scene name")->required();
  auto* screenshot = viewCommand->add_option("--screenshot", view.screenshot, "With --exit-after: capture the window to this PNG");
  viewCommand->add_option("--exit-after", view.exitAfter, "Close after this many frames");
  viewCommand->add_flag("--paused", view.paused, "Start paused");
  viewCommand->add_flag("--hide-ui", view.hideUi, "No panels: only the scene, as `snapshot` draws it");
  std::string viewCompare;
  auto* viewCompareOption =
      viewCommand->add_option("--compare", viewCompare, "The scene under 2 to 4 solvers (a,b,c), in tiles stepped together");
  viewCommand->add_option("--ui-scale", view.uiScale, "The panels' size, 0.5 to 4 (projectors; default 1)");
  auto* input = viewCommand->add_option("--input", view.input, "Replay key and mouse events from this file (JSON)");
  auto* recordTo = viewCommand->add_option("--record-to", view.recordTo, "Where V records the window: F.mp4, F.gif or a folder");
  addSimulation(*viewCommand, viewSimulation, false);
  addLook(*viewCommand, viewLook);

  // bench
  BenchOptions bench;
  CLI::App* benchCommand = app.add_subcommand("bench", "Speed against error: every solver and peer over a sweep of effort");
  benchCommand->add_flag("--quick", bench.quick, "The peer scenes P1 to P4 and a short sweep (under two minutes)");
  auto* benchOut =
      benchCommand->add_option("--out", bench.out, "Folder for bench.csv, scaling.csv, summary.md and plots/ (default bench_results)");
  benchCommand->add_option("--scenes", bench.scenes, "Only these bench scenes (a,b,c; see --list)");
  benchCommand->add_option("--solvers", bench.solvers, "Only these solvers and peers (a,b,c; see --list)");
  benchCommand->add_option("--repeats", bench.repeats, "Timed runs per configuration, at most (median; default 3)");
  benchCommand->add_option("--scaling", bench.scaling, "Time chains of 100 to 100,000 links too: on or off")
      ->check(CLI::IsMember({"on", "off"}));
  benchCommand->add_flag("--list", bench.list, "List the bench scenes, solvers and peers, and stop");

  // Extras are collected (not refused by CLI11) so that an unknown option gets "did you
  // mean" and the usage status; set after the subcommands, which do not inherit it.
  for (CLI::App* command : {list, runCommand, snapshotCommand, viewCommand, benchCommand}) command->allow_extras();
  app.allow_extras();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return Finished{app.exit(e)};
  } catch (const CLI::CallForAllHelp& e) {
    return Finished{app.exit(e)};
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return Finished{exitUsage};
  }

  if (app.get_subcommands().empty()) {
    const auto extras = app.remaining();
    if (extras.empty()) {
      std::cerr << app.help();
      return Finished{exitUsage};
    }
    usage("unknown command '" + extras.front() + "' (commands: list, run, view, snapshot, bench" +
          didYouMean(extras.front(), {"list", "run", "view", "snapshot", "bench"}) + "; see `sandbox --help`)");
  }
  CLI::App* chosen = app.get_subcommands().front();
  rejectExtras(*chosen);
  // Words after `--` that the command had no place for come back to the top level.
  for (const std::string& extra : app.remaining()) {
    if (extra != "--") usage("unexpected argument '" + extra + "' for `sandbox " + chosen->get_name() + "`");
  }

  if (chosen == list) return ListPlan{};

  if (chosen == runCommand) {
    run.simulation = checkedSimulation(runSimulation);
    using Named = std::pair<CLI::Option*, const std::string*>;
    for (const auto& [option, value] : {Named{stateOut, &run.stateOut}, Named{metrics, &run.metrics},
                                        Named{traceOption, &trace}, Named{frames, &run.frames.folder},
                                        Named{video, &run.frames.video}, Named{resume, &run.resume}}) {
      requireName(*value, option);
    }
    if (traceOption->count() == 0 && (traceStepsOption->count() > 0 || traceConstraintsOption->count() > 0)) {
      usage("--trace-steps and --trace-constraints need --trace FILE.csv");
    }
    if (traceOption->count() > 0) {
      TracePlan plan{trace, traceSteps.empty() ? TraceFilter{} : parseTraceSteps(traceSteps)};
      if (!traceConstraints.empty()) plan.filter.constraints = parseNameList(traceConstraints, "--trace-constraints");
      run.trace = plan;
    }
    const bool anyFrames = frames->count() > 0 || video->count() > 0;
    if (every->count() > 0 && !anyFrames) usage("--every: only with --frames DIR or --video FILE");
    if (run.frames.every < 1) usage("--every: expected a whole number >= 1, got " + std::to_string(run.frames.every));
    for (CLI::Option* option : runLookOptions) {
      if (option->count() > 0 && !anyFrames) {
        usage(option->get_name() + ": how frames look; only with --frames DIR or --video FILE (or in `sandbox snapshot`)");
      }
    }
    if (video->count() > 0 && videoFormat(run.frames.video).empty()) {
      usage("--video: expected a file ending in .mp4 or .gif, got '" + run.frames.video + "'");
    }
    // A GIF at 1280x720 is large; alone it defaults to half that.
    const bool gifOnly = frames->count() == 0 && videoFormat(run.frames.video) == "gif";
    run.look = checkedFrameSettings(runLook, gifOnly ? 640 : 1280, gifOnly ? 360 : 720);
    if (run.look.solverPanel) {
      usage("--overlay solver: frames of a run show the text overlay only; the solver panel is in "
            "`sandbox snapshot SCENE --step N --iteration K --overlay solver` and `sandbox view`");
    }
    if (compareOption->count() > 0) {
      if (stateOut->count() || metrics->count() || traceOption->count() || resume->count()) {
        usage("--compare prints a table, or with --frames or --video draws tiled frames: run one solver at a time "
              "for --state-out, --metrics, --trace or --resume");
      }
      run.compare = checkedSolverList(compare);
      if (anyFrames) checkTileCount(run.compare);
    }
    return run;
  }

  if (chosen == snapshotCommand) {
    snapshot.simulation = checkedSimulation(snapshotSimulation);
    requireName(snapshot.out, out);
    if (!endsWithPng(snapshot.out)) usage("--out: a snapshot is a PNG image: expected a file ending in .png, got '" + snapshot.out + "'");
    if (snapshot.time && !(*snapshot.time >= 0.0 && std::isfinite(*snapshot.time))) {
      usage("--time: expected a number of seconds >= 0");
    }
    if (snapshot.step && *snapshot.step < 0) usage("--step: expected a whole number >= 0");
    if (snapshot.iteration && (*snapshot.iteration < 1 || !snapshot.step || *snapshot.step < 1)) {
      usage("--iteration: expected --step N >= 1 and --iteration K >= 1 (iterations count from 1)");
    }
    snapshot.look = checkedFrameSettings(snapshotLook, 1280, 720);
    if (snapshotCompareOption->count() > 0) {
      snapshot.compare = checkedSolverList(snapshotCompare);
      checkTileCount(snapshot.compare);
      if (snapshot.iteration) usage("--iteration: a tiled frame shows whole steps; stop inside a step with one solver");
      if (snapshot.look.solverPanel) usage("--overlay solver: the solver panel shows one solver; tiles have the text overlay");
    }
    return snapshot;
  }

  if (chosen == viewCommand) {
    view.simulation = checkedSimulation(viewSimulation);
    requireName(view.screenshot, screenshot);
    if (view.exitAfter < 0) usage("--exit-after: expected a whole number of frames >= 0");
    if (!view.screenshot.empty() && view.exitAfter == 0) usage("--screenshot needs --exit-after N");
    if (!view.screenshot.empty() && !endsWithPng(view.screenshot)) {
      usage("--screenshot: expected a file ending in .png, got '" + view.screenshot + "'");
    }
    view.look = checkedFrameSettings(viewLook, 1280, 720);
    requireName(view.input, input);
    requireName(view.recordTo, recordTo);
    if (!(view.uiScale >= 0.5f && view.uiScale <= 4.0f)) usage("--ui-scale: expected a number from 0.5 to 4");
    if (viewCompareOption->count() > 0) {
      view.compare = checkedSolverList(viewCompare);
      checkTileCount(view.compare);
    }
    return view;
  }

  // bench
  requireName(bench.out, benchOut);
  if (bench.repeats < 1 || bench.repeats > 100) {
    usage("--repeats: expected a whole number from 1 to 100, got " + std::to_string(bench.repeats));
  }
  return bench;
}

}  // namespace tether::sandbox
