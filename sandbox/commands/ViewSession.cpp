#include "sandbox/commands/ViewSession.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include "physics/demos/Grab.h"
#include "physics/demos/NinjaRope.h"
#include "physics/solvers/SolverFactory.h"
#include "physics/terrain/Terrain.h"
#include "physics/world/Measures.h"
#include "physics/world/WorldHistory.h"
#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/RealTimeClock.h"
#include "sandbox/commands/SceneCatalog.h"
#include "sandbox/drawing/FrameView.h"
#include "sandbox/drawing/Picking.h"
#include "sandbox/drawing/SolverTiles.h"
#include "sandbox/output/OutputFile.h"
#include "sandbox/output/WindowRecording.h"
#include "sandbox/panels/ControlPanel.h"
#include "sandbox/panels/HistoryPanel.h"
#include "sandbox/panels/SolverLab.h"
#include "sandbox/panels/SolverPanel.h"
#include "sandbox/panels/TimePlots.h"
#include "sandbox/panels/ViewLayout.h"
#include "sandbox/render/FrameTarget.h"
#include "sandbox/render/SceneRenderer.h"
#include "sandbox/render/TextLayer.h"
#include "sandbox/window/ScriptedInput.h"

namespace tether::sandbox {

namespace fs = std::filesystem;

namespace {

// Mouse and wheel move the camera: 3D orbits (left drag), pans (right drag) and zooms;
// 2D pans (any drag) and zooms.
void moveCamera(render::Camera& camera, const window::WindowInput& input, float height) {
  const float zoom = std::pow(0.9f, input.scroll);
  if (camera.orthographic) {
    const float metresPerPixel = camera.orthoHeight / height;
    camera.target.x() -= (input.dragX + input.panX) * metresPerPixel;
    camera.target.y() += (input.dragY + input.panY) * metresPerPixel;
    camera.orthoHeight *= zoom;
    return;
  }
  camera.yawDegrees -= 0.3f * input.dragX;
  camera.pitchDegrees = std::clamp(camera.pitchDegrees + 0.3f * input.dragY, -89.0f, 89.0f);
  camera.distance *= zoom;
  const float metresPerPixel = 2.0f * camera.distance * std::tan(0.5f * camera.fovYDegrees * 3.14159265f / 180.0f) / height;
  const Eigen::Matrix4f view = camera.view();
  const Eigen::Vector3f right = view.block<1, 3>(0, 0).transpose(), up = view.block<1, 3>(1, 0).transpose();
  camera.target += (-input.panX * right + input.panY * up) * metresPerPixel;
}

// Tiles of the scene's rectangle for n panes, placed as tiled frames place them
// (SolverTiles: two side by side or stacked, whichever shows the scene larger; three or
// four two by two), in whole pixels so that each tile is a frame of its own size.
std::vector<PixelRect> tilesOf(const PixelRect& scene, size_t n, float sceneAspect, const render::TextNeeds& needs) {
  const TileGrid grid = tileGrid(int(n), int(scene.width()), int(scene.height()), sceneAspect, needs);
  std::vector<PixelRect> tiles;
  for (size_t k = 0; k < n; ++k) {
    const PixelRect tile = grid.tile(int(k));
    tiles.push_back({scene.left + tile.left, scene.top + tile.top, scene.left + tile.right, scene.top + tile.bottom});
  }
  return tiles;
}

bool sameNeeds(const render::TextNeeds& a, const render::TextNeeds& b) {
  return a.overlayLines == b.overlayLines && a.colourBar == b.colourBar && a.legendEntries == b.legendEntries;
}

// How hard the mouse pulls: as the Box2D testbed's mouse joint, up to a thousand times the
// body's mass in newtons, with a 5 Hz spring damped at 0.7.
template <int D>
GrabSettings grabSettingsFor(const Body<D>& body) {
  GrabSettings settings;
  settings.maxForce = body.inverseMass > 0.0 ? 1000.0 / body.inverseMass : 1000.0;
  return settings;
}

// Draws text into ImGui's background list as the text layer does for a frame of the tile's
// size, then moves what it drew to the tile, its clip rectangles (the strips, the scene)
// too: the tile's text is the snapshot's.
template <typename Draw>
void drawInTile(const PixelRect& tile, Draw&& draw) {
  ImDrawList* background = ImGui::GetBackgroundDrawList();
  // A callback command (it only resets the render state) ends what came before, so that
  // nothing drawn for this tile merges into another tile's commands.
  background->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
  const int firstCommand = background->CmdBuffer.Size - 1, firstVertex = background->VtxBuffer.Size;
  const ImVec4 screen = background->CmdBuffer[firstCommand - 1].ClipRect;  // the unclipped rectangle
  draw(background);
  for (int i = firstVertex; i < background->VtxBuffer.Size; ++i) {
    background->VtxBuffer[i].pos.x += tile.left;
    background->VtxBuffer[i].pos.y += tile.top;
  }
  for (int c = firstCommand; c < background->CmdBuffer.Size; ++c) {
    ImVec4& clip = background->CmdBuffer[c].ClipRect;
    if (clip.x == screen.x && clip.y == screen.y && clip.z == screen.z && clip.w == screen.w) continue;
    clip = ImVec4(clip.x + tile.left, clip.y + tile.top, clip.z + tile.left, clip.w + tile.top);
  }
}

}  // namespace

// What the window keeps beside a world: the mouse's grab (it adds its helper body to the
// world before the first kept step) and the history of the run.
template <int D>
struct WorldTools {
  WorldTools(World<D>& world, size_t historyBudget) : grab(world), history(historyBudget) {}
  Grab<D> grab;
  WorldHistory<D> history;
  typename Space<D>::Vec grabbedAt = Space<D>::zeroVec();  // where the grab began: the drag's depth
};

// One scene under one solver: a tile of the window.
struct Pane {
  std::string solver;  // the tile's solver (empty: the scene's or the panel's)
  std::unique_ptr<Scene> scene;
  SolverLab lab;
  std::unique_ptr<render::FrameTarget> target;
  std::variant<std::monostate, WorldTools<2>, WorldTools<3>> tools;

