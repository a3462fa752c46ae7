#include "sandbox/render/Camera.h"

#include <algorithm>
#include <cmath>

namespace tether::render {

namespace {

constexpr float degrees = 3.14159265358979f / 180.0f;

// The smallest of 1, 2, 5 x 10^k that is at least value.
float niceStep(float value) {
  const float power = std::pow(10.0f, std::floor(std::log10(std::max(value, 1e-6f))));
  for (float m : {1.0f, 2.0f, 5.0f, 10.0f}) {
    if (m * power >= value) return m * power;
  }
  return 10.0f * power;
}

}  // namespace

Eigen::Vector3f Camera::eye() const {
  if (orthographic) return target + Eigen::Vector3f(0, 0, distance);
  const float yaw = yawDegrees * degrees, pitch = pitchDegrees * degrees;
  const Eigen::Vector3f back(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                             std::cos(yaw) * std::cos(pitch));
  return target + distance * back;
}

Eigen::Matrix4f Camera::view() const {
  const Eigen::Vector3f e = eye();
  const Eigen::Vector3f forward = (target - e).normalized();
  const Eigen::Vector3f right = forward.cross(Eigen::Vector3f::UnitY()).normalized();
  const Eigen::Vector3f up = right.cross(forward);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = right.transpose();
  m.block<1, 3>(1, 0) = up.transpose();
  m.block<1, 3>(2, 0) = -forward.transpose();
  m(0, 3) = -right.dot(e);
  m(1, 3) = -up.dot(e);
  m(2, 3) = forward.dot(e);
  return m;
}

Eigen::Matrix4f Camera::projection(float aspect) const {
  Eigen::Matrix4f p = Eigen::Matrix4f::Zero();
  if (orthographic) {
    // Depth range: the eye sits `distance` in front of the z = 0 plane.
    const float top = 0.5f * orthoHeight, right = top * aspect;
    const float near = 0.0f, far = 2.0f * distance;
    p(0, 0) = 1.0f / right;
    p(1, 1) = 1.0f / top;
    p(2, 2) = -2.0f / (far - near);
    p(2, 3) = -(far + near) / (far - near);
    p(3, 3) = 1.0f;
    return p;
  }
  const float near = std::max(distance * 0.01f, 1e-3f), far = distance * 20.0f;
  const float f = 1.0f / std::tan(0.5f * fovYDegrees * degrees);
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far + near) / (near - far);
  p(2, 3) = 2.0f * far * near / (near - far);
  p(3, 2) = -1.0f;
  return p;
}

bool Camera::project(const Eigen::Vector3f& point, int width, int height, Eigen::Vector2f& pixel) const {
  const Eigen::Vector4f clip = viewProjection(float(width) / float(height)) * point.homogeneous();
  if (clip.w() <= 0.0f) return false;
  const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
  pixel = Eigen::Vector2f((ndc.x() * 0.5f + 0.5f) * float(width), (0.5f - ndc.y() * 0.5f) * float(height));
  return true;
}

Camera frameBounds(const Eigen::AlignedBox3f& bounds, int dimension, float aspect) {
  Camera camera;
  const Eigen::AlignedBox3f box = bounds.isEmpty()
      ? Eigen::AlignedBox3f(Eigen::Vector3f::Constant(-1), Eigen::Vector3f::Constant(1)) : bounds;
  const Eigen::Vector3f size = box.sizes().cwiseMax(1e-3f);
  camera.target = box.center();
  if (dimension == 2) {
    camera.orthographic = true;
    camera.target.z() = 0.0f;
    camera.orthoHeight = 1.15f * std::max(size.y(), size.x() / aspect);
    camera.distance = std::max(100.0f, 4.0f * size.norm());
    return camera;
  }
  // Distance at which the bounding sphere fits the narrower of the two fields of view.
  const float radius = 0.5f * size.norm();
  const float halfFov = 0.5f * camera.fovYDegrees * degrees;
  const float narrowHalfFov = aspect < 1.0f ? std::atan(std::tan(halfFov) * aspect) : halfFov;
  camera.distance = 0.85f * radius / std::sin(narrowHalfFov);
  return camera;
}

Camera placeInRegion(const Camera& regionCamera, int width, int height, const PixelRect& region) {
  if (region.empty() || width <= 0 || height <= 0) return regionCamera;
  Camera camera = regionCamera;
  const float w = float(width), h = float(height);
  // Where the region's centre is, in pixels from the frame's centre (right and up).
  const float offsetX = 0.5f * (region.left + region.right) - 0.5f * w;
  const float offsetY = 0.5f * h - 0.5f * (region.top + region.bottom);
  const Eigen::Matrix4f view = regionCamera.view();
  const Eigen::Vector3f right = view.block<1, 3>(0, 0).transpose(), up = view.block<1, 3>(1, 0).transpose();
  float metresPerPixel = 0.0f;  // across the view, at the target's depth
  if (camera.orthographic) {
    metresPerPixel = regionCamera.orthoHeight / region.height();
    camera.orthoHeight = metresPerPixel * h;
  } else {
    const float tanHalfFov = std::tan(0.5f * regionCamera.fovYDegrees * degrees) * h / region.height();
    camera.fovYDegrees = 2.0f * std::atan(tanHalfFov) / degrees;
    metresPerPixel = 2.0f * regionCamera.distance * tanHalfFov / h;
  }
  camera.target = regionCamera.target - metresPerPixel * (offsetX * right + offsetY * up);
  return camera;
}

Grid gridFor(const Eigen::AlignedBox3f& bounds, int dimension) {
  Grid grid;
  grid.dimension = dimension;
  if (bounds.isEmpty()) return grid;
  const Eigen::Vector3f size = bounds.sizes().cwiseMax(1e-3f);
  const float extent = dimension == 2 ? std::max(size.x(), size.y()) : size.norm();
  grid.spacing = niceStep(extent / 16.0f);
  grid.centre = bounds.center();
  // Whole grid cells around the scene, so the lines sit at multiples of the spacing.
  grid.halfExtent = grid.spacing * std::ceil((dimension == 2 ? 1.5f : 0.8f) * extent / grid.spacing);
  grid.centre = (grid.centre / grid.spacing).array().round().matrix() * grid.spacing;
  grid.level = dimension == 2 ? bounds.min().z() - 0.01f * extent : bounds.min().y() - 0.02f * extent;
  return grid;
}

}  // namespace tether::render
