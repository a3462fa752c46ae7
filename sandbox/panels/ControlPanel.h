#pragma once
// The window's control panel (Dear ImGui): play, pause, single step, restart, speed,
// the solver settings (solver, iterations, substeps, beta, warm start, accumulation,
// order, stabilisation; live: they take effect at the next step), how constraints are
// coloured and labelled, and the scene picker. It edits a ViewControls; the view
// command acts on what changed.

#include <functional>
#include <string>
#include <vector>

#include "physics/solvers/SolverSettings.h"
#include "sandbox/drawing/SceneDrawing.h"

namespace tether::sandbox {

struct ViewControls {
  bool playing = true;
  float speed = 1.0f;  // a multiple of real time (RealTimeClock)
  int stepRequests = 0;
  bool restartRequested = false;
  bool reframeRequested = false;
  std::string sceneRequest;  // a built-in scene to open, when not empty
  SolverSettings solver;
  bool solverChanged = false;
  DrawOptions draw;
};

// What the panel shows about the running scene.
struct ViewStatus {
  std::string sceneName;
  std::string sceneId;
  int dimension = 2;
  double time = 0.0;
  long step = 0;
  double maxError = 0.0;
  double energy = 0.0;
  std::string message;  // e.g. why the simulation stopped
  std::string keys;     // the scene's own keys (a ninja rope's), when it has any
  bool behind = false;  // the last frame could not keep up with the speed asked for
  std::string recording;  // where the window is being recorded to, when it is
};

// In a window of its own filling the rectangle (the window's side bar), with `history`
// drawn under the playback buttons and `more` at the end (the plots over time).
void drawControlPanel(ViewControls& controls, const ViewStatus& status, const std::vector<std::string>& sceneIds,
                      const std::vector<std::string>& solverNames, float x, float y, float width, float height,
                      const std::function<void()>& history, const std::function<void()>& more);

}  // namespace tether::sandbox