  template <int D>
  WorldTools<D>& toolsOf(const World<D>&) {
    return std::get<WorldTools<D>>(tools);
  }
};

struct ViewSession::State {
  const ViewPlan& plan;
  window::Window& window;
  std::string sceneId;
  std::vector<std::string> sceneIds = builtinSceneIds();
  std::vector<Pane> panes;
  size_t selected = 0;  // the pane the solver panel shows
  ViewControls controls;
  SolverPanelState solverPanel;
  PanelPlacement dock;
  TimePlots plots;
  FrameView view;
  bool needsFraming = true;
  render::TextNeeds framedNeeds;      // the text strips the view was framed clear of
  Eigen::AlignedBox3f framedBounds;   // what the view was framed on
  bool needsRefit = false;            // the text's strips changed: the same bounds framed clear of them
  bool grabbing = false;              // the left button holds a grab
  RealTimeClock clock;
  bool fixedFrameTime = false;  // scripted or captured: every frame lasts 1/60 s, so runs repeat
  window::ScriptedInput script;
  long frame = 0;
  std::string message;
  float lastSwing = 0.0f, lastReel = 0.0f;
  bool draggingCamera = false;
  HistoryRequest historyRequest;  // what the history panel asked this frame
  std::unique_ptr<WindowRecording> recording;
  std::string scenePath;  // the file watched for edits
  fs::file_time_type sceneWritten{};
  render::SceneRenderer renderer;

  State(const ViewPlan& p, window::Window& w) : plan(p), window(w), sceneId(p.scene) {}

  // --- loading ----------------------------------------------------------------------------

  // The command line's options with the panel's solver settings (and a tile's solver).
  SimulationOptions simulationFor(const Pane& pane) const {
    SimulationOptions simulation = plan.simulation;
    simulation.solver = controls.solver.type;
    simulation.iterations = controls.solver.iterations;
    simulation.substeps = controls.solver.substeps;
    simulation.beta = controls.solver.beta;
    simulation.warmStart = controls.solver.warmStart;
    simulation.accumulate = controls.solver.accumulate;
    simulation.projectPositions = controls.solver.projectPositions;
    simulation.order = nameOf(controls.solver.order);
    simulation.stabilisation = nameOf(controls.solver.stabilisation);
    if (!pane.solver.empty()) simulation.solver = pane.solver;
    return simulation;
  }

