#pragma once
// Where the camera looks and where the grid lies for a scene: framed on what is drawn
// (the bounds of one frame, or of every frame of a run so a video does not jump), with
// whatever the scene file's "camera" sets taking precedence.

#include <string>

#include "physics/scene/Scene.h"
#include "sandbox/drawing/SceneDrawing.h"
#include "sandbox/commands/SimulationOptions.h"
#include "sandbox/render/Camera.h"

namespace tether::sandbox {

struct FrameView {
  render::Camera camera;
  render::Grid grid;
};

FrameView frameView(const CameraHint& hint, const Eigen::AlignedBox3f& bounds, int dimension, int width, int height);

// The bounds of everything drawn over a run of the scene, sampled every `every` steps:
// a first pass over the same deterministic simulation, so the camera of a snapshot, a
// video and the window frames the whole motion (a bridge sags below where it starts, a
// swing leaves its first pose) and never jumps. Stops early if the run diverges.
Eigen::AlignedBox3f boundsOverRun(const std::string& scene, const SimulationOptions& simulation, long steps,
                                  long every, const DrawOptions& draw);

// The steps the framing pass covers: the scene's duration (else 10 s), or more when
// the command runs longer.
long framingSteps(const SimulationOptions& simulation, const SceneInfo& info, double dt, long atLeast);

}  // namespace tether::sandbox
