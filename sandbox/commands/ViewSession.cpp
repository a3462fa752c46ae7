#include "sandbox/commands/ViewSession.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include "physics/demos/NinjaRope.h"
#include "physics/solvers/SolverFactory.h"
#include "physics/terrain/Terrain.h"
#include "physics/world/Measures.h"
#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/RealTimeClock.h"
#include "sandbox/commands/SceneCatalog.h"
#include "sandbox/drawing/FrameView.h"
#include "sandbox/output/OutputFile.h"
#include "sandbox/output/WindowRecording.h"
#include "sandbox/panels/ControlPanel.h"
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

// Tiles of the scene's rectangle for n panes: one, two side by side, three or four in a
// two-by-two grid (whole pixels, so each tile is a frame of its own size).
std::vector<PixelRect> tilesOf(const PixelRect& scene, size_t n) {
  const int columns = n <= 1 ? 1 : 2, rows = n <= 2 ? 1 : 2;
  const int width = int(scene.width) / columns, height = int(scene.height) / rows;
  std::vector<PixelRect> tiles;
  for (size_t k = 0; k < n; ++k) {
    tiles.push_back({scene.x + float(int(k) % columns * width), scene.y + float(int(k) / columns * height), float(width),
                     float(height)});
  }
  return tiles;
}

// Draws text into ImGui's background list as the text layer does for a frame of the tile's
// size, then moves what it drew to the tile: the tile's text is the snapshot's.
template <typename Draw>
void drawInTile(const PixelRect& tile, Draw&& draw) {
  ImDrawList* background = ImGui::GetBackgroundDrawList();
  const int first = background->VtxBuffer.Size;
  draw(background);
  for (int i = first; i < background->VtxBuffer.Size; ++i) {
    background->VtxBuffer[i].pos.x += tile.x;
    background->VtxBuffer[i].pos.y += tile.y;
  }
}

}  // namespace

// One scene under one solver: a tile of the window.
struct Pane {
  std::string solver;  // the tile's solver (empty: the scene's or the panel's)
  std::unique_ptr<Scene> scene;
  SolverLab lab;
  std::unique_ptr<render::FrameTarget> target;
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
  RealTimeClock clock;
  bool fixedFrameTime = false;  // scripted or captured: every frame lasts 1/60 s, so runs repeat
  window::ScriptedInput script;
  long frame = 0;
  std::string message;
  float lastSwing = 0.0f, lastReel = 0.0f;
  bool draggingCamera = false;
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
    simulation.order = controls.solver.order;
    simulation.stabilisation = controls.solver.stabilisation;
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
    for (Pane& pane : panes) std::visit([&](auto& world) { pane.lab.attach(world); }, pane.scene->world);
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

  // The mouse in the scene: a press in a tile selects its pane and starts a camera drag.
  void handleMouse(window::WindowInput& input, const std::vector<PixelRect>& tiles) {
    if (input.leftPressed) {
      draggingCamera = false;
      for (size_t k = 0; k < tiles.size(); ++k) {
        if (tiles[k].contains(input.mouseX, input.mouseY)) {
          selected = k;
          draggingCamera = true;
        }
      }
    }
    if (!input.leftDown) draggingCamera = false;
    if (!draggingCamera && !input.leftPressed) input.dragX = input.dragY = 0.0f;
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

  void act(const PixelRect& tile) {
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
      // for tiles on all of theirs, so that they share one camera.
      Eigen::AlignedBox3f bounds;
      for (const Pane& pane : panes) {
        bounds.extend(std::visit(
            [&](const auto& world) {
              const long steps = framingSteps(plan.simulation, pane.scene->info, world.settings().dt, 0);
              if (world.stepCount() == 0) return boundsOverRun(sceneId, simulationFor(pane), steps, 1, controls.draw);
              return buildDrawList(world, controls.draw).bounds;  // "Frame" later: what is there now
            },
            pane.scene->world));
      }
      view = frameView(panes.front().scene->info.camera, bounds, panes.front().scene->info.dimension, int(tile.width),
                       int(tile.height));
    }
  }