  // keepSettings: a restart or a reload keeps the panel's solver settings (the point is to
  // compare them); a new scene starts from its own (and the command line's).
  void load(bool keepSettings, bool reframe) {
    std::vector<Pane> loaded;
    const std::vector<std::string> solvers = plan.compare.empty() ? std::vector<std::string>{""} : plan.compare;
    for (const std::string& solver : solvers) {
      Pane pane;
      pane.solver = solver;
      SimulationOptions simulation = keepSettings ? simulationFor(pane) : plan.simulation;
      if (!solver.empty()) simulation.solver = solver;
      pane.scene = std::make_unique<Scene>(loadSceneWithOptions(sceneId, simulation));
      loaded.push_back(std::move(pane));
    }
    panes = std::move(loaded);
    grabbing = false;
    // The panes share the history's memory budget.
    const size_t budget = WorldHistory<2>::defaultBudgetBytes / panes.size();
    for (Pane& pane : panes) {
      std::visit(
          [&](auto& world) {
            pane.lab.attach(world);
            using Tools = std::decay_t<decltype(pane.toolsOf(world))>;
            pane.tools.template emplace<Tools>(world, budget);
            pane.toolsOf(world).history.record(world);
          },
          pane.scene->world);
    }
    selected = std::min(selected, panes.size() - 1);
    std::visit(
        [&](auto& world) {
          if (!keepSettings) controls.solver = world.settings().solver;
          // The --highlight constraint, selected from the start (when this scene has it).
          solverPanel.selectedConstraint = -1;
          for (size_t i = 0; i < world.constraints().size(); ++i) {
            if (world.constraints()[i]->name() == plan.look.highlight) solverPanel.selectedConstraint = int(i);
          }
        },
        panes.front().scene->world);
    if (controls.draw.sceneName.empty() || !keepSettings) controls.draw = plan.look.draw;
    controls.draw.sceneName = panes.front().scene->info.name;
    plots.clear();
    clock.reset();
    message.clear();
    needsFraming = needsFraming || reframe;
    scenePath = resolveScenePath(sceneId);
    std::error_code ec;
    sceneWritten = fs::last_write_time(scenePath, ec);
  }

  void loadOrReport(bool keepSettings, bool reframe) {
    try {
      load(keepSettings, reframe);
    } catch (const CommandError& e) {
      message = e.what();
      controls.playing = false;
    }
  }

  // An edited scene file is loaded again (with the panel's settings; the camera stays).
  void reloadIfEdited(bool asked) {
    std::error_code ec;
    const fs::file_time_type written = fs::last_write_time(scenePath, ec);
    if (!asked && (ec || written == sceneWritten)) return;
    sceneWritten = written;
    loadOrReport(true, false);
    if (message.empty()) message = "reloaded " + scenePath;
  }

  // --- input --------------------------------------------------------------------------------

  void handleKeys(const window::WindowInput& input) {
    if (input.togglePlay) controls.playing = !controls.playing;
    if (input.stepOnce) ++controls.stepRequests;
    if (input.restart) controls.restartRequested = true;
    if (input.stepBack) stepBack();
    if (input.reload) reloadIfEdited(true);
    if (input.toggleRecording) toggleRecording();
    // The same game input to every tile, so they stay in step.
    for (Pane& pane : panes) {
      if (auto* world = std::get_if<World<2>>(&pane.scene->world)) {
        if (NinjaRope* rope = findNinjaRope(*world)) steerRope(*world, *rope, input);
      }
    }
    lastSwing = input.swing;
    lastReel = input.reel;
  }

  // The ninja rope by keyboard, as in Worms: A / D swing (or roll along the ground) and
  // turn the worm that way, W / Q reel in and out, the arrows raise and lower the aim, F
  // fires or lets go, E blows a crater where the aim meets the ground. The same calls as
  // the scene file's timeline; the aim is the rope's (the draw list shows it).
  void steerRope(World<2>& world, NinjaRope& rope, const window::WindowInput& input) {
    constexpr float reelSpeed = 4.0f;  // m/s
    if (input.swing != 0.0f || input.aim != 0.0f) {
      const Eigen::Vector2d aim = rope.aim();
      const double facing = input.swing != 0.0f ? (input.swing > 0.0f ? 1.0 : -1.0) : (aim.x() < 0.0 ? -1.0 : 1.0);
      const double degrees = std::clamp(std::atan2(aim.y(), std::abs(aim.x())) * 180.0 / 3.14159265358979 + 1.5 * input.aim,
                                        -90.0, 90.0);
      const double a = degrees * 3.14159265358979 / 180.0;
      rope.setAim(Eigen::Vector2d(facing * std::max(std::cos(a), 1e-9), std::sin(a)));
    }
    // Only a change of key: between presses the scene's timeline keeps control.
    if (input.swing != lastSwing) rope.setSwing(input.swing);
    if (input.reel != lastReel) rope.setReelSpeed(reelSpeed * input.reel);
    if (input.fire) {
      if (rope.attached()) rope.release();
      else if (!rope.fire(world, rope.aim())) message = "the rope found nothing to hook within reach";
      else message.clear();
    }
    if (input.explode) {
      const auto target = rope.aimedPoint(world);
      if (!findTerrain(world)) message = "this scene has no terrain to blow a crater in";
      else if (!target) message = "the aim meets no ground within reach";
      else if (rope.explode(world, *target, rope.settings().explosionRadius) == 0) message = "the crater removed no ground";
      else message.clear();
    }
  }

