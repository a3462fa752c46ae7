#include "sandbox/commands/ViewCommand.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "physics/demos/NinjaRope.h"
#include "physics/solvers/SolverFactory.h"
#include "physics/terrain/Terrain.h"
#include "physics/world/Measures.h"
#include "sandbox/commands/CommandError.h"
#include "sandbox/drawing/FrameView.h"
#include "sandbox/output/OutputFile.h"
#include "sandbox/commands/SceneCatalog.h"
#include "sandbox/panels/SolverLab.h"
#include "sandbox/panels/ControlPanel.h"
#include "sandbox/panels/SolverPanel.h"
#include "sandbox/render/FrameTarget.h"
#include "sandbox/render/RenderError.h"
#include "sandbox/render/SceneRenderer.h"
#include "sandbox/render/TextLayer.h"
#include "sandbox/window/Window.h"

namespace tether::sandbox {

namespace {

// Mouse and wheel move the camera: 3D orbits (left drag), pans (right drag) and zooms;
// 2D pans (any drag) and zooms.
void moveCamera(render::Camera& camera, const window::WindowInput& input, int height) {
  const float zoom = std::pow(0.9f, input.scroll);
  if (camera.orthographic) {
    const float metresPerPixel = camera.orthoHeight / float(height);
    camera.target.x() -= (input.dragX + input.panX) * metresPerPixel;
    camera.target.y() += (input.dragY + input.panY) * metresPerPixel;
    camera.orthoHeight *= zoom;
    return;
  }
  camera.yawDegrees -= 0.3f * input.dragX;
  camera.pitchDegrees = std::clamp(camera.pitchDegrees + 0.3f * input.dragY, -89.0f, 89.0f);
  camera.distance *= zoom;
  const float metresPerPixel = 2.0f * camera.distance * std::tan(0.5f * camera.fovYDegrees * 3.14159265f / 180.0f) / float(height);
  const Eigen::Matrix4f view = camera.view();
  const Eigen::Vector3f right = view.block<1, 3>(0, 0).transpose(), up = view.block<1, 3>(1, 0).transpose();
  camera.target += (-input.panX * right + input.panY * up) * metresPerPixel;
}

class ViewSession {
 public:
  ViewSession(const ViewPlan& options, window::Window& window)
      : options_(options), window_(window), sceneId_(options.scene) {
    controls_.playing = !options.paused;
    load(options.simulation, true);
  }

  void run() {
    long frames = 0;
    while (!window_.shouldClose()) {
      const window::WindowInput input = window_.beginFrame();
      int width = 0, height = 0;
      window_.framebufferSize(width, height);
      if (width < 1 || height < 1) {  // minimised
        window_.drawUi();
        window_.present();
        continue;
      }
      if (!target_ || target_->width() != width || target_->height() != height) {
        target_ = std::make_unique<render::FrameTarget>(width, height);
      }
      // Last frame's requests first, then the step, then the panel shows the result.
      handleKeys(input);
      act(width, height);
      std::visit([&](auto& world) { advance(world); }, scene_->world);
      moveCamera(view_.camera, input, height);
      if (!options_.hideUi) {
        drawControlPanel(controls_, status(), sceneIds_, availableSolvers());
        solverPanel_.running = controls_.playing;
        std::visit([&](auto& world) { drawSolverPanel(world, lab_, solverPanel_); }, scene_->world);
      }
      controls_.draw.highlightConstraint = solverPanel_.selectedConstraint;

      render::DrawList list =
          std::visit([&](auto& world) { return buildDrawList(world, controls_.draw); }, scene_->world);
      target_->bindForScene();
      renderer_.draw(list, view_.grid, view_.camera, width, height);
      // Text and panels go on the frame target as off-screen, then the finished frame is
      // copied to the window: the window shows exactly what `snapshot` writes.
      target_->resolveAndBindForOverlay();
      render::drawTextLayer(ImGui::GetBackgroundDrawList(), list, view_.camera, width, height);
      window_.drawUi();
      target_->copyToWindow();
      ++frames;
      if (options_.exitAfter > 0 && frames >= options_.exitAfter) {
        if (!options_.screenshot.empty()) saveScreenshot(width, height);
        break;
      }
      window_.present();
    }
  }

