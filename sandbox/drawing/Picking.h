#pragma once
// The body under a pixel of a frame, for grabbing it with the mouse: the ray from the
// camera through the pixel (in 2D the point under it), the nearest moving body it meets
// (a box, a sphere or circle, a capsule; a point body within a few pixels), and where.
// And the world point under a pixel at a given depth, for dragging what was grabbed.

#include <optional>

#include "physics/world/World.h"
#include "sandbox/render/Camera.h"

namespace tether::sandbox {

template <int D>
struct Pick {
  int body = -1;
  typename Space<D>::Vec point;  // where the ray meets it, world
};

// pixelX, pixelY: from the frame's top left; the frame is width x height.
template <int D>
std::optional<Pick<D>> pickBody(const World<D>& world, const render::Camera& camera, float pixelX, float pixelY,
                                int width, int height);

// The world point under the pixel, on the plane facing the camera through `depth` (2D: the
// point itself, in the plane z = 0).
template <int D>
typename Space<D>::Vec pointUnder(const render::Camera& camera, float pixelX, float pixelY, int width, int height,
                                  const typename Space<D>::Vec& depth);

}  // namespace tether::sandbox