  // The mouse in the scene: a press in a tile selects its pane; on a moving body it grabs
  // the body (in every tile, at the same point, so the tiles stay comparable) and the drag
  // pulls it; elsewhere the drag moves the camera.
  void handleMouse(window::WindowInput& input, const std::vector<PixelRect>& tiles) {
    if (input.leftPressed) {
      draggingCamera = false;
      for (size_t k = 0; k < tiles.size(); ++k) {
        if (!tiles[k].contains(input.mouseX, input.mouseY)) continue;
        selected = k;
        grabbing = std::visit([&](auto& world) { return startGrab(world, input, tiles[k]); }, panes[k].scene->world);
        draggingCamera = !grabbing;
      }
    }
    if (grabbing) {
      const PixelRect& tile = tiles[std::min(selected, tiles.size() - 1)];
      if (input.leftDown) {
        for (Pane& pane : panes) std::visit([&](auto& world) { dragGrab(pane, world, input, tile); }, pane.scene->world);
      } else {
        releaseGrab();
      }
      input.dragX = input.dragY = 0.0f;  // the drag is the grab's, not the camera's
    }
    if (!input.leftDown) draggingCamera = false;
    if (!draggingCamera && !input.leftPressed) input.dragX = input.dragY = 0.0f;
  }

  // The body under the cursor, grabbed in every pane. False (a camera drag) off any body.
  template <int D>
  bool startGrab(World<D>& picked, const window::WindowInput& input, const PixelRect& tile) {
    const auto pick = pickBody(picked, view.camera, input.mouseX - tile.left, input.mouseY - tile.top,
                               int(tile.width()), int(tile.height()));
    if (!pick) return false;
    for (const Pane& pane : panes) {
      if (!std::get<World<D>>(pane.scene->world).atStepStart()) {
        message = "a grab waits for the step to finish (Step frame)";
        return true;  // the press is still not a camera drag
      }
    }
    // The same point of the same body in every tile (where the tiles' runs have taken it).
    const auto local = picked.bodies()[size_t(pick->body)].localPoint(pick->point);
    for (Pane& pane : panes) {
      World<D>& world = std::get<World<D>>(pane.scene->world);
      WorldTools<D>& tools = pane.toolsOf(world);
      const Body<D>& body = world.bodies()[size_t(pick->body)];
      tools.grabbedAt = body.worldPoint(local);
      tools.grab.grab(world, pick->body, tools.grabbedAt, grabSettingsFor(body));
    }
    message = "grabbed " + picked.bodies()[size_t(pick->body)].name + ": drag to pull, let go to release";
    return true;
  }

  template <int D>
  void dragGrab(Pane& pane, World<D>& world, const window::WindowInput& input, const PixelRect& tile) {
    WorldTools<D>& tools = pane.toolsOf(world);
    if (!tools.grab.holding(world)) return;
    tools.grab.moveTo(world, pointUnder<D>(view.camera, input.mouseX - tile.left, input.mouseY - tile.top,
                                           int(tile.width()), int(tile.height()), tools.grabbedAt));
  }

  // Lets go in every pane (waiting for the end of a step begun by iterations).
  void releaseGrab() {
    for (Pane& pane : panes) {
      std::visit(
          [&](auto& world) {
            if (world.atStepStart()) pane.toolsOf(world).grab.release(world);
          },
          pane.scene->world);
    }
    grabbing = std::any_of(panes.begin(), panes.end(), [](Pane& pane) {
      return std::visit([&](auto& world) { return pane.toolsOf(world).grab.holding(world); }, pane.scene->world);
    });
    if (!grabbing && message.rfind("grabbed ", 0) == 0) message.clear();
  }

