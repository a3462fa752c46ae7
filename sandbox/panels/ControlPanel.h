#pragma once
// The window's control panel (Dear ImGui): play, pause, single step, restart, speed,
// the solver settings (solver, iterations, substeps, beta, warm start, accumulation,
// order, stabilisation; live: they take effect at the next step), how constraints are
// coloured and labelled, and the scene picker. It edits a ViewControls; the view
// command acts on what changed.

#include <string>
#include <vector>

#include "physics/solvers/SolverSettings.h"
#include "sandbox/drawing/SceneDrawing.h"

namespace tether::sandbox {

struct ViewControls {
  bool playing = true;
  float speed = 1.0f;  // steps per frame: 1 is real time at 60 Hz for dt = 1/60 s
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
};

void drawControlPanel(ViewControls& controls, const ViewStatus& status, const std::vector<std::string>& sceneIds,
                      const std::vector<std::string>& solverNames);

}  // namespace tether::sandbox