 private:
  void load(const SimulationOptions& simulation, bool reframe) {
    scene_ = std::make_unique<Scene>(loadSceneWithOptions(sceneId_, simulation));
    std::visit(
        [&](auto& world) {
          controls_.solver = world.settings().solver;
          lab_.attach(world);
          // The --highlight constraint, selected from the start (when this scene has it).
          solverPanel_.selectedConstraint = -1;
          for (size_t i = 0; i < world.constraints().size(); ++i) {
            if (world.constraints()[i]->name() == options_.look.highlight) solverPanel_.selectedConstraint = int(i);
          }
        },
        scene_->world);
    if (controls_.draw.sceneName.empty() || reframe) controls_.draw = options_.look.draw;
    controls_.draw.sceneName = scene_->info.name;
    message_.clear();
    needsFraming_ = reframe;
  }

  void handleKeys(const window::WindowInput& input) {
    if (input.togglePlay) controls_.playing = !controls_.playing;
    if (input.stepOnce) ++controls_.stepRequests;
    if (input.restart) controls_.restartRequested = true;
    if (auto* world = std::get_if<World<2>>(&scene_->world)) {
      if (NinjaRope* rope = findNinjaRope(*world)) steerRope(*world, *rope, input);
    }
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
    if (input.swing != lastSwing_) rope.setSwing(input.swing);
    if (input.reel != lastReel_) rope.setReelSpeed(reelSpeed * input.reel);
    lastSwing_ = input.swing;
    lastReel_ = input.reel;
    if (input.fire) {
      if (rope.attached()) rope.release();
      else if (!rope.fire(world, rope.aim())) message_ = "the rope found nothing to hook within reach";
      else message_.clear();
    }
    if (input.explode) {
      const auto target = rope.aimedPoint(world);
      if (!findTerrain(world)) message_ = "this scene has no terrain to blow a crater in";
      else if (!target) message_ = "the aim meets no ground within reach";
      else if (rope.explode(world, *target, rope.settings().explosionRadius) == 0) message_ = "the crater removed no ground";
      else message_.clear();
    }
  }

  // What the panel asked for.
  void act(int width, int height) {
    if (!controls_.sceneRequest.empty()) {
      sceneId_ = controls_.sceneRequest;
      controls_.sceneRequest.clear();
      loadOrReport(options_.simulation, true);
    }
    if (controls_.restartRequested) {
      controls_.restartRequested = false;
      // A restart keeps the panel's solver settings: the point is to compare them.
      loadOrReport(currentSimulation(), false);
    }
    if (controls_.solverChanged) {
      controls_.solverChanged = false;
      std::visit(
          [&](auto& world) {
            auto settings = world.settings();
            settings.solver = controls_.solver;
            world.setSettings(settings);
          },
          scene_->world);
    }
    if (needsFraming_ || controls_.reframeRequested) {
      controls_.reframeRequested = false;
      needsFraming_ = false;
      // Framed like the scene's snapshots and videos: on the whole run of the scene.
      const Eigen::AlignedBox3f bounds = std::visit(
          [&](auto& world) {
            const long steps = framingSteps(options_.simulation, scene_->info, world.settings().dt, 0);
            if (world.stepCount() == 0) {
              // The run's colour scales and legend too, as its snapshots and videos have them.
              const RunFraming framing = frameRun(sceneId_, currentSimulation(), steps, 1, controls_.draw);
              controls_.draw = framing.fixedFor(controls_.draw);
              return framing.bounds;
            }
            return buildDrawList(world, controls_.draw).bounds;  // "Frame" later: what is there now
          },
          scene_->world);
      // Clear of the overlay's and the legend's strips, as off-screen frames are.
      const render::DrawList list =
          std::visit([&](auto& world) { return buildDrawList(world, controls_.draw); }, scene_->world);
      view_ = frameView(scene_->info.camera, bounds, list, width, height);
    }
  }

