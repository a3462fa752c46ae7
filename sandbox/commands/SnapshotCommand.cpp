#include "sandbox/commands/SnapshotCommand.h"

#include <cmath>
#include <iostream>

#include "sandbox/commands/CommandError.h"
#include "sandbox/drawing/FrameView.h"
#include "sandbox/output/NumberFormat.h"
#include "sandbox/output/OutputFile.h"
#include "sandbox/drawing/OffscreenFrames.h"
#include "sandbox/drawing/SolverTiles.h"
#include "sandbox/panels/SolverLab.h"
#include "sandbox/panels/SolverPanel.h"

namespace tether::sandbox {

namespace {

// The moment the plan asks for, without a scene's duration: --step N, else --time T (default 0).
SimulationOptions momentOf(const SnapshotPlan& o) {
  SimulationOptions duration = o.simulation;
  duration.steps = o.step;
  duration.time = o.step ? std::nullopt : std::optional<double>(o.time.value_or(0.0));
  return duration;
}

// --compare: the scene under each solver, stepped together to the moment, in tiles.
Snapshot takeTiledSnapshot(const SnapshotPlan& o) {
  SolverTiles tiles(o.scene, o.simulation, o.compare, o.look);
  const long steps = stepsToRun(momentOf(o), tiles.info(), tiles.dt());
  if (!o.allowLongRun) tiles.checkWork(steps, "--allow-long-run");
  // Framed like the tiles of the scene's video: on the whole runs.
  tiles.frameRuns(framingSteps(o.simulation, tiles.info(), tiles.dt(), steps), 1);
  for (long i = 0; i < steps; ++i) tiles.step();
  Snapshot snapshot;
  snapshot.image = tiles.render();
  snapshot.sceneName = tiles.info().name;
  snapshot.time = tiles.time();
  snapshot.step = tiles.stepCount();
  snapshot.renderer = tiles.rendererDescription();
  return snapshot;
}

}  // namespace

Snapshot takeSnapshot(const SnapshotPlan& o) {
  if (!o.compare.empty()) return takeTiledSnapshot(o);
  Scene scene = loadSceneWithOptions(o.scene, o.simulation);
  FrameSettings settings = o.look;
  settings.draw.sceneName = scene.info.name;
  const SimulationOptions duration = momentOf(o);
  return std::visit(
      [&](auto& world) {
        settings.draw.highlightConstraint = highlightedConstraint(settings, world);
        SolverLab lab;
        if (settings.solverPanel) lab.attach(world);
        const long steps = stepsToRun(duration, scene.info, world.settings().dt);
        if (!o.allowLongRun) checkRunWork(world, steps, "--allow-long-run");
        const long wholeSteps = o.iteration ? steps - 1 : steps;
        for (long i = 0; i < wholeSteps; ++i) stepChecked(world);
        if (o.iteration) {
          const int iterations = world.settings().solver.iterations;
          if (*o.iteration > iterations) {
            throw CommandError("--iteration: the solver runs " + std::to_string(iterations) +
                                   " iterations per substep, got " + std::to_string(*o.iteration),
                               exitUsage);
          }
          for (int k = 0; k < *o.iteration; ++k) world.advanceIteration();
        }
        Snapshot snapshot = renderWorld(world, lab, settings, o.scene, o.simulation, scene.info);
        snapshot.iteration = o.iteration.value_or(0);
        return snapshot;
      },
      scene.world);
}

template <int D>
Snapshot renderWorld(const World<D>& world, const SolverLab& lab, const FrameSettings& settings,
                     const std::string& sceneArgument, const SimulationOptions& simulation, const SceneInfo& info) {
  OffscreenFrames frames(settings);
  // Framed like the scene's video and its window, on the whole run, and coloured on the
  // run's scale.
  const long stepsShown = world.atStepStart() ? world.stepCount() : world.stepCount() + 1;
  const RunPicture picture = pictureOfRun(sceneArgument, simulation, framingSteps(simulation, info, world.settings().dt, stepsShown),
                                          1, world, info, settings.draw, settings.width, settings.height);
  const render::DrawList list = buildDrawList(world, picture.draw);
  const FrameView& view = picture.view;
  Snapshot snapshot;
  if (settings.solverPanel) {
    SolverPanelState panel;
    panel.running = false;
    panel.selectedConstraint = settings.draw.highlightConstraint;
    const auto drawPanel = [&] { drawSolverPanel(world, lab, panel); };
    frames.render(list, view, drawPanel);  // ImGui lays tables out in the frame before
    snapshot.image = frames.render(list, view, drawPanel);
  } else {
    snapshot.image = frames.render(list, view);
  }
  snapshot.sceneName = info.name;
  snapshot.time = world.time();
  snapshot.step = world.stepCount();
  snapshot.renderer = frames.rendererDescription();
  return snapshot;
}

template Snapshot renderWorld<2>(const World<2>&, const SolverLab&, const FrameSettings&, const std::string&,
                                 const SimulationOptions&, const SceneInfo&);
template Snapshot renderWorld<3>(const World<3>&, const SolverLab&, const FrameSettings&, const std::string&,
                                 const SimulationOptions&, const SceneInfo&);

int snapshotCommand(const SnapshotPlan& o) {
  OutputFile out(o.out, "snapshot");
  const Snapshot snapshot = takeSnapshot(o);
  out.stream() << render::encodePng(snapshot.image);
  out.commit();
  std::cout << snapshot.sceneName << ": frame at t = " << formatNumber(snapshot.time) << " s (";
  if (snapshot.iteration > 0) {
    std::cout << "inside step " << snapshot.step + 1 << ", after iteration " << snapshot.iteration;
  } else {
    std::cout << "step " << snapshot.step;
  }
  std::cout << ") written to " << out.path() << '\n';
  return exitOk;
}

}  // namespace tether::sandbox
