#include "sandbox/FrameView.h"

namespace tether::sandbox {

FrameView frameView(const CameraHint& hint, const Eigen::AlignedBox3f& bounds, int dimension, int width, int height) {
  FrameView view;
  view.camera = render::frameBounds(bounds, dimension, float(width) / float(height));
  view.grid = render::gridFor(bounds, dimension);
  if (hint.center) view.camera.target = hint.center->cast<float>();
  if (hint.height) view.camera.orthoHeight = float(*hint.height);
  if (hint.distance) view.camera.distance = float(*hint.distance);
  if (hint.yawDegrees) view.camera.yawDegrees = float(*hint.yawDegrees);
  if (hint.pitchDegrees) view.camera.pitchDegrees = float(*hint.pitchDegrees);
  return view;
}

}  // namespace tether::sandbox