  // --- the history ----------------------------------------------------------------------------

  HistoryStatus historyStatus() {
    HistoryStatus status;
    Pane& pane = panes[selected];
    std::visit(
        [&](auto& world) {
          const auto& history = pane.toolsOf(world).history;
          status.oldestStep = history.oldestStep();
          status.newestStep = history.newestStep();
          status.currentStep = long(world.stepCount());
          status.bytes = history.bytes();
          status.budget = history.budget();
          status.insideStep = !world.atStepStart();
        },
        pane.scene->world);
    return status;
  }

  // Every pane back (or forward) to a kept step, paused there; a grab is let go.
  void restoreStep(long step) {
    for (Pane& pane : panes) {
      std::visit(
          [&](auto& world) {
            const auto& history = pane.toolsOf(world).history;
            if (world.atStepStart() && history.contains(step)) history.restore(world, step);
          },
          pane.scene->world);
    }
    grabbing = false;
    controls.playing = false;
    const double time = std::visit([](const auto& world) { return world.time(); }, panes[selected].scene->world);
    plots.forgetAfter(time);
    message = "at step " + std::to_string(step) + " of the history: play to run on from here";
  }

  void stepBack() {
    const HistoryStatus status = historyStatus();
    if (status.insideStep) {
      message = "inside a step: finish it (Step frame) to go back";
    } else if (status.currentStep - 1 < status.oldestStep || status.currentStep - 1 > status.newestStep) {
      message = "no earlier step is kept";
    } else {
      restoreStep(status.currentStep - 1);
    }
  }

  void toggleRecording() {
    if (recording) {
      finishRecording();
      return;
    }
    int width = 0, height = 0;
    window.framebufferSize(width, height);
    try {
      recording = std::make_unique<WindowRecording>(plan.recordTo.empty() ? nextRecordingPath() : plan.recordTo, width,
                                                    height, 60.0);
      message.clear();
    } catch (const CommandError& e) {
      message = e.what();
    }
  }

  void finishRecording() {
    try {
      recording->finish();
      message = "recorded " + std::to_string(recording->frames()) + " frames to " + recording->path();
      std::cout << message << '\n';
    } catch (const CommandError& e) {
      message = e.what();
    }
    recording.reset();
  }

  // --- the panel's requests, the step ----------------------------------------------------------

  void act(const PixelRect& scene) {
    if (!controls.sceneRequest.empty()) {
      sceneId = controls.sceneRequest;
      controls.sceneRequest.clear();
      loadOrReport(false, true);
    }
    if (controls.restartRequested) {
      controls.restartRequested = false;
      loadOrReport(true, false);
    }
    if (controls.solverChanged) {
      controls.solverChanged = false;
      for (Pane& pane : panes) {
        std::visit(
            [&](auto& world) {
              auto settings = world.settings();
              const std::string type = settings.solver.type;
              settings.solver = controls.solver;
              if (!pane.solver.empty()) settings.solver.type = type;  // a tile keeps its solver
              world.setSettings(settings);
            },
            pane.scene->world);
      }
    }
    if (needsFraming || controls.reframeRequested) {
      controls.reframeRequested = false;
      needsFraming = false;
      // Framed like the scene's snapshots and videos: on the whole run of the scene, and
      // for tiles on all of theirs, so that they share one camera; at the start, the run's
      // colour scales and legend too (RunFraming), as its snapshots and videos have them.
      RunFraming framing;
      bool wholeRun = false;
      for (const Pane& pane : panes) {
        std::visit(
            [&](const auto& world) {
              const long steps = framingSteps(plan.simulation, pane.scene->info, world.settings().dt, 0);
              if (world.stepCount() == 0) {
                framing.extend(frameRun(sceneId, simulationFor(pane), steps, 1, controls.draw));
                wholeRun = true;
              } else {
                framing.bounds.extend(buildDrawList(world, controls.draw).bounds);  // "Frame" later: what is there now
              }
            },
            pane.scene->world);
      }
      if (wholeRun) controls.draw = framing.fixedFor(controls.draw);
      framedBounds = framing.bounds;
      needsRefit = true;
    }
    if (needsRefit) {
      needsRefit = false;
      const render::DrawList list =
          std::visit([&](const auto& world) { return buildDrawList(world, paneDraw(panes.front())); }, panes.front().scene->world);
      framedNeeds = render::textNeedsOf(list);
      const std::vector<PixelRect> tiles = tilesOf(scene, panes.size(), sceneAspect(framedBounds), framedNeeds);
      view = frameView(panes.front().scene->info.camera, framedBounds, list, int(tiles.front().width()),
                       int(tiles.front().height()));
    }
  }

