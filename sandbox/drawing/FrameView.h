#pragma once
// Where the camera looks and where the grid lies for a scene: framed on what is drawn
// (the bounds of one frame, or of every frame of a run so a video does not jump), in the
// part of the frame its text leaves free (render/FrameLayout.h), with whatever the scene
// file's "camera" sets taking precedence. And what else a run fixes for all its frames:
// the colour scale and the kinds its legend lists.

#include <string>

#include "physics/scene/Scene.h"
#include "sandbox/drawing/ConstraintKinds.h"
#include "sandbox/drawing/SceneDrawing.h"
#include "sandbox/commands/SimulationOptions.h"
#include "sandbox/render/Camera.h"
#include "sandbox/render/FrameLayout.h"

namespace tether::sandbox {

struct FrameView {
  render::Camera camera;
  render::Grid grid;
};

// Framed on the whole width x height frame.
FrameView frameView(const CameraHint& hint, const Eigen::AlignedBox3f& bounds, int dimension, int width, int height);
// Framed in layout.scene, clear of the frame's text strips.
FrameView frameView(const CameraHint& hint, const Eigen::AlignedBox3f& bounds, int dimension,
                    const render::FrameLayout& layout);
// Framed clear of the text that frames of this draw list carry (its overlay, its
// legend), at width x height: the view of every frame of a run drawn with the same options.
FrameView frameView(const CameraHint& hint, const Eigen::AlignedBox3f& bounds, const render::DrawList& list,
                    int width, int height);

// What a first pass over a run finds, for every picture of it to share.
struct RunFraming {
  Eigen::AlignedBox3f bounds;  // of everything drawn, at every sampled step
  double largestError = 0.0;    // the largest |C| of any constraint at any step
  double largestImpulse = 0.0;  // the largest |lambda| of any constraint at any step
  KindSet kinds = 0;            // every kind of constraint the run has (contacts once they come)

  // Another run's findings too (the runs of tiles shown side by side).
  void extend(const RunFraming& other);
  // Draw options that colour every frame of the run on the run's one scale, with one legend.
  DrawOptions fixedFor(const DrawOptions& draw) const;
};

// A first pass over the same deterministic simulation: the bounds sampled every `every`
// steps (the frames a video records), so the camera of a snapshot, a video and the
// window frames the whole motion (a bridge sags below where it starts, a swing leaves
// its first pose) and never jumps; the colour scale and the kinds over every step.
// Stops early if the run diverges.
RunFraming frameRun(const std::string& scene, const SimulationOptions& simulation, long steps, long every,
                    const DrawOptions& draw);

// How every frame of a run is drawn, from its framing pass: the draw options on the
// run's colour scale and legend, where the frame's text goes, and the view framed clear
// of that text. `world` is the run's, as it is now (its draw list tells what text it has).
struct RunPicture {
  RunFraming framing;
  DrawOptions draw;
  render::FrameLayout layout;
  FrameView view;
};
template <int D>
RunPicture pictureOfRun(const std::string& scene, const SimulationOptions& simulation, long steps, long every,
                        const World<D>& world, const SceneInfo& info, const DrawOptions& draw, int width, int height);

// The steps the framing pass covers: the scene's duration (else 10 s), or more when
// the command runs longer.
long framingSteps(const SimulationOptions& simulation, const SceneInfo& info, double dt, long atLeast);

}  // namespace tether::sandbox
