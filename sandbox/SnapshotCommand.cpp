#include "sandbox/SnapshotCommand.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>

#include "sandbox/CommandError.h"
#include "sandbox/FrameView.h"
#include "sandbox/NumberFormat.h"
#include "sandbox/OutputFile.h"
#include "sandbox/OffscreenFrames.h"

namespace tether::sandbox {

void addSnapshotCommand(CLI::App& app, SnapshotOptions& o) {
  CLI::App* command = app.add_subcommand("snapshot", "Render one frame of a scene to PNG (off-screen)");
  command->add_option("scene", o.scene, "Scene file or built-in scene name")->required();
  command->add_option("--out", o.out, "PNG file to write")->required();
  auto* time = command->add_option("--time", o.time, "Simulate this many seconds first (default 0)");
  command->add_option("--step", o.step, "Simulate this many steps first")->excludes(time);
  addSimulationOptions(*command, o.simulation, false);
  addFrameOptions(*command, o.frame);
}

Snapshot takeSnapshot(const SnapshotOptions& o) {
  Scene scene = loadSceneWithOptions(o.scene, o.simulation);
  const FrameSettings settings = frameSettings(o.frame, scene.info.name, 1280, 720);
  SimulationOptions duration;
  duration.steps = o.step;
  if (!o.step) duration.time = o.time.value_or(0.0);
  return std::visit(
      [&](auto& world) {
        const long steps = stepsToRun(duration, scene.info, world.settings().dt);
        for (long i = 0; i < steps; ++i) stepChecked(world);
        OffscreenFrames frames(settings);
        const render::DrawList list = buildDrawList(world, settings.draw);
        // Framed like the scene's video and its window: on the whole run.
        const long framing = framingSteps(o.simulation, scene.info, world.settings().dt, steps);
        const FrameView view = frameView(scene.info.camera, boundsOverRun(o.scene, o.simulation, framing, 1, settings.draw),
                                         list.dimension, settings.width, settings.height);
        Snapshot snapshot;
        snapshot.image = frames.render(list, view);
        snapshot.sceneName = scene.info.name;
        snapshot.time = world.time();
        snapshot.step = world.stepCount();
        snapshot.renderer = frames.rendererDescription();
        return snapshot;
      },
      scene.world);
}

int snapshotCommand(const SnapshotOptions& o) {
  OutputFile out(o.out, "snapshot");
  const Snapshot snapshot = takeSnapshot(o);
  out.stream() << render::encodePng(snapshot.image);
  out.commit();
  std::cout << snapshot.sceneName << ": frame at t = " << formatNumber(snapshot.time) << " s (step " << snapshot.step
            << ") written to " << out.path() << '\n';
  return exitOk;
}

}  // namespace tether::sandbox
