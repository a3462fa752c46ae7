#pragma once
// Where the camera looks and where the grid lies for a scene: framed on what is drawn
// (the bounds of one frame, or of every frame of a run so a video does not jump), with
// whatever the scene file's "camera" sets taking precedence.

#include "physics/scene/Scene.h"
#include "sandbox/render/Camera.h"

namespace tether::sandbox {

struct FrameView {
  render::Camera camera;
  render::Grid grid;
};

FrameView frameView(const CameraHint& hint, const Eigen::AlignedBox3f& bounds, int dimension, int width, int height);

}  // namespace tether::sandbox
