#pragma once
// The view of a scene: an orthographic camera looking along -z for 2D scenes, a
// perspective orbit camera (yaw about +y, pitch down, distance from a target) for 3D.
// Pure math, no GL: the same camera gives the same matrices for the window and for
// off-screen frames.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sandbox/render/PixelRect.h"

namespace tether::render {

struct Camera {
  bool orthographic = false;
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
  float orthoHeight = 10.0f;   // 2D: visible height in metres
  float distance = 10.0f;      // 3D: eye distance from the target
  float yawDegrees = 30.0f;    // 3D: about +y; 0 looks along -z
  float pitchDegrees = 20.0f;  // 3D: positive looks down on the scene
  float fovYDegrees = 40.0f;

  Eigen::Vector3f eye() const;
  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(float aspect) const;
  Eigen::Matrix4f viewProjection(float aspect) const { return projection(aspect) * view(); }

  // Pixel coordinates (origin top left) of a world point in a width x height frame;
  // false when the point is behind the eye.
  bool project(const Eigen::Vector3f& point, int width, int height, Eigen::Vector2f& pixel) const;
};

// A camera that shows all of bounds with a margin, for a frame of the given aspect.
Camera frameBounds(const Eigen::AlignedBox3f& bounds, int dimension, float aspect);

// The camera of a width x height frame that shows, inside `region` of it, what
// `regionCamera` shows in a frame of the region's own size (the rest of the frame holds
// text). Orthographic: the same scale and centre, exactly. Perspective: the field of
// view widens so the region keeps regionCamera's, and the target moves across the view
// so that regionCamera's target falls on the region's centre.
Camera placeInRegion(const Camera& regionCamera, int width, int height, const PixelRect& region);

// The ground grid under (3D) or behind (2D) a scene: lines every spacing metres, a
// "nice" spacing (1, 2 or 5 times a power of ten) for the scene's size.
struct Grid {
  bool visible = true;
  int dimension = 3;
  float level = 0.0f;  // 3D: y of the ground plane; 2D: z of the plane behind the scene
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  float halfExtent = 10.0f;
  float spacing = 1.0f;
};

Grid gridFor(const Eigen::AlignedBox3f& bounds, int dimension);

}  // namespace tether::render