  // How a pane is drawn: the panel's options, its selected constraint highlighted, and in
  // tiles always the overlay, which names the tile's solver and its error.
  DrawOptions paneDraw(const Pane& pane) const {
    DrawOptions draw = controls.draw;
    draw.highlightConstraint = &pane == &panes[selected] ? solverPanel.selectedConstraint : -1;
    if (panes.size() > 1) draw.overlay = true;
    return draw;
  }

  template <int D>
  bool stepInside(Pane& pane, World<D>& world) {
    if (solverPanel.stepIteration) world.advanceIteration();
    else world.advanceSubstep();
    if (world.atStepStart()) pane.toolsOf(world).history.record(world);  // the step is whole
    return world.isFinite();
  }

  void advance() {
    if (solverPanel.toggleRun) controls.playing = !controls.playing;
    // Inside a step: one solver iteration or one substep at a time (the panel pauses).
    if (solverPanel.stepIteration || solverPanel.stepSubstep) {
      controls.playing = false;
      for (Pane& pane : panes) {
        const bool finite = std::visit([&](auto& world) { return stepInside(pane, world); }, pane.scene->world);
        if (!finite) message = "the simulation diverged inside a step";
      }
    }
    if (solverPanel.stepFrame) {
      controls.playing = false;
      ++controls.stepRequests;
    }
    solverPanel.stepIteration = solverPanel.stepSubstep = solverPanel.stepFrame = solverPanel.toggleRun = false;
    long steps = controls.stepRequests;
    controls.stepRequests = 0;
    clock.setMultiple(controls.speed);
    const double dt = std::visit([](const auto& world) { return world.settings().dt; }, panes.front().scene->world);
    const long played = clock.stepsFor(fixedFrameTime ? 1.0 / 60.0 : window.frameSeconds(), dt);
    if (controls.playing) steps += played;
    try {
      for (long i = 0; i < steps; ++i) {
        for (Pane& pane : panes) {
          std::visit(
              [&](auto& world) {
                stepChecked(world);
                pane.toolsOf(world).history.record(world);
              },
              pane.scene->world);
        }
        std::visit([&](const auto& world) { plots.record(world); }, panes[selected].scene->world);
      }
    } catch (const CommandError& e) {
      message = e.what();
      controls.playing = false;
    }
  }

  ViewStatus status() const {
    ViewStatus s;
    const Scene& scene = *panes[selected].scene;
    s.sceneName = scene.info.name + (panes.size() > 1 ? " (tile " + std::to_string(selected + 1) + ")" : "");
    s.sceneId = sceneId;
    s.dimension = scene.info.dimension;
    s.message = message;
    s.behind = controls.playing && clock.fellBehind();
    if (recording) s.recording = recording->path();
    if (auto* world = std::get_if<World<2>>(&scene.world); world && findNinjaRope(*world)) {
      s.keys = "Ninja rope: A / D swing, W / Q reel in / out, up / down arrows aim, F fire or let go";
      if (findTerrain(*world)) s.keys += ", E blow a crater where it aims";
    }
    std::visit(
        [&](const auto& world) {
          s.time = world.time();
          s.step = world.stepCount();
          s.maxError = constraintErrors(world).max;
          s.energy = kineticEnergy(world) + potentialEnergy(world);
        },
        scene.world);
    return s;
  }

  // --- drawing -----------------------------------------------------------------------------------

  void drawPanels(const ViewLayout& layout) {
    const PixelRect& side = layout.sideBar;
    drawControlPanel(controls, status(), sceneIds, availableSolvers(), side.left, side.top, side.width(), side.height(),
        [&] { historyRequest = drawHistoryPanel(historyStatus()); },
        [&] {
          if (ImGui::CollapsingHeader("Plots over time", ImGuiTreeNodeFlags_DefaultOpen)) plots.draw();
        });
    dock.docked = true;
    dock.x = layout.bottomDock.left;
    dock.y = layout.bottomDock.top;
    dock.width = layout.bottomDock.width();
    dock.height = layout.bottomDock.height();
    solverPanel.running = controls.playing;
    Pane& pane = panes[selected];
    std::visit([&](auto& world) { drawSolverPanel(world, pane.lab, solverPanel, dock); }, pane.scene->world);
  }