  // The command line's options with the panel's solver settings.
  SimulationOptions currentSimulation() const {
    SimulationOptions simulation = options_.simulation;
    simulation.solver = controls_.solver.type;
    simulation.iterations = controls_.solver.iterations;
    simulation.substeps = controls_.solver.substeps;
    simulation.beta = controls_.solver.beta;
    simulation.warmStart = controls_.solver.warmStart;
    simulation.accumulate = controls_.solver.accumulate;
    simulation.order = controls_.solver.order;
    simulation.stabilisation = controls_.solver.stabilisation;
    return simulation;
  }

  void loadOrReport(const SimulationOptions& simulation, bool reframe) {
    try {
      load(simulation, reframe);
    } catch (const CommandError& e) {
      message_ = e.what();
      controls_.playing = false;
    }
  }

  template <int D>
  void advance(World<D>& world) {
    if (solverPanel_.toggleRun) controls_.playing = !controls_.playing;
    // Inside a step: one solver iteration or one substep at a time (the panel pauses).
    if (solverPanel_.stepIteration || solverPanel_.stepSubstep) {
      controls_.playing = false;
      if (solverPanel_.stepIteration) world.advanceIteration();
      else world.advanceSubstep();
      if (!world.isFinite()) message_ = "the simulation diverged inside step " + std::to_string(world.stepCount() + 1);
    }
    if (solverPanel_.stepFrame) {
      controls_.playing = false;
      ++controls_.stepRequests;
    }
    solverPanel_.stepIteration = solverPanel_.stepSubstep = solverPanel_.stepFrame = solverPanel_.toggleRun = false;
    int steps = controls_.stepRequests;
    controls_.stepRequests = 0;
    if (controls_.playing) {
      pendingSteps_ += controls_.speed;
      steps += int(pendingSteps_);
      pendingSteps_ -= std::floor(pendingSteps_);
    }
    try {
      for (int i = 0; i < steps; ++i) stepChecked(world);
    } catch (const CommandError& e) {
      message_ = e.what();
      controls_.playing = false;
    }
  }

  ViewStatus status() const {
    ViewStatus s;
    s.sceneName = scene_->info.name;
    s.sceneId = sceneId_;
    s.dimension = scene_->info.dimension;
    s.message = message_;
    if (auto* world = std::get_if<World<2>>(&scene_->world); world && findNinjaRope(*world)) {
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
        scene_->world);
    return s;
  }

  void saveScreenshot(int width, int height) {
    OutputFile file(options_.screenshot, "screenshot");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    file.stream() << render::encodePng(render::readFramebuffer(width, height));
    file.commit();
    std::cout << "screenshot written to " << file.path() << '\n';
  }

  const ViewPlan& options_;
  window::Window& window_;
  std::string sceneId_;
  std::vector<std::string> sceneIds_ = builtinSceneIds();
  std::unique_ptr<Scene> scene_;
  ViewControls controls_;
  SolverLab lab_;
  SolverPanelState solverPanel_;
  FrameView view_;
  bool needsFraming_ = true;
  double pendingSteps_ = 0.0;
  std::string message_;
  float lastSwing_ = 0.0f, lastReel_ = 0.0f;
  render::SceneRenderer renderer_;
  std::unique_ptr<render::FrameTarget> target_;
};

}  // namespace

int viewCommand(const ViewPlan& o) {
  const FrameSettings& size = o.look;
  // Bad input is reported before a window opens; the screenshot path is checked too.
  {
    const Scene scene = loadSceneWithOptions(o.scene, o.simulation);
    std::visit([&](const auto& world) { highlightedConstraint(o.look, world); }, scene.world);
  }
  if (!o.screenshot.empty()) OutputFile probe(o.screenshot, "screenshot");
  if (!window::displayAvailable()) {
    throw CommandError("no display: `sandbox view` needs a window (set DISPLAY, or run under `xvfb-run -a`); "
                       "without one use `sandbox snapshot SCENE --out F.png` or `sandbox run SCENE --frames DIR`");
  }
  try {
    window::Window window("Tether: " + o.scene, size.width, size.height);
    ViewSession session(o, window);
    session.run();
  } catch (const render::RenderError& e) {
    throw CommandError(std::string("the window could not be opened: ") + e.what() +
                       "; use `sandbox snapshot` or `sandbox run --frames` instead");
  }
  return exitOk;
}

}  // namespace tether::sandbox
