#include "sandbox/drawing/Picking.h"

#include <cmath>
#include <limits>

namespace tether::sandbox {

namespace {

// The camera's ray through a pixel: origin and unit direction, world.
struct Ray {
  Eigen::Vector3d origin, direction;
};

Ray rayThrough(const render::Camera& camera, float x, float y, int width, int height) {
  const Eigen::Matrix4d inverse =
      camera.viewProjection(float(width) / float(height)).cast<double>().inverse();
  const double ndcX = 2.0 * double(x) / double(width) - 1.0, ndcY = 1.0 - 2.0 * double(y) / double(height);
  auto unproject = [&](double ndcZ) {
    const Eigen::Vector4d p = inverse * Eigen::Vector4d(ndcX, ndcY, ndcZ, 1.0);
    return Eigen::Vector3d(p.head<3>() / p.w());
  };
  const Eigen::Vector3d near = unproject(-1.0), far = unproject(1.0);
  return {near, (far - near).normalized()};
}

Eigen::Vector3d asVector3(const Eigen::Vector2d& v) { return {v.x(), v.y(), 0.0}; }
Eigen::Vector3d asVector3(const Eigen::Vector3d& v) { return v; }

template <int D>
typename Space<D>::Vec fromVector3(const Eigen::Vector3d& v) {
  if constexpr (D == 2) return v.head<2>();
  else return v;
}

// The distance along the ray to where it first meets a sphere, or nothing.
std::optional<double> hitSphere(const Ray& ray, const Eigen::Vector3d& centre, double radius) {
  const Eigen::Vector3d m = ray.origin - centre;
  const double b = m.dot(ray.direction), c = m.squaredNorm() - radius * radius;
  const double discriminant = b * b - c;
  if (discriminant < 0.0) return std::nullopt;
  const double t = -b - std::sqrt(discriminant);
  return t >= 0.0 ? std::optional<double>(t) : std::nullopt;
}

// The box in its own frame: a slab test (as the ray cast does, physics/collision/RayCast).
std::optional<double> hitBox(const Ray& ray, const Eigen::Vector3d& halfExtents) {
  double enter = 0.0, exit = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(ray.direction[k]) < 1e-12) {
      if (std::abs(ray.origin[k]) > halfExtents[k]) return std::nullopt;
      continue;
    }
    double t0 = (-halfExtents[k] - ray.origin[k]) / ray.direction[k], t1 = (halfExtents[k] - ray.origin[k]) / ray.direction[k];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    exit = std::min(exit, t1);
  }
  return enter <= exit ? std::optional<double>(enter) : std::nullopt;
}


// 2D: whether the point lies on the body's shape (a point body: within reach of it).
bool containsPoint(const Body<2>& body, const Eigen::Vector2d& point, double reach) {
  const Eigen::Vector2d local = body.localPoint(point);
  const Shape<2>& shape = body.shape;
  switch (shape.type) {
    case ShapeType::Box: return (local.cwiseAbs() - shape.halfExtents).maxCoeff() <= 0.0;
    case ShapeType::Sphere: return local.norm() <= std::max(shape.radius, reach);
    case ShapeType::Capsule: {
      const Eigen::Vector2d nearest(std::clamp(local.x(), -shape.halfLength, shape.halfLength), 0.0);
      return (local - nearest).norm() <= std::max(shape.radius, reach);
    }
    case ShapeType::Point: return local.norm() <= reach;
    default: return false;  // planes and terrain are static anyway
  }
}

// 3D: how far along the ray it first meets the body's shape (a box exactly; a sphere, a
// capsule or a point as the sphere round it).
std::optional<double> hitBody(const Body<3>& body, const Ray& ray, double reach) {
  const Shape<3>& shape = body.shape;
  if (shape.type == ShapeType::Box) {
    const Eigen::Matrix3d rotation = body.rotation.toRotationMatrix();
    return hitBox(Ray{rotation.transpose() * (ray.origin - body.position), rotation.transpose() * ray.direction},
                  shape.halfExtents);
  }
  if (shape.type == ShapeType::Plane || shape.type == ShapeType::Chain) return std::nullopt;
  return hitSphere(ray, body.position, std::max(shape.radius + shape.halfLength, reach));
}

}  // namespace

template <int D>
std::optional<Pick<D>> pickBody(const World<D>& world, const render::Camera& camera, float pixelX, float pixelY,
                                int width, int height) {
  const Ray ray = rayThrough(camera, pixelX, pixelY, width, height);
  // A point body (or a very small one) is picked within this many pixels of its centre.
  const double metresPerPixel =
      camera.orthographic ? double(camera.orthoHeight) / height
                          : 2.0 * camera.distance * std::tan(0.5 * camera.fovYDegrees * 3.14159265358979 / 180.0) / height;
  const double reach = 6.0 * metresPerPixel;
  std::optional<Pick<D>> best;
  double nearest = std::numeric_limits<double>::infinity();
  const auto bodies = world.bodies();
  for (size_t i = 0; i < bodies.size(); ++i) {
    const Body<D>& body = bodies[i];
    if (body.isStatic() || body.helper) continue;
    if constexpr (D == 2) {
      const Eigen::Vector2d point = pointUnder<2>(camera, pixelX, pixelY, width, height, Eigen::Vector2d::Zero());
      // The one on top: the last drawn, so the last in the list.
      if (containsPoint(body, point, reach)) best = Pick<2>{int(i), point};
    } else {
      const auto t = hitBody(body, ray, reach);
      if (t && *t < nearest) {
        nearest = *t;
        best = Pick<3>{int(i), Eigen::Vector3d(ray.origin + *t * ray.direction)};
      }
    }
  }
  return best;
}

template <int D>
typename Space<D>::Vec pointUnder(const render::Camera& camera, float pixelX, float pixelY, int width, int height,
                                  const typename Space<D>::Vec& depth) {
  const Ray ray = rayThrough(camera, pixelX, pixelY, width, height);
  // The plane through depth facing the camera (2D: z = 0).
  const Eigen::Vector3d normal = D == 2 ? Eigen::Vector3d::UnitZ()
                                        : Eigen::Vector3d(camera.target.cast<double>() - camera.eye().cast<double>()).normalized();
  const Eigen::Vector3d through = asVector3(depth);
  const double along = ray.direction.dot(normal);
  const double t = std::abs(along) < 1e-12 ? 0.0 : (through - ray.origin).dot(normal) / along;
  return fromVector3<D>(ray.origin + t * ray.direction);
}

template std::optional<Pick<2>> pickBody<2>(const World<2>&, const render::Camera&, float, float, int, int);
template std::optional<Pick<3>> pickBody<3>(const World<3>&, const render::Camera&, float, float, int, int);
template Space<2>::Vec pointUnder<2>(const render::Camera&, float, float, int, int, const Space<2>::Vec&);
template Space<3>::Vec pointUnder<3>(const render::Camera&, float, float, int, int, const Space<3>::Vec&);

}  // namespace tether::sandbox