  void drawPane(Pane& pane, const PixelRect& tile, int windowHeight) {
    const int width = int(tile.width()), height = int(tile.height());
    if (width < 16 || height < 16) return;
    if (!pane.target || pane.target->width() != width || pane.target->height() != height) {
      pane.target = std::make_unique<render::FrameTarget>(width, height);
    }
    const render::DrawList list =
        std::visit([&](const auto& world) { return buildDrawList(world, paneDraw(pane)); }, pane.scene->world);
    // Text that needs other strips than the view was framed for (the overlay switched on,
    // a legend) frames the same bounds again clear of them, so that it never covers the scene.
    if (&pane == &panes.front() && !sameNeeds(render::textNeedsOf(list), framedNeeds)) needsRefit = true;
    pane.target->bindForScene();
    renderer.draw(list, view.grid, view.camera, width, height);
    pane.target->resolveAndBindForOverlay();
    pane.target->copyToWindow(int(tile.left), int(tile.top), windowHeight);
    drawInTile(tile, [&](ImDrawList* target) {
      render::drawTextLayer(target, list, view.camera, width, height);
      if (panes.size() > 1 && &pane == &panes[selected]) {  // the tile the solver panel shows
        target->AddRect(ImVec2(1.5f, 1.5f), ImVec2(float(width) - 1.5f, float(height) - 1.5f), IM_COL32(230, 150, 30, 255),
                        0.0f, 0, 3.0f);
      }
    });
  }

  void saveScreenshot(int width, int height) {
    OutputFile file(plan.screenshot, "screenshot");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    file.stream() << render::encodePng(render::readFramebuffer(width, height));
    file.commit();
    std::cout << "screenshot written to " << file.path() << '\n';
  }

  void record(int width, int height) {
    if (!recording) return;
    if (width != recording->width() || height != recording->height()) {  // a video keeps one size
      finishRecording();
      return;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    try {
      recording->addFrame(render::readFramebuffer(width, height));
    } catch (const CommandError& e) {
      message = e.what();
      recording.reset();
    }
  }

  // --- the loop --------------------------------------------------------------------------------------

  void run() {
    while (!window.shouldClose()) {
      window::WindowInput input = window.beginFrame();
      ++frame;
      script.apply(frame, input);
      int width = 0, height = 0;
      window.framebufferSize(width, height);
      if (width < 1 || height < 1) {  // minimised
        window.drawUi();
        window.present();
        continue;
      }
      const ViewLayout layout = layoutView(width, height, window.fontPixels(), !dock.folded, plan.hideUi);
      std::vector<PixelRect> tiles = tilesOf(layout.scene, panes.size(), sceneAspect(framedBounds), framedNeeds);
      // Last frame's requests first, then the step, then the panels show the result.
      handleKeys(input);
      handleMouse(input, tiles);
      if (frame % 30 == 0) reloadIfEdited(false);
      act(layout.scene);
      tiles = tilesOf(layout.scene, panes.size(), sceneAspect(framedBounds), framedNeeds);  // framed again, or a new scene
      advance();
      moveCamera(view.camera, input, tiles.front().height());
      if (!plan.hideUi) drawPanels(layout);
      if (historyRequest.restoreStep >= 0) restoreStep(historyRequest.restoreStep);  // shown next frame
      historyRequest = {};

      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, width, height);
      glClearColor(0.94f, 0.94f, 0.94f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      for (size_t k = 0; k < panes.size(); ++k) drawPane(panes[k], tiles[k], height);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, width, height);
      window.drawUi();
      record(width, height);
      if (plan.exitAfter > 0 && frame >= plan.exitAfter) {
        if (!plan.screenshot.empty()) saveScreenshot(width, height);
        break;
      }
      window.present();
    }
    if (recording) finishRecording();
  }
};

ViewSession::ViewSession(const ViewPlan& plan, window::Window& window) : state_(std::make_unique<State>(plan, window)) {
  State& s = *state_;
  s.controls.playing = !plan.paused;
  s.fixedFrameTime = !plan.input.empty() || plan.exitAfter > 0;
  if (!plan.input.empty()) s.script = window::ScriptedInput::fromFile(plan.input);
  s.load(false, true);
}

ViewSession::~ViewSession() = default;

void ViewSession::run() { state_->run(); }

}  // namespace tether::sandbox