  template <int D>
  bool stepInside(World<D>& world) {
    if (solverPanel.stepIteration) world.advanceIteration();
    else world.advanceSubstep();
    return world.isFinite();
  }

  void advance() {
    if (solverPanel.toggleRun) controls.playing = !controls.playing;
    // Inside a step: one solver iteration or one substep at a time (the panel pauses).
    if (solverPanel.stepIteration || solverPanel.stepSubstep) {
      controls.playing = false;
      for (Pane& pane : panes) {
        const bool finite = std::visit([&](auto& world) { return stepInside(world); }, pane.scene->world);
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
        for (Pane& pane : panes) std::visit([&](auto& world) { stepChecked(world); }, pane.scene->world);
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
    drawControlPanel(controls, status(), sceneIds, availableSolvers(), side.x, side.y, side.width, side.height, [&] {
      if (ImGui::CollapsingHeader("Plots over time", ImGuiTreeNodeFlags_DefaultOpen)) plots.draw();
    });
    dock.docked = true;
    dock.x = layout.bottomDock.x;
    dock.y = layout.bottomDock.y;
    dock.width = layout.bottomDock.width;
    dock.height = layout.bottomDock.height;
    solverPanel.running = controls.playing;
    Pane& pane = panes[selected];
    std::visit([&](auto& world) { drawSolverPanel(world, pane.lab, solverPanel, dock); }, pane.scene->world);
  }

  void drawPane(Pane& pane, const PixelRect& tile, int windowHeight, bool labelled) {
    const int width = int(tile.width), height = int(tile.height);
    if (width < 16 || height < 16) return;
    if (!pane.target || pane.target->width() != width || pane.target->height() != height) {
      pane.target = std::make_unique<render::FrameTarget>(width, height);
    }
    DrawOptions draw = controls.draw;
    draw.highlightConstraint = &pane == &panes[selected] ? solverPanel.selectedConstraint : -1;
    const render::DrawList list = std::visit([&](const auto& world) { return buildDrawList(world, draw); }, pane.scene->world);
    pane.target->bindForScene();
    renderer.draw(list, view.grid, view.camera, width, height);
    pane.target->resolveAndBindForOverlay();
    pane.target->copyToWindow(int(tile.x), int(tile.y), windowHeight);
    drawInTile(tile, [&](ImDrawList* target) {
      render::drawTextLayer(target, list, view.camera, width, height);
      if (labelled) {  // which solver, and how far its joints are apart
        const double error = std::visit([](const auto& world) { return constraintErrors(world).max; }, pane.scene->world);
        char text[160];
        std::snprintf(text, sizeof text, "%s   max |C| %.3g", pane.solver.c_str(), error);
        const ImVec2 size = ImGui::CalcTextSize(text);
        const ImVec2 at(float(width) - size.x - 12.0f, 8.0f);
        target->AddRectFilled(ImVec2(at.x - 6.0f, at.y - 4.0f), ImVec2(at.x + size.x + 6.0f, at.y + size.y + 4.0f),
                              &pane == &panes[selected] ? IM_COL32(255, 236, 170, 235) : IM_COL32(255, 255, 255, 225), 4.0f);
        target->AddText(at, IM_COL32(20, 24, 32, 255), text);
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
      const std::vector<PixelRect> tiles = tilesOf(layout.scene, panes.size());
      // Last frame's requests first, then the step, then the panels show the result.
      handleKeys(input);
      handleMouse(input, tiles);
      if (frame % 30 == 0) reloadIfEdited(false);
      act(tiles.front());
      advance();
      moveCamera(view.camera, input, tiles.front().height);
      if (!plan.hideUi) drawPanels(layout);

      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, width, height);
      glClearColor(0.94f, 0.94f, 0.94f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      for (size_t k = 0; k < panes.size(); ++k) drawPane(panes[k], tiles[k], height, panes.size() > 1);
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
